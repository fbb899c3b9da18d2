// physics.fast.gliding_pucks: a puck in the screen's plane, its screen friction applied to its
// speed and spin instead of a contact patch (physics_world.cpp, docs/fidelity.md).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/physics_world.hpp"
#include "test_bodies.hpp"

namespace zt::phys {
namespace {

using zt::testing::arenaBody;
using zt::testing::physicsAtFastRate;
using zt::testing::puckBody;
using zt::testing::robotBody;

constexpr double kG = 9.81;  // m/s^2

desc::PhysicsDef gliding(bool on, desc::Fidelity fidelity = desc::Fidelity::Fast) {
  desc::PhysicsDef def = physicsAtFastRate(fidelity);
  def.fast.gliding_pucks = on;
  return def;
}

double yaw(const Iso3& t) {
  return std::atan2(t.linear()(1, 0), t.linear()(0, 0));
}

// A brick struck at v slides v^2 / (2 mu g) and stops, upright and on the screen, as the
// contact patch of full's brick does.
TEST(GlidingPucks, StruckPuckSlidesItsFrictionDistanceAndStops) {
  auto slide = [](const desc::PhysicsDef& def) {
    auto w = std::make_unique<PhysicsWorld>(def, arenaBody());
    w->addPuck(puckBody(), Pose2{0.5, 0.5, 0.0});
    w->step();
    w->setPuckVelocity(0, Vec3(0.5, 0, 0), 0.0);
    for (int i = 0; i < 200; ++i) w->step();  // 1 s
    return w;
  };
  const desc::PhysicsDef def = gliding(true);
  const double expected = 0.5 * 0.5 / (2 * def.puck_friction * kG);  // m, 36 mm
  const auto glide = slide(def);
  const Iso3 end = glide->puckPose(0);
  EXPECT_NEAR(end.translation().x() - 0.5, expected, 0.5 * 0.5 / def.rate);  // a step's travel
  EXPECT_NEAR(end.translation().z(), 0.0, 1e-9);  // float rounding of the body frame
  EXPECT_EQ(end.translation().y(), 0.5);
  EXPECT_NEAR(Eigen::AngleAxisd(end.linear()).angle(), 0.0, 1e-12);
  EXPECT_EQ(glide->puckLinearVelocity(0).norm(), 0.0);
  const auto patch = slide(gliding(false, desc::Fidelity::Full));
  EXPECT_NEAR(patch->puckPose(0).translation().x() - 0.5, expected, 0.003);
}

// A brick set spinning stops after w^2 / (2 a), a = mu m g r / I_zz with r its corner radius: the
// torque of four corner points carrying its weight. As a plain box it turns the same.
TEST(GlidingPucks, SpinningPuckStopsAtItsCornersFrictionTorque) {
  auto spin = [](bool plain) {
    desc::PhysicsDef def = gliding(true);
    def.fast.plain_pucks = plain;
    auto w = std::make_unique<PhysicsWorld>(def, arenaBody());
    w->addPuck(puckBody(), Pose2{0.5, 0.5, 0.0});
    w->setPuckVelocity(0, Vec3::Zero(), 10.0);
    for (int i = 0; i < 200; ++i) w->step();
    EXPECT_EQ(w->puckPose(0).translation().x(), 0.5);
    return yaw(w->puckPose(0));
  };
  const desc::PhysicsDef def = gliding(true);
  const desc::BodyDescription brick = puckBody();
  const double r = std::hypot(0.0159, 0.0159);  // m
  const double accel = def.puck_friction * brick.mass * kG * r / brick.inertia(2, 2);
  const double turned = spin(false);
  EXPECT_NEAR(turned, 10.0 * 10.0 / (2 * accel), 0.5 * 10.0 / def.rate);  // half a step's turn
  EXPECT_NEAR(spin(true), turned, 1e-5);
}

// Pushed by a robot into a wall, a gliding puck stops at the wall (it jams, it does not climb or
// pass), and it never meets the screen.
TEST(GlidingPucks, PuckPushedIntoAWallJamsThereOnTheScreen) {
  auto w = std::make_unique<PhysicsWorld>(gliding(true), arenaBody());
  w->addRobot(robotBody(), desc::DriveDef{}, Pose2{1.40, 0.46, 0.0});
  w->addPuck(puckBody(), Pose2{1.50, 0.46, 0.0});
  double screen_depth = 0.0;       // m
  for (int i = 0; i < 800; ++i) {  // 4 s at 0.2 m/s: the robot reaches the wall in about 1 s
    w->setBeltSpeeds(0, 0.2, 0.2);
    screen_depth = std::max(screen_depth, w->step().max_puck_screen_penetration);
  }
  const Iso3 puck = w->puckPose(0);
  EXPECT_NEAR(puck.translation().x(), 1.649 - 0.0159, 0.003);
  EXPECT_NEAR(puck.translation().z(), 0.0, 1e-9);
  EXPECT_EQ(screen_depth, 0.0);
}

// A corner squeeze can push a brick deep into a wall beside the corner. Fast's grown walls close
// the corners and reach below the screen, so the wall's inner face is the nearest way out and the
// brick comes back onto the screen (with the URDF's wall ends and bottoms it was pushed along the
// wall into the next one, or down, and stayed in the wall).
TEST(GlidingPucks, PuckPushedIntoAWallBesideACornerComesBackOut) {
  auto w = std::make_unique<PhysicsWorld>(gliding(true), arenaBody());
  w->addPuck(puckBody(), Pose2{-0.020, 0.012, 0.0});  // 36 mm into the west wall, 4 mm south
  for (int i = 0; i < 100; ++i) w->step();            // 0.5 s
  const Vec3 p = w->puckPose(0).translation();
  EXPECT_GT(p.x(), 0.0159 - 0.001);  // m, its half width: on the screen again
  EXPECT_GT(p.y(), 0.0159 - 0.001);
}

// Full ignores the key; at fast it changes the run.
TEST(GlidingPucks, OnlyFastGlides) {
  auto hash = [](const desc::PhysicsDef& def) {
    PhysicsWorld w(def, arenaBody());
    w.addPuck(puckBody(), Pose2{0.5, 0.5, 0.0}, 0.002);
    for (int i = 0; i < 100; ++i) w.step();
    return w.stateHash();
  };
  EXPECT_EQ(hash(gliding(true, desc::Fidelity::Full)), hash(gliding(false, desc::Fidelity::Full)));
  EXPECT_NE(hash(gliding(true)), hash(gliding(false)));
}

}  // namespace
}  // namespace zt::phys
