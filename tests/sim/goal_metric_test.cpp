// The goal metric on hand-placed pucks: a 4x4 brick (31.8 mm square) inside, touching, outside
// and straddling the edge of the goal mask, first on a bare mask, then in a world.
#include "sim/goal_metric.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "description/world_loader.hpp"
#include "sensors/png_writer.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

constexpr double kHalf = 0.0159;  // m, half the 4x4 brick's side

Polygon brick(double x, double y, double yaw = 0.0) {
  const Polygon square{{-kHalf, -kHalf}, {kHalf, -kHalf}, {kHalf, kHalf}, {-kHalf, kHalf}};
  return placed(square, Pose2{x, y, yaw});
}

// 1.0 x 0.5 m at 10 x 5 px (0.1 m pixels); goal = columns 4 and 5, i.e. x in [0.4, 0.6].
ImageRgba8 stripeMask() {
  ImageRgba8 m = ImageRgba8::filled(10, 5, Rgba8{255, 255, 255, 255});
  for (int y = 0; y < 5; ++y) {
    m.set(4, y, Rgba8{0, 0, 0, 255});
    m.set(5, y, Rgba8{0, 0, 0, 255});
  }
  return m;
}

MaskOverlap on(const Polygon& p) {
  return footprintOnMask(p, stripeMask(), 1.0, 0.5);
}

TEST(GoalMetric, ABrickInsideTheGoalIsWhollyIn) {
  EXPECT_EQ(on(brick(0.5, 0.25)), MaskOverlap::Whole);
  EXPECT_EQ(on(brick(0.42, 0.05, 0.3)), MaskOverlap::Whole);
}

TEST(GoalMetric, ABrickReachingTheGoalTouchesIt) {
  EXPECT_EQ(on(brick(0.39, 0.25)), MaskOverlap::Partial);  // 6 mm over the edge at x = 0.4
}

TEST(GoalMetric, ABrickStraddlingTheEdgeTouches) {
  EXPECT_EQ(on(brick(0.6, 0.25)), MaskOverlap::Partial);
  EXPECT_EQ(on(brick(0.4, 0.45)), MaskOverlap::Partial);
}

TEST(GoalMetric, ABrickOutsideDoesNotCount) {
  EXPECT_EQ(on(brick(0.3, 0.25)), MaskOverlap::None);
  EXPECT_EQ(on(brick(0.38, 0.25)), MaskOverlap::None);  // 4 mm short of the edge
}

TEST(GoalMetric, TheFootprintTurnsWithThePuck) {
  // At 45 deg the half-diagonal 22.5 mm reaches past x = 0.4; square on it stops 4 mm short.
  EXPECT_EQ(on(brick(0.38, 0.25, std::numbers::pi / 4)), MaskOverlap::Partial);
}

// A brick turned 45 deg is a diamond: its bounding box reaches 2.5 mm into the goal pixel's corner
// (x >= 0.4, y >= 0.2) while the diamond stops 17.5 mm short of it (|dx| + |dy| = 40 mm against a
// half-diagonal of 22.5 mm). Judged by its bounding box alone (the polygon's own edge axes
// skipped) it would touch.
TEST(GoalMetric, ARotatedBrickWhoseBoundingBoxOverlapsTheGoalButItsFootprintDoesNotIsOut) {
  ImageRgba8 m = ImageRgba8::filled(10, 5, Rgba8{255, 255, 255, 255});
  m.set(4, 2, Rgba8{0, 0, 0, 255});  // x in [0.4, 0.5], y in [0.2, 0.3]
  EXPECT_EQ(footprintOnMask(brick(0.38, 0.18, std::numbers::pi / 4), m, 1.0, 0.5),
            MaskOverlap::None);
  // Moved 20 mm towards the pixel along the diagonal, the diamond's tip is inside it.
  EXPECT_EQ(footprintOnMask(brick(0.395, 0.195, std::numbers::pi / 4), m, 1.0, 0.5),
            MaskOverlap::Partial);
}

TEST(GoalMetric, OffTheImageIsNotGoal) {
  ImageRgba8 all = ImageRgba8::filled(10, 5, Rgba8{0, 0, 0, 255});
  EXPECT_EQ(footprintOnMask(brick(0.5, 0.25), all, 1.0, 0.5), MaskOverlap::Whole);
  EXPECT_EQ(footprintOnMask(brick(0.995, 0.25), all, 1.0, 0.5), MaskOverlap::Partial);
}

TEST(GoalMetric, CountsTouchingWhollyAndTheProportion) {
  const GoalCount c =
      countOnGoal({brick(0.5, 0.25), brick(0.39, 0.25), brick(0.3, 0.25), brick(0.6, 0.1)},
                  stripeMask(), 1.0, 0.5);
  EXPECT_EQ(c.pucks, 4);
  EXPECT_EQ(c.touching, 3);
  EXPECT_EQ(c.wholly, 1);
  EXPECT_DOUBLE_EQ(c.proportion(), 0.75);
}

// The same in a world: pucks.poses on a 16 x 8 px mask whose right half is goal (x >= 0.8245 m).
TEST(GoalMetric, TheWorldScoresItsPucksOnTheEvalMask) {
  const auto eval = zt::testing::writePng("goal_right_half.png", 16, 8,
                                          [](int c, int) { return c >= 8 ? 0 : 255; });
  const double edge = 1.649 / 2;
  const std::string poses = "[[" + std::to_string(edge + kHalf + 0.002) + ", 0.2], [" +
                            std::to_string(edge - kHalf + 0.002) + ", 0.35], [" +
                            std::to_string(edge) + ", 0.5], [" +
                            std::to_string(edge - kHalf - 0.002) + ", 0.65], [0.4, 0.8]]";
  const auto d = zt::test::publishedLine({{"robots.count", "0"},
                                          {"arena.field", eval.string()},
                                          {"arena.eval", eval.string()},
                                          {"pucks.count", "5"},
                                          {"pucks.poses", poses}});
  World w(d);
  for (int i = 0; i < 50; ++i) w.step();  // the pucks settle on the screen and stay put
  const auto c = w.goalCount();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->pucks, 5);
  EXPECT_EQ(c->wholly, 1);    // 2 mm inside
  EXPECT_EQ(c->touching, 3);  // + reaching 2 mm in, + centred on the edge
}

TEST(GoalMetric, NoEvalMaskNoScore) {
  const auto d = zt::test::publishedLine(
      {{"robots.count", "0"}, {"pucks.count", "1"}, {"arena.eval", "\"\""}});
  EXPECT_FALSE(World(d).goalCount().has_value());
}

}  // namespace
}  // namespace zt::sim
