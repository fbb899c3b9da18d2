// Pucks off the screen's plane (sim/world.hpp puckLifted): a figure of every run, since squeezed
// plates ride onto each other at full and gliding pucks never can (docs/health.md).
#include <gtest/gtest.h>

#include "sim/world.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

desc::BodyDescription puckOf(const std::string& urdf) {
  return zt::test::publishedLine({{"pucks.urdf", urdf}}).pucks.body;
}

TEST(LiftedPucks, ThePuckLiftHeightIsHalfTheShippedPucksCollisionHeight) {
  EXPECT_NEAR(puckLiftHeight(puckOf("urdf/lego_4x4_plate.urdf")), 0.0016, 1e-9);  // 3.2 mm plate
  EXPECT_NEAR(puckLiftHeight(puckOf("urdf/lego_4x4_brick.urdf")), 0.0048, 1e-9);  // 9.6 mm brick
}

TEST(LiftedPucks, APlateOnTheScreenIsNotLiftedOnAnotherPlateOrOnItsEdgeItIs) {
  const double h = 0.0016;  // m, the 4 x 4 plate's
  EXPECT_FALSE(puckLifted({0.8, 0.4, 0.0}, h));
  EXPECT_FALSE(puckLifted({0.8, 0.4, -0.0005}, h));  // pressed into the screen
  EXPECT_FALSE(puckLifted({0.8, 0.4, 0.0012}, h));   // tipped over a robot's track
  EXPECT_TRUE(puckLifted({0.8, 0.4, 0.0032}, h));    // on another plate
  EXPECT_TRUE(puckLifted({0.8, 0.4, 0.016}, h));     // on its edge against a wall
}

TEST(LiftedPucks, EveryPuckIsSampledAtEveryControlTickAndPucksLyingFlatAreNotLifted) {
  World w(zt::test::publishedLine({{"robots.count", "1"}, {"pucks.count", "12"}}));
  const int control_ticks = 50;  // 1 s at robots.control_rate 50 Hz
  while (w.time() < 1.0 - 1e-9) w.step();
  EXPECT_EQ(w.health().puck_ticks, 12 * control_ticks);
  EXPECT_EQ(w.health().lifted_puck_ticks, 0);
  EXPECT_EQ(w.health().liftedPuckFraction(), 0.0);
  EXPECT_EQ(w.liftedPucks(), 0);
}

}  // namespace
}  // namespace zt::sim
