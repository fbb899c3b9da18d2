// SHAPE.yaml parsing (description/shape_loader): every primitive type, the arena size from the TV
// URDF, and one-line errors for bad shapes.
#include "description/shape_loader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"

namespace zt::desc {
namespace {

namespace fs = std::filesystem;

fs::path writeShape(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("zt_shape_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// The field of the InputError a bad shape file raises.
std::string errorField(const std::string& text) {
  try {
    loadShape(writeShape("bad.yaml", text));
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

TEST(ShapeLoader, ReadsEveryPrimitiveTypeAndTheTvSize) {
  const ShapeDescription s = loadShape(writeShape("all.yaml", R"(
shapes:
  - {type: segment, from: [0.1, 0.2], to: [0.3, 0.4], width: 0.05}
  - {type: polyline, points: [[0, 0], [1, 0], [1, 1]], width: 0.1}
  - {type: polygon, points: [[0, 0], [1, 0], [0, 1]]}
  - {type: circle, center: [0.8, 0.4], radius: 0.2, width: 0.03}
)"));
  EXPECT_NEAR(s.arena_width, 1.649, 1e-9);  // urdf/lg_75uk6190.urdf, the default TV
  EXPECT_NEAR(s.arena_height, 0.928, 1e-9);
  EXPECT_EQ(s.width_px, 960);
  EXPECT_EQ(s.height_px, 540);  // 960 x 0.928 / 1.649 = 540.2
  ASSERT_EQ(s.primitives.size(), 4u);
  EXPECT_EQ(s.primitives[0].type, ShapeType::Segment);
  EXPECT_DOUBLE_EQ(s.primitives[0].points[1].y, 0.4);
  EXPECT_DOUBLE_EQ(s.primitives[0].width, 0.05);
  EXPECT_EQ(s.primitives[1].type, ShapeType::Polyline);
  EXPECT_EQ(s.primitives[1].points.size(), 3u);
  EXPECT_EQ(s.primitives[2].type, ShapeType::Polygon);
  EXPECT_EQ(s.primitives[3].type, ShapeType::Circle);
  EXPECT_DOUBLE_EQ(s.primitives[3].radius, 0.2);
  EXPECT_DOUBLE_EQ(s.primitives[3].points[0].x, 0.8);
}

TEST(ShapeLoader, SizeAndResolutionAndTheWidthFlagOverride) {
  const fs::path f = writeShape("sized.yaml", R"(
size: [2.0, 1.0]
resolution: 100
shapes: [{type: segment, from: [0, 0], to: [1, 0], width: 0.1}]
)");
  const ShapeDescription s = loadShape(f);
  EXPECT_DOUBLE_EQ(s.arena_width, 2.0);
  EXPECT_EQ(s.width_px, 100);
  EXPECT_EQ(s.height_px, 50);
  EXPECT_EQ(loadShape(f, 40).height_px, 20);
}

TEST(ShapeLoader, APolylineWithFewerThanTwoPointsIsAnInputError) {
  EXPECT_EQ(errorField("shapes: [{type: polyline, points: [[0, 0]], width: 0.1}]"),
            "shapes[0].points");
  EXPECT_EQ(errorField("shapes: [{type: polygon, points: [[0, 0], [1, 0]]}]"), "shapes[0].points");
  EXPECT_EQ(errorField("shapes: [{type: segment, from: [0, 0], width: 0.1}]"), "shapes[0].to");
}

TEST(ShapeLoader, AnUnknownTypeIsAnInputError) {
  EXPECT_EQ(errorField("shapes: [{type: spiral, points: [[0, 0], [1, 1]]}]"), "shapes[0].type");
}

TEST(ShapeLoader, ANegativeOrZeroWidthIsAnInputError) {
  EXPECT_EQ(errorField("shapes: [{type: segment, from: [0, 0], to: [1, 0], width: -0.1}]"),
            "shapes[0].width");
  EXPECT_EQ(errorField("shapes: [{type: circle, center: [0, 0], radius: 0.2, width: 0}]"),
            "shapes[0].width");
  EXPECT_EQ(errorField("shapes: [{type: circle, center: [0, 0], radius: -1, width: 0.1}]"),
            "shapes[0].radius");
}

TEST(ShapeLoader, UnknownKeysAndEmptyShapeListsAreInputErrors) {
  EXPECT_EQ(errorField("shapes: [{type: segment, from: [0, 0], to: [1, 0], widht: 0.1}]"),
            "shapes[0].widht");
  EXPECT_EQ(errorField("shapes: []"), "shapes");
  EXPECT_EQ(errorField("colour: red\nshapes: []"), "colour");
  EXPECT_EQ(
      errorField("resolution: 1.5\nshapes: [{type: polygon, points: [[0, 0], [1, 0], [0, 1]]}]"),
      "resolution");
}

}  // namespace
}  // namespace zt::desc
