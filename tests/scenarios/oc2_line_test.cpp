// Orbital Construction 2.0 on the shipped line field (worlds/fields/line): whole worlds, headless.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "description/world_loader.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

// The line's centre (worlds/fields/line/shape.yaml).
constexpr double kLineX = 0.8245;  // m
constexpr double kLineY = 0.464;   // m

// Distance (m) from (x, y) to the goal region of worlds/fields/line/shape.yaml.
double distanceToLine(double x, double y) {
  const double t = std::clamp((x - 0.5497) / (1.0993 - 0.5497), 0.0, 1.0);
  return std::max(0.0, std::hypot(x - (0.5497 + t * (1.0993 - 0.5497)), y - kLineY) - 0.05035);
}

struct Circulation {
  double clockwise_speed = 0.0;  // m/s, mean velocity component clockwise about the line's centre
  double near_fraction = 0.0;    // of samples within 0.15 m of the goal region
};

// Sampled every 0.2 s for `seconds`.
Circulation circulation(World& w, double seconds) {
  const int steps_per_sample = static_cast<int>(std::lround(0.2 * w.description().physics.rate));
  const auto samples = std::llround(seconds / 0.2);
  Pose2 last = w.robot(0).pose;
  double sum = 0.0;
  int near = 0;
  for (long long k = 0; k < samples; ++k) {
    for (int i = 0; i < steps_per_sample; ++i) w.step();
    const Pose2 p = w.robot(0).pose;
    const double cx = last.x - kLineX;
    const double cy = last.y - kLineY;
    const double r = std::hypot(cx, cy);
    const double vx = (p.x - last.x) / 0.2;
    const double vy = (p.y - last.y) / 0.2;
    if (r > 0.0) sum += (vx * cy - vy * cx) / r;  // > 0: clockwise seen from above
    near += distanceToLine(p.x, p.y) < 0.15 ? 1 : 0;
    last = p;
  }
  return {sum / static_cast<double>(samples),
          static_cast<double>(near) / static_cast<double>(samples)};
}

// With no puck or robot in view (no Pixy), one OC2 robot climbs the field to the line and then
// circulates around it clockwise seen from above (paper §III, Fig. vectors), from any start.
// Measured with the defaults of 14 December 2026 (omega_max 3 rad/s, line 17 on the current right
// sensor, field exponent 2; docs/oc2-diagnosis.md §7): 0.085-0.125 m/s clockwise, 90-92 % of the
// time within 0.15 m of the goal, over four starts of 120 s (the turn of radius 5.8 cm swings
// wide at the band's ends).
TEST(Oc2OnTheLine, OneRobotOrbitsTheLineClockwise) {
  for (const char* pose : {"[[0.8245, 0.2, 0.0]]", "[[0.2, 0.2, -1.0]]", "[[1.5, 0.8, 0.5]]"}) {
    const auto d = zt::test::publishedLine({{"robots.count", "1"},
                                            {"robots.poses", pose},
                                            {"pucks.count", "0"},
                                            {"trial.duration", "120"},
                                            {"trial.record_rate", "0"}});
    World w(d);
    const Circulation c = circulation(w, 120.0);
    // Measured: 0.0928, 0.1099 and 0.0947 m/s clockwise, 0.927, 0.930 and 0.897 near (in pose
    // order); the bars sit within a factor 1.6 and 1.06 below the slowest.
    EXPECT_GT(c.clockwise_speed, 0.06) << pose;
    EXPECT_GT(c.near_fraction, 0.85) << pose;
    EXPECT_FALSE(w.failed());
  }
}

// The scenario: 1 robot, 8 pucks 10-20 cm from the line (four above, four below).
World oneRobotEightPucks(std::uint64_t seed) {
  return World(zt::test::publishedLine({{"robots.count", "1"},
                                        {"robots.poses", "[[0.8245, 0.15, 0.0]]"},
                                        {"pucks.count", "8"},
                                        {"pucks.poses",
                                         "[[0.60, 0.30], [0.75, 0.32], [0.90, 0.31], [1.05, 0.30], "
                                         "[0.60, 0.63], [0.75, 0.61], [0.90, 0.62], [1.05, 0.63]]"},
                                        {"trial.seed", std::to_string(seed)},
                                        {"trial.duration", "180"},
                                        {"trial.record_rate", "0"}}));
}

// The first whole second, up to `seconds`, at which >= `count` pucks touch the goal; -1 if none.
int firstSecondWithOnTheGoal(World& w, int count, int seconds) {
  const int steps_per_s = static_cast<int>(std::lround(w.description().physics.rate));
  for (int s = 1; s <= seconds; ++s) {
    for (int i = 0; i < steps_per_s; ++i) w.step();
    if (w.goalCount().value().touching >= count) return s;
  }
  return -1;
}

// It puts >= 6 of the 8 on the goal within 60 s simulated. Measured (seeds 1-8, 180 s runs, the
// defaults of 14 December 2026): >= 6 first at 18-41 s, all 8 at 28-49 s; with the track spheres'
// closed-form contact (19 December 2026) 19-36 s and 26-49 s in seven seeds, 155 and 163 s in seed
// 5. Before the camera mount change (docs/oc2-diagnosis.md §3) no seed got any puck onto the goal.
TEST(Oc2OnTheLine, OneRobotPutsSixOfEightNearbyPucksOnTheLineWithinAMinute) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    World w = oneRobotEightPucks(seed);
    const int t = firstSecondWithOnTheGoal(w, 6, 60);
    EXPECT_GT(t, 0) << "seed " << seed << ": fewer than 6 of 8 on the goal in 60 s";
    EXPECT_FALSE(w.failed());
  }
}

// ... and keeps them there. Measured (docs/oc2-diagnosis.md §7, seeds 1-8, 180 s): 8 of 8 on the
// goal at the end in seven seeds (0 in seed 6, which pushed the pile through the band at 177-179
// s), 7.96 of 8 held on average over 60-180 s (19 December 2026, closed-form track contact: 8 of 8
// at the end in all eight, 7.36 held, seed 5 4.0). With the defaults before 14 December 2026
// (omega_max 6.25 rad/s, line 17 on the queued R, field exponent 3) the seeds ended with 5, 4, 0,
// 3, 0, 3, 3 and 8.
TEST(Oc2OnTheLine, OneRobotKeepsSixOfEightNearbyPucksOnTheLineFor180s) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    World w = oneRobotEightPucks(seed);
    while (w.stepCount() < w.totalSteps()) w.step();
    const auto c = w.goalCount();
    ASSERT_TRUE(c.has_value());
    EXPECT_GE(c->touching, 6) << "seed " << seed;
  }
}

// A robot that meets the wall at an angle ends with its wedge's side flat on it (heading -35.5 deg
// at the bottom wall: the wedge's half-angle). Veering right presses it in and a turn of radius
// 5.8 cm cannot swing round inside the room it has, so only lines 1-4 of Algorithm 1 free it
// ("used to get the robot unstuck from the boundary", paper §III). Measured (16 December 2026,
// seeds 1-8, no pucks): free after 7.6-25.8 s with the default recovery (mean 14.2 s), never
// within 60 s without it.
World robotWedgedAgainstTheBottomWall(std::uint64_t seed, bool recovery) {
  return World(zt::test::publishedLine({{"robots.count", "1"},
                                        {"robots.poses", "[[1.50, 0.072, -0.62]]"},
                                        {"robots.controller.recovery", recovery ? "true" : "false"},
                                        {"pucks.count", "0"},
                                        {"trial.seed", std::to_string(seed)},
                                        {"trial.record_rate", "0"}}));
}

// s until robot 0's centre is farther than `clearance` (m) from every wall; < 0 if not within
// `seconds`.
double secondsToLeaveTheWalls(World& w, double seconds, double clearance) {
  const auto& arena = w.description().arena;
  while (w.time() < seconds) {
    w.step();
    const Pose2 p = w.robot(0).pose;
    if (std::min({p.x, arena.width - p.x, p.y, arena.height - p.y}) > clearance) return w.time();
  }
  return -1.0;
}

TEST(Oc2OnTheLine, RecoveryFreesARobotWedgedAgainstTheWall) {
  for (std::uint64_t seed : {1, 2, 3}) {
    World with = robotWedgedAgainstTheBottomWall(seed, true);
    EXPECT_GT(secondsToLeaveTheWalls(with, 40.0, 0.2), 0.0) << "seed " << seed;
    World without = robotWedgedAgainstTheBottomWall(seed, false);
    EXPECT_LT(secondsToLeaveTheWalls(without, 40.0, 0.2), 0.0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace zt::sim
