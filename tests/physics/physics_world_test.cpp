#include "physics/physics_world.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "test_bodies.hpp"

namespace zt::phys {
namespace {

using zt::testing::arenaBody;
using zt::testing::kGauge;
using zt::testing::physicsAtFastRate;
using zt::testing::puckBody;
using zt::testing::robotBody;

struct Drive {
  double left;
  double right;
};

// Drives one robot from the arena centre with fixed belt speeds; returns the world afterwards.
std::unique_ptr<PhysicsWorld> driveAlone(Drive d, double seconds, desc::DriveDef drive = {}) {
  desc::PhysicsDef def;
  auto world = std::make_unique<PhysicsWorld>(def, arenaBody());
  world->addRobot(robotBody(), drive, Pose2{0.8, 0.46, 0.0});
  const auto steps = static_cast<int>(seconds / world->timeStep());
  for (int i = 0; i < steps; ++i) {
    world->setBeltSpeeds(0, d.left, d.right);
    world->step();
  }
  return world;
}

TEST(PhysicsWorld, RobotDrivesStraightAtTheBeltSpeed) {
  auto w = driveAlone({0.2, 0.2}, 1.0);
  EXPECT_NEAR(w->robotLinearVelocity(0).x(), 0.2, 0.004);
  EXPECT_NEAR(w->robotLinearVelocity(0).y(), 0.0, 0.002);
  EXPECT_NEAR(w->robotPose(0).translation().y(), 0.46, 0.002);
}

TEST(PhysicsWorld, RobotWithoutBeltMotionStaysPut) {
  auto w = driveAlone({0.0, 0.0}, 1.0);
  EXPECT_NEAR(w->robotPose(0).translation().x(), 0.8, 1e-4);
  EXPECT_NEAR(w->robotPose(0).translation().y(), 0.46, 1e-4);
}

TEST(PhysicsWorld, SpinRateFollowsGaugeAndSteeringEfficiency) {
  desc::DriveDef drive;
  drive.steering_efficiency = 1.0;
  auto w = driveAlone({-0.1, 0.1}, 1.0, drive);
  EXPECT_NEAR(w->robotAngularVelocity(0).z(), 0.2 / kGauge, 0.05 * 0.2 / kGauge);
  drive.steering_efficiency = 0.5;
  w = driveAlone({-0.1, 0.1}, 1.0, drive);
  EXPECT_NEAR(w->robotAngularVelocity(0).z(), 0.5 * 0.2 / kGauge, 0.05 * 0.1 / kGauge);
}

TEST(PhysicsWorld, TractionIsZeroAtSteadySpeedAndLargePushingAWall) {
  auto w = driveAlone({0.2, 0.2}, 1.0);
  EXPECT_NEAR(w->traction(0).left, 0.0, 0.05);
  // From the centre at 0.3 m/s the east wall (x = 1.649) is reached in ~2.5 s.
  w = driveAlone({0.3, 0.3}, 4.0);
  EXPECT_LT(w->robotPose(0).translation().x(), 1.649 - 0.10);
  const double mu_n_half = 1.0 * 0.34 * 9.81 / 2;
  EXPECT_GT(w->traction(0).left, 0.5 * mu_n_half);
  EXPECT_LT(w->traction(0).left, 1.2 * mu_n_half);
}

TEST(PhysicsWorld, RestingPuckStaysStill) {
  desc::PhysicsDef def;
  PhysicsWorld w(def, arenaBody());
  w.addPuck(puckBody(), Pose2{0.5, 0.5, 0.3});
  double max_depth = 0;
  for (int i = 0; i < 500; ++i)
    max_depth = std::max(max_depth, w.step().max_puck_screen_penetration);
  EXPECT_NEAR(w.puckPose(0).translation().x(), 0.5, 1e-5);
  EXPECT_NEAR(w.puckPose(0).translation().z(), 0.0, 5e-4);
  EXPECT_LT(max_depth, 5e-4);
}

TEST(PhysicsWorld, SameStepsGiveTheSameStateHash) {
  auto a = driveAlone({0.3, 0.1}, 0.5);
  auto b = driveAlone({0.3, 0.1}, 0.5);
  EXPECT_EQ(a->stateHash(), b->stateHash());
  auto c = driveAlone({0.3, 0.11}, 0.5);
  EXPECT_NE(a->stateHash(), c->stateHash());
}

// Bullet's GJK/EPA found no contact for a puck face pressed flat on the skirt cylinder until it
// was 4-8 mm deep; the SAT path must report it at once, at its true depth, with a level normal.
TEST(PhysicsWorld, PuckFacePressedOnTheSkirtGivesAContactAtOnce) {
  for (double overlap : {0.0005, 0.002, 0.004}) {
    desc::PhysicsDef def;
    PhysicsWorld w(def, arenaBody());
    w.addRobot(robotBody(), {}, Pose2{0.5, 0.5, 0.0});
    const double half = 0.0318 / 2;
    w.addPuck(puckBody(), Pose2{0.5, 0.5 + zt::testing::kSkirtRadius + half - overlap, 0.0});
    const StepHealth h = w.step();
    EXPECT_GT(h.max_robot_puck_penetration, 0.5 * overlap) << overlap;
    EXPECT_LT(h.max_robot_puck_penetration, overlap + 0.0005) << overlap;
  }
}

// Robot B drives past robot A (tracks stopped) with their skirts overlapping by 8 mm. A skirt
// contact's normal passes through A's centre, so without friction B only shoves A aside; with
// skirt-on-skirt friction B's skirt drags A's round, clockwise (B passes on A's left).
double yawOfARobotBrushedPast(double skirt_skirt_friction) {
  desc::PhysicsDef def;
  def.skirt_skirt_friction = skirt_skirt_friction;
  PhysicsWorld w(def, arenaBody());
  w.addRobot(robotBody(), {}, Pose2{0.8, 0.46, 0.0});
  w.addRobot(robotBody(), {}, Pose2{0.5, 0.46 + 2 * zt::testing::kSkirtRadius - 0.008, 0.0});
  for (int i = 0; i < static_cast<int>(2.5 / w.timeStep()); ++i) {
    w.setBeltSpeeds(0, 0.0, 0.0);
    w.setBeltSpeeds(1, 0.2, 0.2);
    w.step();
  }
  const Eigen::Matrix3d r = w.robotPose(0).rotation();
  return std::atan2(r(1, 0), r(0, 0));
}

TEST(PhysicsWorld, SkirtOnSkirtFrictionTurnsARobotThatIsBrushedPast) {
  const double slippery = yawOfARobotBrushedPast(0.0);
  const double grippy = yawOfARobotBrushedPast(1.0);
  EXPECT_LT(std::abs(slippery), 0.02) << slippery;
  EXPECT_LT(grippy, slippery - 0.3) << grippy << " against " << slippery;
}

TEST(PhysicsWorld, RayHitsAWallAtItsDistance) {
  desc::PhysicsDef def;
  PhysicsWorld w(def, arenaBody());
  auto hit = w.rayCast(Vec3(1.0, 0.5, 0.02), Vec3(2.0, 0.5, 0.02));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, 0.649, 1e-3);
  EXPECT_EQ(hit->body.kind, BodyKind::Arena);
}

// A puck at (0.5, 0.5) and a robot at (1.0, 0.5); short vertical rays above the screen, as the
// phototransistors cast them (from above the puck: a ray that starts inside a body misses it).
TEST(PhysicsWorld, RaysAgainstTheBodiesNearAFootprintHitWhatRayCastHits) {
  desc::PhysicsDef def;
  PhysicsWorld w(def, arenaBody());
  w.addPuck(puckBody(), Pose2{0.5, 0.5, 0.0});
  const int robot = w.addRobot(robotBody(), desc::DriveDef{}, Pose2{1.0, 0.5, 0.0});
  std::vector<int> near;
  const auto nearAt = [&](double x, std::optional<int> skip = std::nullopt) {
    near = w.bodiesNear(Vec3(x - 0.002, 0.498, 0.0002), Vec3(x + 0.002, 0.502, 0.02), skip);
    return near;
  };
  EXPECT_TRUE(nearAt(0.3).empty()) << "the screen alone is never near";
  ASSERT_EQ(nearAt(0.5).size(), 1u);
  const Vec3 top(0.5, 0.5, 0.02), bottom(0.5, 0.5, 0.0002);
  EXPECT_TRUE(w.rayHitsAny(near, top, bottom));
  EXPECT_TRUE(w.rayCast(top, bottom).has_value());
  const Vec3 beside_top(0.5, 0.52, 0.02), beside_bottom(0.5, 0.52, 0.0002);  // puck is 16 mm
  EXPECT_FALSE(w.rayHitsAny(near, beside_top, beside_bottom));
  EXPECT_FALSE(w.rayCast(beside_top, beside_bottom).has_value());
  EXPECT_EQ(nearAt(1.0).size(), 1u) << "the robot's skirt reaches under its own centre";
  EXPECT_TRUE(nearAt(1.0, robot).empty()) << "skipped: a sensor's own robot";
}

// A robot at (1.0, 0.5) facing +x: vertical rays from above its skirt (z 0.002-0.027 m, the circle
// r 0.069 m and the wedge to x + 0.119 m). Its box's corner lies outside both, where the bodies'
// bounding spheres let rayHitsAny skip the cast; just inside the circle's edge and near the
// wedge's apex the rays still hit, as Bullet's own rayTest says.
TEST(PhysicsWorld, RaysThroughARobotsBoxCornerMissAndRaysJustInsideItsSkirtHit) {
  desc::PhysicsDef def;
  PhysicsWorld w(def, arenaBody());
  w.addRobot(robotBody(), desc::DriveDef{}, Pose2{1.0, 0.5, 0.0});
  const auto hitsAt = [&](double x, double y) {
    const Vec3 top(x, y, 0.04), bottom(x, y, 0.0002);
    const std::vector<int> near =
        w.bodiesNear(Vec3(x - 0.001, y - 0.001, 0.0002), Vec3(x + 0.001, y + 0.001, 0.04), {});
    EXPECT_EQ(near.size(), 1u) << "the robot's box covers (" << x << ", " << y << ")";
    const bool hits = w.rayHitsAny(near, top, bottom);
    EXPECT_EQ(hits, w.rayCast(top, bottom).has_value()) << "at (" << x << ", " << y << ")";
    return hits;
  };
  const double d = std::numbers::sqrt2 / 2;  // cos 45 degrees
  EXPECT_FALSE(hitsAt(1.0 - 0.085 * d, 0.5 + 0.085 * d)) << "the box's corner, 85 mm out";
  EXPECT_TRUE(hitsAt(1.0 - 0.068 * d, 0.5 + 0.068 * d)) << "1 mm inside the circle";
  EXPECT_TRUE(hitsAt(1.0 + 0.115, 0.5)) << "4 mm behind the wedge's apex";
  EXPECT_FALSE(hitsAt(1.0 + 0.1, 0.5 + 0.03)) << "beside the wedge";
}

}  // namespace
}  // namespace zt::phys

namespace zt::phys {
namespace {

// A contact point deeper than physics.max_contact_depth is taken as a collision-detection failure:
// dropped before the solver (the puck stays where it was put) and counted. A shallower one is kept.
TEST(PhysicsWorld, ContactDeeperThanTheLimitIsDroppedAndCounted) {
  for (const double limit : {0.001, 0.05}) {
    desc::PhysicsDef def;
    def.max_contact_depth = limit;
    PhysicsWorld w(def, arenaBody());
    w.addRobot(robotBody(), {}, Pose2{0.5, 0.5, 0.0});
    const double half = 0.0318 / 2, overlap = 0.004;
    const double y0 = 0.5 + zt::testing::kSkirtRadius + half - overlap;
    w.addPuck(puckBody(), Pose2{0.5, y0, 0.0});
    const StepHealth h = w.step();
    if (limit < overlap) {
      EXPECT_GT(h.rejected_contacts, 0) << limit;
      EXPECT_LT(h.max_robot_puck_penetration, limit) << limit;
      EXPECT_NEAR(w.puckPose(0).translation().y(), y0, 1e-4) << limit;
    } else {
      EXPECT_EQ(h.rejected_contacts, 0) << limit;
      EXPECT_GT(h.max_robot_puck_penetration, 0.5 * overlap) << limit;
    }
  }
}

desc::PhysicsDef withPlainPucks(bool plain_pucks, desc::Fidelity fidelity) {
  desc::PhysicsDef def = physicsAtFastRate(fidelity);
  def.fast.plain_pucks = plain_pucks;
  def.fast.gliding_pucks = false;  // these pucks rest on the screen through their contact patch
  return def;
}

// physics.fast.plain_pucks on a brick whose centre of mass is 1.5 mm above its box's centre, as in
// urdf/lego_4x4_brick.urdf: as a plain box it is another rigid body (its centre of mass at the
// box's centre), yet the box is where the URDF puts it, so it rests with its floor on the screen
// as the compound does. Full ignores the key.
TEST(PhysicsWorld, FastPlainPuckRestsWhereItsCompoundRests) {
  desc::BodyDescription brick = puckBody();
  brick.com = Vec3(0, 0, 0.0063);  // m
  auto settle = [&](const desc::PhysicsDef& def) {
    auto w = std::make_unique<PhysicsWorld>(def, arenaBody());
    w->addPuck(brick, Pose2{0.5, 0.5, 0.3}, 0.003);
    for (int i = 0; i < 200; ++i) w->step();  // 1 s
    return w;
  };
  const auto compound = settle(withPlainPucks(false, desc::Fidelity::Fast));
  const auto plain = settle(withPlainPucks(true, desc::Fidelity::Fast));
  for (const auto* w : {compound.get(), plain.get()}) {
    EXPECT_NEAR(w->puckPose(0).translation().z(), 0.0, 5e-4);
    EXPECT_NEAR(w->puckPose(0).translation().x(), 0.5, 1e-5);
    EXPECT_NEAR(Eigen::AngleAxisd(w->puckPose(0).linear()).angle(), 0.3, 1e-4);
  }
  EXPECT_NE(plain->stateHash(), compound->stateHash());
  EXPECT_EQ(settle(withPlainPucks(true, desc::Fidelity::Full))->stateHash(),
            settle(withPlainPucks(false, desc::Fidelity::Full))->stateHash());
}

}  // namespace
}  // namespace zt::phys
