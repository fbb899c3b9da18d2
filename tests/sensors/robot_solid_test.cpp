// RobotSolid: exact ray entry into a body's collision shapes, checked against hand-computed
// distances for each shape kind, and against the Zumo's own URDF from outside.
#include "sensors/robot_solid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "description/urdf_loader.hpp"

namespace zt::sensors {
namespace {

desc::CollisionShape box(const Vec3& size, const Vec3& at) {
  desc::CollisionShape s;
  s.kind = desc::ShapeKind::Box;
  s.box_size = size;
  s.pose.translation() = at;
  return s;
}

desc::BodyDescription bodyWith(std::vector<desc::CollisionShape> shapes) {
  desc::BodyDescription b;
  b.shapes = std::move(shapes);
  return b;
}

TEST(RobotSolid, RayEntersABoxAtItsNearFace) {
  const RobotSolid solid(bodyWith({box({0.2, 0.2, 0.2}, {1, 0, 0})}));
  const auto t = solid.entry(Vec3::Zero(), Vec3::UnitX(), 5.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 0.9, 1e-12);
}

TEST(RobotSolid, RayMissesWhatLiesBeyondItsLength) {
  const RobotSolid solid(bodyWith({box({0.2, 0.2, 0.2}, {1, 0, 0})}));
  EXPECT_FALSE(solid.entry(Vec3::Zero(), Vec3::UnitX(), 0.89));
  EXPECT_FALSE(solid.entry(Vec3::Zero(), Vec3::UnitY(), 5.0));
  EXPECT_FALSE(solid.entry(Vec3::Zero(), -Vec3::UnitX(), 5.0));
}

TEST(RobotSolid, RayEntersAnUprightCylinderThroughItsSideAndItsCap) {
  desc::CollisionShape c;
  c.kind = desc::ShapeKind::Cylinder;
  c.radius = 0.1;
  c.length = 0.04;
  c.pose.translation() = Vec3(1, 0, 0.02);
  const RobotSolid solid(bodyWith({c}));
  const auto side = solid.entry(Vec3(0, 0, 0.02), Vec3::UnitX(), 5.0);
  ASSERT_TRUE(side);
  EXPECT_NEAR(*side, 0.9, 1e-12);
  const auto cap = solid.entry(Vec3(1.05, 0, 1.0), -Vec3::UnitZ(), 5.0);
  ASSERT_TRUE(cap);
  EXPECT_NEAR(*cap, 0.96, 1e-12);
  // Past the rim, clear of the curved side.
  EXPECT_FALSE(solid.entry(Vec3(1.11, 0, 1.0), -Vec3::UnitZ(), 5.0));
}

TEST(RobotSolid, RayEntersASphereAtItsSurface) {
  desc::CollisionShape s;
  s.kind = desc::ShapeKind::Sphere;
  s.radius = 0.05;
  s.pose.translation() = Vec3(0, 2, 0);
  const RobotSolid solid(bodyWith({s}));
  const auto t = solid.entry(Vec3::Zero(), Vec3::UnitY(), 5.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 1.95, 1e-12);
}

TEST(RobotSolid, ConvexHullOfATetrahedronHasFourFacesAndIsEnteredOnTheRightOne) {
  const std::vector<Vec3> tet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.2}};
  EXPECT_EQ(hullPlanes(tet).size(), 4u);  // the inner point adds no face
  desc::CollisionShape h;
  h.kind = desc::ShapeKind::ConvexHull;
  h.hull_points = tet;
  const RobotSolid solid(bodyWith({h}));
  // Down the diagonal onto the face x + y + z = 1 from (1, 1, 1): distance (3 - 1) / sqrt(3).
  const Vec3 d = -Vec3(1, 1, 1).normalized();
  const auto t = solid.entry(Vec3(1, 1, 1), d, 5.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.0 / std::sqrt(3.0), 1e-12);
}

TEST(RobotSolid, RayStartingInsideEntersAtZero) {
  const RobotSolid solid(bodyWith({box({0.2, 0.2, 0.2}, {0, 0, 0})}));
  const auto t = solid.entry(Vec3::Zero(), Vec3::UnitX(), 5.0);
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, 0.0);
}

TEST(RobotSolid, TheNearestOfSeveralShapesWins) {
  const RobotSolid solid(
      bodyWith({box({0.2, 0.2, 0.2}, {2, 0, 0}), box({0.2, 0.2, 0.2}, {1, 0, 0})}));
  const auto t = solid.entry(Vec3::Zero(), Vec3::UnitX(), 5.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 0.9, 1e-12);
}

TEST(RobotSolid, ZumoSkirtStopsALevelRayAtItsRadius) {
  const desc::BodyDescription zumo =
      desc::loadBody(ZT_SOURCE_ROOT "/urdf/zumo32u4.urdf", desc::BodyRole::Robot);
  const RobotSolid solid(zumo);
  EXPECT_EQ(solid.partCount(), zumo.shapes.size());
  // From behind the robot (its skirt circle, radius 69 mm, faces -x), 1 cm above the screen.
  const auto t = solid.entry(Vec3(-0.5, 0, 0.01), Vec3::UnitX(), 1.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 0.5 - 0.069, 1e-9);
  // Above everything on the robot.
  EXPECT_FALSE(solid.entry(Vec3(-0.5, 0, 0.3), Vec3::UnitX(), 1.0));
}

}  // namespace
}  // namespace zt::sensors
