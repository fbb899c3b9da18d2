// Whole-robot behaviour from the shipped URDFs: tiny worlds, answers computable by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "description/world_loader.hpp"
#include "physics/motor.hpp"
#include "sim/world.hpp"

namespace zt::sim {
namespace {

constexpr double kGauge = 0.085;  // m, urdf/zumo32u4.urdf track centres

// One robot at `pose` with a constant command, no pucks unless given.
desc::WorldDescription oneRobot(const std::string& pose, int left, int right,
                                const std::string& pucks = "[]", int puck_count = 0,
                                double duration = 4.0) {
  return desc::loadWorld("worlds/line.yaml",
                         {{"robots.count", "1"},
                          {"robots.poses", "[" + pose + "]"},
                          {"robots.controller", "{type: constant, left: " + std::to_string(left) +
                                                    ", right: " + std::to_string(right) + "}"},
                          {"pucks.count", std::to_string(puck_count)},
                          {"pucks.poses", pucks},
                          {"trial.duration", std::to_string(duration)}});
}

void runFor(World& w, double seconds) {
  const auto steps = std::llround(seconds * w.description().physics.rate);
  for (long long i = 0; i < steps; ++i) w.step();
}

double beltSpeedFor(int command) {
  return command / 400.0 * phys::gearboxFor(75).free_speed;
}

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

TEST(TrackedRobot, DrivesStraightAtCommandedSpeed) {
  World w(oneRobot("[0.3, 0.464, 0.0]", 200, 200));
  runFor(w, 1.0);  // 20 motor time constants: at speed
  const Pose2 a = w.robot(0).pose;
  runFor(w, 1.0);
  const Pose2 b = w.robot(0).pose;
  EXPECT_NEAR(b.x - a.x, beltSpeedFor(200), 0.02 * beltSpeedFor(200));
  EXPECT_NEAR(b.y, 0.464, 0.003);
  EXPECT_NEAR(b.yaw, 0.0, 0.01);
}

TEST(TrackedRobot, SpinsInPlaceAtTheRateTheCalibratedTrackWidthPredicts) {
  World w(oneRobot("[0.8, 0.46, 0.0]", -200, 200));
  runFor(w, 1.0);
  const Pose2 a = w.robot(0).pose;
  runFor(w, 0.5);
  const Pose2 b = w.robot(0).pose;
  // A spin loads the motors (lateral friction resists the yaw), so the belts run below the
  // unloaded speed; the calibrated track width relates yaw rate to the belt speeds that ran.
  const auto [left, right] = w.beltSpeedsUsed(0);
  ASSERT_LT(right, beltSpeedFor(200));
  const double eta = w.description().robots.drive.steering_efficiency;
  const double predicted = eta * (right - left) / kGauge;  // rad/s
  EXPECT_NEAR(wrap(b.yaw - a.yaw) / 0.5, predicted, 0.04 * predicted);
  // Spins about a point near, not at, the origin (the COM sits 6.3 mm ahead, models/README.md),
  // and that point wanders as the six track contacts slip: 4-7 cm in 6 s of spinning, measured
  // with both Bullet's default solver settings and ours. After 1.5 s it is within three
  // centimetres.
  EXPECT_NEAR(b.x, 0.8, 0.03);
  EXPECT_NEAR(b.y, 0.46, 0.03);
}

TEST(TrackedRobot, ArcsForUnequalCommands) {
  World w(oneRobot("[0.8, 0.6, 0.0]", 300, 100));
  runFor(w, 0.5);
  const Pose2 a = w.robot(0).pose;
  runFor(w, 0.25);
  const Pose2 b = w.robot(0).pose;
  const auto [left, right] = w.beltSpeedsUsed(0);
  const double eta = w.description().robots.drive.steering_efficiency;
  const double v = 0.5 * (left + right);
  const double omega = eta * (right - left) / kGauge;  // negative: turns right
  EXPECT_LT(omega, 0.0);
  // Within 6 %: the calibration (0.77) was made on a spin, and an arc loads the tracks less
  // evenly (5.2 % measured with the camera mount of docs/oc2-diagnosis.md §3).
  EXPECT_NEAR(wrap(b.yaw - a.yaw) / 0.25, omega, 0.06 * std::abs(omega));
  // Chord of the arc travelled in 0.25 s.
  const double chord = 2 * v / std::abs(omega) * std::sin(std::abs(omega) * 0.25 / 2);
  EXPECT_NEAR(std::hypot(b.x - a.x, b.y - a.y), chord, 0.05 * chord);
}

TEST(TrackedRobot, ReversesForNegativeCommands) {
  World w(oneRobot("[1.3, 0.464, 0.3]", -200, -200));
  runFor(w, 0.5);
  const Pose2 a = w.robot(0).pose;
  runFor(w, 1.0);
  const Pose2 b = w.robot(0).pose;
  const double along = (b.x - a.x) * std::cos(0.3) + (b.y - a.y) * std::sin(0.3);
  EXPECT_NEAR(along, -beltSpeedFor(200), 0.02 * beltSpeedFor(200));
}

TEST(TrackedRobot, EncodersCountBeltTravel) {
  World w(oneRobot("[0.3, 0.464, 0.0]", 200, 200));
  runFor(w, 2.0);
  const RobotSnapshot r = w.robot(0);
  const double travelled = r.pose.x - 0.3;
  const double counts_per_m = 12 * 75.81 / (2 * std::numbers::pi * 0.01875);
  EXPECT_NEAR(r.encoder_left, travelled * counts_per_m, 0.03 * travelled * counts_per_m);
  EXPECT_NEAR(r.encoder_left, r.encoder_right, 2);
}

TEST(TrackedRobot, PushesAPuckAheadOfTheWedge) {
  World w(oneRobot("[0.3, 0.464, 0.0]", 200, 200, "[[0.5, 0.464]]", 1));
  runFor(w, 2.5);
  const Pose2 robot = w.robot(0).pose;
  const Pose2 puck = w.puckPose(0);
  EXPECT_GT(puck.x, 0.5 + 0.4);        // carried along, ~0.8 m of robot travel
  EXPECT_GT(puck.x, robot.x + 0.1);    // still in front of the wedge (apex at 0.119 m)
  EXPECT_NEAR(puck.y, robot.y, 0.06);  // kept on the wedge, not shed sideways far
}

TEST(TrackedRobot, CannotPassThroughTheArenaWall) {
  World w(oneRobot("[1.2, 0.464, 0.0]", 400, 400, "[]", 0, 5.0));
  runFor(w, 5.0);
  const Pose2 r = w.robot(0).pose;
  const double width = w.description().arena.width;
  EXPECT_LT(r.x + 0.119, width + 0.002);  // the wedge apex stops at the wall face
  EXPECT_GT(r.x, width - 0.2);            // it did get there
}

TEST(TrackedRobot, PuckSqueezedBetweenRobotAndWallDoesNotSinkOrTunnel) {
  World w(oneRobot("[1.35, 0.464, 0.0]", 400, 400, "[[1.62, 0.464]]", 1, 5.0));
  runFor(w, 5.0);
  const Vec3 p = w.puckPosition(0);
  const double width = w.description().arena.width;
  EXPECT_LT(p.x(), width);
  EXPECT_GT(p.z(), -0.0005);
  // Pressed into the screen at most ~3 mm for a few steps (2.8 mm measured): the old sinking went
  // 7 mm and deeper.
  EXPECT_LT(w.health().max_puck_screen_penetration, 0.003);
  EXPECT_TRUE(w.health().escaped_pucks.empty());
}

// A puck pinned between a full-speed robot and the wall is the slowest case for the solver (a 4 g
// puck between a 0.35 kg robot and a static wall). The squeeze is chaotic (the puck slips to one
// side of the wedge or the other), so it is held at five lateral offsets. With 20 iterations, the
// setting README recommends for crowded worlds, the robot-puck depth measured 4.0-6.1 mm at its
// worst and over 2 mm in 3-19 of the 1250 steps of each run (README "Health").
TEST(TrackedRobot, WithTwentySolverIterationsAPinnedPuckStaysShallowAtEveryOffset) {
  std::int64_t over = 0;
  std::int64_t steps = 0;
  for (const char* y : {"0.454", "0.459", "0.464", "0.469", "0.474"}) {
    auto d = oneRobot(std::string("[1.35, ") + y + ", 0.0]", 400, 400, "[[1.62, 0.464]]", 1, 5.0);
    d.physics.solver_iterations = 20;
    World w(d);
    runFor(w, 5.0);
    EXPECT_LT(w.health().max_robot_puck_penetration, 0.007) << "offset " << y;
    EXPECT_LT(w.health().max_puck_screen_penetration, 0.003) << "offset " << y;
    over += w.health().steps_over_2mm;
    steps += w.health().steps;
  }
  EXPECT_LT(static_cast<double>(over), 0.01 * static_cast<double>(steps));
}

TEST(TrackedRobot, RestingPucksStayStill) {
  auto d = oneRobot("[0.2, 0.2, 0.0]", 0, 0, "[[0.8, 0.4], [1.0, 0.5, 0.7], [0.5, 0.7, 2.0]]", 3);
  World w(d);
  runFor(w, 3.0);
  const double expected[3][2] = {{0.8, 0.4}, {1.0, 0.5}, {0.5, 0.7}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(w.puckPose(i).x, expected[i][0], 1e-5);
    EXPECT_NEAR(w.puckPose(i).y, expected[i][1], 1e-5);
  }
}

TEST(TrackedRobot, SameSeedGivesTheSameStateAndAnotherSeedDoesNot) {
  auto d = desc::loadWorld("worlds/line.yaml", {{"trial.duration", "3"}});
  auto run = [](const desc::WorldDescription& world) {
    World w(world);
    runFor(w, 3.0);
    return w.stateHash();
  };
  const auto first = run(d);
  auto other = d;
  other.trial.seed = 99;
  const auto different = run(other);  // another world in between: no state may leak across
  EXPECT_EQ(first, run(d));
  EXPECT_NE(first, different);
}

}  // namespace
}  // namespace zt::sim
