// The control tick reads the front proximity sensors only for a controller that uses them.
#include <gtest/gtest.h>

#include "description/world_loader.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

// A robot whose wedge tip is 3 cm from the right wall, facing it.
desc::WorldDescription facingTheWall(const std::string& controller) {
  return zt::test::publishedLine({{"robots.count", "1"},
                                  {"robots.poses", "[[1.50, 0.464, 0.0]]"},
                                  {"robots.controller", controller},
                                  {"pucks.count", "0"},
                                  {"trial.duration", "1"}});
}

TEST(ProximityReadings, AWanderingRobotFacingANearWallReadsItsCounts) {
  World world(facingTheWall("{type: wander}"));
  world.step();
  EXPECT_GE(world.readings(0).prox_left_leds, 3);
  EXPECT_GE(world.readings(0).prox_right_leds, 3);
}

TEST(ProximityReadings, AnOc2RobotLeavesThemZeroAsItsFirmwareNeverReadsThem) {
  World world(facingTheWall("{type: oc2}"));
  world.step();
  EXPECT_EQ(world.readings(0).prox_left_leds, 0);
  EXPECT_EQ(world.readings(0).prox_right_leds, 0);
}

}  // namespace
}  // namespace zt::sim
