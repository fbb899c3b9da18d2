// Whole-robot behaviour from the shipped URDFs: tiny worlds, answers computable by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "description/world_loader.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"
#include "support/tracked_drive.hpp"

namespace zt::sim {
namespace {

using test::beltSpeedFor;
using test::measureInterval;
using test::predictedYawRate;
using test::runFor;
using test::wrap;

// One robot at `pose` with a constant command, no pucks unless given.
desc::WorldDescription oneRobot(const std::string& pose, int left, int right,
                                const std::string& pucks = "[]", int puck_count = 0,
                                double duration = 4.0) {
  return zt::test::publishedLine(
      test::oneRobotOverrides(pose, left, right, pucks, puck_count, duration));
}

TEST(TrackedRobot, DrivesStraightAtCommandedSpeed) {
  World w(oneRobot("[0.3, 0.464, 0.0]", 200, 200));
  const test::Interval i = measureInterval(w, 1.0, 1.0);  // after 20 motor time constants
  const Pose2 a = i.start, b = i.end;
  EXPECT_NEAR(b.x - a.x, beltSpeedFor(200), 0.02 * beltSpeedFor(200));
  EXPECT_NEAR(b.y, 0.464, 0.003);
  EXPECT_NEAR(b.yaw, 0.0, 0.01);
}

TEST(TrackedRobot, SpinsInPlaceAtTheRateTheCalibratedTrackWidthPredicts) {
  World w(oneRobot("[0.8, 0.46, 0.0]", -200, 200));
  const test::Interval spin = measureInterval(w, 1.0, 0.5);
  const Pose2 b = spin.end;
  // A spin loads the motors (lateral friction resists the yaw), so the belts run below the
  // unloaded speed; the calibrated track width relates yaw rate to the belt speeds that ran.
  ASSERT_LT(spin.right, beltSpeedFor(200));
  const double predicted = predictedYawRate(w, spin);  // rad/s
  EXPECT_NEAR(wrap(b.yaw - spin.start.yaw) / 0.5, predicted, 0.04 * predicted);
  // Spins about a point near, not at, the origin (the COM sits 6.3 mm ahead, models/README.md),
  // and that point wanders as the six track contacts slip: 4-7 cm in 6 s of spinning, measured
  // with both Bullet's default solver settings and ours. After 1.5 s it is within three
  // centimetres.
  EXPECT_NEAR(b.x, 0.8, 0.03);
  EXPECT_NEAR(b.y, 0.46, 0.03);
}

// The spin's absolute figures, against what a free belt would give: the ground's lateral friction
// loads the motors, so in a spin at +-200 the belts run at 0.822 of the unloaded speed and the
// robot turns at 4.93 rad/s (measured with the shipped URDF and motor). The bounds sit a few per
// cent around those; a motor that ignored its traction load would run its belts at the unloaded
// speed (1.0) and turn 1.22 times faster (about 6.0 rad/s), far outside them.
TEST(TrackedRobot, ASpinLoadsTheMotorsSoTheBeltsRunBelowTheirUnloadedSpeed) {
  constexpr double kBelt = 0.822;  // of the unloaded belt speed, measured 0.8224
  constexpr double kRate = 4.93;   // rad/s, measured 4.935
  World w(oneRobot("[0.8, 0.46, 0.0]", -200, 200));
  const auto [a, b, left, right] = measureInterval(w, 1.0, 0.5);
  const double belt_ratio = 0.5 * (right - left) / beltSpeedFor(200);
  const double rate = wrap(b.yaw - a.yaw) / 0.5;  // rad/s
  EXPECT_NEAR(belt_ratio, kBelt, 0.03);
  EXPECT_NEAR(rate, kRate, 0.05 * kRate);
}

TEST(TrackedRobot, ArcsForUnequalCommands) {
  World w(oneRobot("[0.8, 0.6, 0.0]", 300, 100));
  const test::Interval arc = measureInterval(w, 0.5, 0.25);
  const Pose2 a = arc.start, b = arc.end;
  const double v = 0.5 * (arc.left + arc.right);
  const double omega = predictedYawRate(w, arc);  // negative: turns right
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
  const test::Interval i = measureInterval(w, 0.5, 1.0);
  const Pose2 a = i.start, b = i.end;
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

// The wedge is pointed: a puck met on its apex sits on an unstable balance and is carried until
// it slides off; one met off-centre slides along the nearer face to its own side. Where a centred
// puck leaves the apex is chaotic: within 1 mm of the centre line it ends at x = 0.88-1.20 m.
TEST(TrackedRobot, PuckMetOnTheWedgeApexIsCarriedAhead) {
  World w(oneRobot("[0.3, 0.464, 0.0]", 200, 200, "[[0.5, 0.464]]", 1));
  runFor(w, 2.5);
  EXPECT_GT(w.puckPose(0).x, 0.5 + 0.3);
  EXPECT_LT(std::abs(w.puckPose(0).y - 0.464), 0.1);  // beside the skirt at most, not flung
}

TEST(TrackedRobot, PuckMetOffCentreSlidesOffTheWedgeToItsOwnSide) {
  for (const double offset : {-0.005, 0.005}) {
    const std::string puck = "[[0.5, " + std::to_string(0.464 + offset) + "]]";
    World w(oneRobot("[0.3, 0.464, 0.0]", 200, 200, puck, 1));
    runFor(w, 2.5);
    const Pose2 robot = w.robot(0).pose;
    const Pose2 p = w.puckPose(0);
    EXPECT_GT(p.x, 0.5 + 0.15) << "offset " << offset;       // pushed before it slid off
    EXPECT_LT(p.x, robot.x + 0.119) << "offset " << offset;  // no longer ahead of the apex
    // Beside the skirt (half-width ~0.05 m) on the side it was met on (0.086-0.091 m measured).
    EXPECT_GT((p.y - robot.y) * (offset > 0 ? 1 : -1), 0.06) << "offset " << offset;
  }
}

// At full speed (0.65 m/s, 2.6 mm a step) the skirt meets a resting puck. Without speculative
// contacts the pair has no contact point until it overlaps, so the first step of contact finds the
// puck up to a step's travel inside the skirt: 0.2-1.4 mm on the flank over these offsets, 2.8 mm
// on the wedge's apex. With them the contact exists a step early: 0.05 mm at most on the flank,
// 0.7 mm on the apex (the light puck, pushed on, presses into the sharp edge).
double worstImpactDepth(double speculative_steps, const std::vector<double>& offsets) {
  double worst = 0;
  for (const double offset : offsets) {
    desc::WorldDescription world = oneRobot("[0.3, 0.464, 0.0]", 400, 400,
                                            "[[0.8, " + std::to_string(0.464 + offset) + "]]", 1);
    world.physics.speculative_steps = speculative_steps;
    World w(world);
    runFor(w, 1.5);
    EXPECT_GT(w.puckPose(0).x, 0.85) << "offset " << offset;  // the robot did hit and push it
    worst = std::max(worst, w.health().max_robot_puck_penetration);
  }
  return worst;
}

TEST(TrackedRobot, WithSpeculativeContactsAPuckHitAtFullSpeedIsMetAtItsSurface) {
  const std::vector<double> flank = {-0.03, -0.02, 0.02, 0.03}, apex = {0.0};
  EXPECT_LT(worstImpactDepth(1.5, flank), 0.0001);
  EXPECT_GT(worstImpactDepth(0.0, flank), 0.0005);
  EXPECT_LT(worstImpactDepth(1.5, apex), 0.001);
  EXPECT_GT(worstImpactDepth(0.0, apex), 0.002);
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
// side of the wedge or the other, and a 1 mm change of the robot's offset moves the worst depth
// by several mm), so its statistics over eleven lateral offsets are held, not each run's. With 20
// iterations (the default), over 41 offsets 1 mm apart: robot-puck worst depth median 3.7 mm
// (1 to 10 mm), puck-screen median 0.9 mm (at most 5.6), 0.27 % of steps over 2 mm (README
// "Health").
TEST(TrackedRobot, WithTwentySolverIterationsPinnedPucksStayShallowAcrossOffsets) {
  std::int64_t over = 0;
  std::int64_t steps = 0;
  std::vector<double> robot_puck, puck_screen;
  for (int i = 0; i <= 10; ++i) {
    const std::string y = std::to_string(0.444 + 0.004 * i);
    auto d = oneRobot("[1.35, " + y + ", 0.0]", 400, 400, "[[1.62, 0.464]]", 1, 5.0);
    d.physics.solver_iterations = 20;
    World w(d);
    runFor(w, 5.0);
    robot_puck.push_back(w.health().max_robot_puck_penetration);
    puck_screen.push_back(w.health().max_puck_screen_penetration);
    // Never half through the puck (31.8 mm wide) nor 6 mm of its 9.6 mm height into the screen.
    EXPECT_LT(robot_puck.back(), 0.015) << "offset " << y;
    EXPECT_LT(puck_screen.back(), 0.006) << "offset " << y;
    over += w.health().steps_over_2mm;
    steps += w.health().steps;
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(median(robot_puck), 0.006);
  EXPECT_LT(median(puck_screen), 0.002);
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
  auto d = zt::test::publishedLine({{"trial.duration", "3"}});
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
