#include "description/skirt_loader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "description/urdf_loader.hpp"
#include "description/world_loader.hpp"
#include "skirt/obj.hpp"

namespace zt::desc {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("zt_skirt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

fs::path writeSkirt(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p) << text;
  return p;
}

fs::path shipped(const std::string& name) {
  return fs::path(ZT_SOURCE_ROOT) / "worlds" / "skirt" / "skirts" / (name + ".yaml");
}

std::string errorField(const fs::path& file) {
  try {
    loadSkirtFile(file);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return e.field();
  }
  return "(no error)";
}

std::vector<const CollisionShape*> skirtShapes(const BodyDescription& b) {
  std::vector<const CollisionShape*> out;
  for (const CollisionShape& s : b.shapes)
    if (s.link == "skirt") out.push_back(&s);
  return out;
}

TEST(SkirtFile, ShippedSkirtsLoad) {
  for (const char* name : {"default", "apex50", "apex90", "nowedge", "blunt", "plough",
                           "asymmetric", "highclearance"}) {
    const skirt::SkirtDef d = loadSkirtFile(shipped(name));
    EXPECT_EQ(d.name, name);
    EXPECT_NO_THROW(skirt::buildSkirt(d)) << name;
  }
  EXPECT_EQ(loadSkirtFile(shipped("apex90")).style, skirt::WedgeStyle::Wide);
}

TEST(SkirtFile, BadParametersAreInputErrorsNamingTheKey) {
  EXPECT_EQ(errorField(writeSkirt("neg.yaml", "radius: -0.01\n")), "radius");
  EXPECT_EQ(errorField(writeSkirt("inside.yaml", "apex_distance: 0.05\n")), "apex_distance");
  EXPECT_EQ(errorField(writeSkirt("high.yaml", "clearance: 0.03\n")), "clearance");
  EXPECT_EQ(errorField(writeSkirt("unknown.yaml", "radios: 0.07\n")), "radios");
  EXPECT_EQ(errorField(writeSkirt("style.yaml", "style: pointy\n")), "style");
  EXPECT_EQ(errorField(writeSkirt("text.yaml", "height: tall\n")), "height");
  EXPECT_EQ(errorField(writeSkirt("name.yaml", "name: a b\n")), "name");
  EXPECT_EQ(errorField(scratch("missing.yaml")), "file");
}

TEST(SkirtOnRobot, ReplacesOnlyTheSkirtLinkAndKeepsTheMass) {
  const BodyDescription stock =
      loadBody(fs::path(ZT_SOURCE_ROOT) / "urdf/zumo32u4.urdf", BodyRole::Robot);
  skirt::SkirtDef round;
  round.style = skirt::WedgeStyle::None;
  const BodyDescription b = withSkirt(stock, skirt::buildSkirt(round));
  EXPECT_EQ(b.mass, stock.mass);
  EXPECT_EQ(b.shapes.size() + 1, stock.shapes.size());  // the wedge prism is gone
  const auto shapes = skirtShapes(b);
  ASSERT_EQ(shapes.size(), 1u);
  EXPECT_EQ(shapes[0]->kind, ShapeKind::Cylinder);
  EXPECT_DOUBLE_EQ(shapes[0]->radius, 0.069);
  EXPECT_NEAR(shapes[0]->pose.translation().z(), 0.0145, 1e-12);
  int skirt_visuals = 0;
  for (const Visual& v : b.visuals) skirt_visuals += v.link == "skirt" ? 1 : 0;
  EXPECT_EQ(skirt_visuals, 2);  // foam band and acrylic plate
}

TEST(SkirtOnRobot, WorldKeyRobotsSkirtPutsTheSkirtOnEveryRobot) {
  const fs::path world = fs::path(ZT_SOURCE_ROOT) / "worlds/skirt/wedge.yaml";
  const WorldDescription w = loadWorld(world, {{"robots.skirt", shipped("apex50").string()}});
  EXPECT_EQ(w.robots.skirt_def.name, "apex50");
  double front = 0.0;
  for (const CollisionShape* s : skirtShapes(w.robots.body))
    for (const Vec3& p : s->hull_points) front = std::max(front, p.x());
  EXPECT_NEAR(front, 0.069 / std::sin(0.436332313), 1e-6);
  EXPECT_DOUBLE_EQ(w.physics.skirt_friction, 0.4);
  const WorldDescription slippery =
      loadWorld(world, {{"robots.skirt", writeSkirt("slippery.yaml", "friction: 0.1\n").string()}});
  EXPECT_DOUBLE_EQ(slippery.physics.skirt_friction, 0.1);
  EXPECT_DOUBLE_EQ(slippery.physics.skirt_skirt_friction, 0.1);
}

// The URDF `zumotwin skirt` writes loads with the same collision as the in-memory replacement.
TEST(SkirtUrdf, GeneratedUrdfLoadsWithTheSkirtsShapes) {
  const fs::path stock = fs::path(ZT_SOURCE_ROOT) / "urdf/zumo32u4.urdf";
  skirt::SkirtDef d;
  d.style = skirt::WedgeStyle::Blunt;
  d.name = "blunt";
  const skirt::SkirtGeometry g = skirt::buildSkirt(d);
  SkirtFiles files;
  const fs::path dir = scratch("urdf_out");
  fs::create_directories(dir);
  std::ofstream(dir / files.band) << skirt::objText(skirt::bandMesh(g), {});
  std::ofstream(dir / files.plate) << skirt::objText(skirt::plateMesh(g), {});
  files.pieces.push_back("skirt_collision_0.obj");
  std::ofstream(dir / files.pieces[0]) << skirt::objText(skirt::prismMesh(g.pieces.at(0)), {});
  std::ofstream(dir / "zumo32u4_blunt.urdf") << skirtUrdfText(stock, g, files, "blunt.yaml");

  const BodyDescription loaded = loadBody(dir / "zumo32u4_blunt.urdf", BodyRole::Robot);
  const BodyDescription memory = withSkirt(loadBody(stock, BodyRole::Robot), g);
  EXPECT_EQ(loaded.shapes.size(), memory.shapes.size());
  EXPECT_NEAR(loaded.mass, memory.mass, 1e-12);
  const auto a = skirtShapes(loaded), b = skirtShapes(memory);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(a[0]->kind, ShapeKind::Cylinder);
  EXPECT_NEAR(a[0]->radius, b[0]->radius, 1e-9);
  ASSERT_EQ(a[1]->kind, ShapeKind::ConvexHull);
  double max_x_a = 0, max_x_b = 0;
  for (const Vec3& p : a[1]->hull_points) max_x_a = std::max(max_x_a, (a[1]->pose * p).x());
  for (const Vec3& p : b[1]->hull_points) max_x_b = std::max(max_x_b, (b[1]->pose * p).x());
  EXPECT_NEAR(max_x_a, max_x_b, 1e-6);  // OBJ keeps 1 um
  fs::remove_all(dir);
}

TEST(SkirtUrdf, UrdfWithoutASkirtLinkIsAnInputError) {
  const fs::path bad =
      writeSkirt("noskirt.urdf", "<robot name=\"x\"><link name=\"base_link\"/></robot>\n");
  EXPECT_THROW(skirtUrdfText(bad, skirt::buildSkirt({}), {}, "x.yaml"), InputError);
}

}  // namespace
}  // namespace zt::desc
