#include "sensors/proximity.hpp"

#include <gtest/gtest.h>

#include "physics/test_bodies.hpp"

namespace zt::sensors {
namespace {

TEST(Proximity, CountsFallWithDistanceThroughTheSixBrightnessLevels) {
  const double range = 0.30;
  EXPECT_EQ(proximityCounts(0.0, range), 6);
  // Level k sees up to range * sqrt(level_k / 120): 4 -> 0.0548 m, 15 -> 0.106 m, 120 -> 0.30 m.
  EXPECT_EQ(proximityCounts(0.05, range), 6);
  EXPECT_EQ(proximityCounts(0.06, range), 5);
  EXPECT_EQ(proximityCounts(0.10, range), 5);
  EXPECT_EQ(proximityCounts(0.11, range), 4);
  EXPECT_EQ(proximityCounts(0.29, range), 1);
  EXPECT_EQ(proximityCounts(0.31, range), 0);
}

// A robot at the arena centre facing the east wall from a known distance.
ProximityReading readFacingWall(double gap) {
  desc::PhysicsDef def;
  phys::PhysicsWorld world(def, zt::testing::arenaBody());
  const double sensor_x = 0.043;  // m, proximity_front frame ahead of the body origin
  const Pose2 pose{1.649 - gap - sensor_x, 0.464, 0.0};
  world.addRobot(zt::testing::robotBody(), {}, pose);
  Iso3 sensor = Iso3::Identity();
  sensor.translation() = Vec3(sensor_x, 0, 0.020);
  return readProximity(world, 0, world.robotPose(0), sensor, ProximityDef{});
}

TEST(Proximity, AWallAheadIsSeenByBothLedsAtItsDistance) {
  // The cone's rays leave at 5-35 degrees, so the nearest hit is about gap / cos(5 deg).
  const ProximityReading near = readFacingWall(0.08);
  EXPECT_EQ(near.left_leds, proximityCounts(0.08 / std::cos(0.09), 0.30));
  EXPECT_EQ(near.right_leds, near.left_leds);
  const ProximityReading far = readFacingWall(0.5);
  EXPECT_EQ(far.left_leds, 0);
  EXPECT_EQ(far.right_leds, 0);
}

TEST(Proximity, TheRobotsOwnSkirtIsNotSeen) {
  desc::PhysicsDef def;
  phys::PhysicsWorld world(def, zt::testing::arenaBody());
  world.addRobot(zt::testing::robotBody(), {}, Pose2{0.8, 0.464, 0.0});
  Iso3 sensor = Iso3::Identity();
  sensor.translation() = Vec3(0.043, 0, 0.020);
  const ProximityReading r = readProximity(world, 0, world.robotPose(0), sensor, ProximityDef{});
  EXPECT_EQ(r.left_leds, 0);
  EXPECT_EQ(r.right_leds, 0);
}

}  // namespace
}  // namespace zt::sensors
