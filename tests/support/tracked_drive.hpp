#pragma once
// The tracked-drive tests' shared pieces (tests/sim/tracked_robot_test.cpp, fidelity_test.cpp):
// one robot on worlds/line.yaml at a constant command, stepped for simulated seconds and measured
// over an interval once its motors are at speed.
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/steps.hpp"
#include "description/world_loader.hpp"
#include "physics/motor.hpp"
#include "sim/world.hpp"

namespace zt::test {

constexpr double kGauge = 0.085;  // m, urdf/zumo32u4.urdf track centres

// The overrides that make worlds/line.yaml one robot at `pose` ("[x, y, yaw]") with a constant
// command (setSpeeds units), and `puck_count` pucks at `pucks` (none unless given).
inline std::vector<desc::Override> oneRobotOverrides(const std::string& pose, int left, int right,
                                                     const std::string& pucks = "[]",
                                                     int puck_count = 0, double duration = 4.0) {
  return {{"robots.count", "1"},
          {"robots.poses", "[" + pose + "]"},
          {"robots.controller", "{type: constant, left: " + std::to_string(left) +
                                    ", right: " + std::to_string(right) + "}"},
          {"pucks.count", std::to_string(puck_count)},
          {"pucks.poses", pucks},
          {"trial.duration", std::to_string(duration)}};
}

// Steps the world through `seconds` (s) of simulated time.
inline void runFor(sim::World& w, double seconds) {
  const std::int64_t steps = stepsIn(seconds, w.description().physics.rate);
  for (std::int64_t i = 0; i < steps; ++i) w.step();
}

// m/s, the unloaded belt speed of a setSpeeds command on the 75:1 gearmotor.
inline double beltSpeedFor(int command) {
  return command / 400.0 * phys::gearboxFor(75).free_speed;
}

// An angle (rad) into (-pi, pi].
inline double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

// Robot 0's pose after `settle` s and again `measure` s later, with the belt speeds (m/s) it ran.
struct Interval {
  Pose2 start, end;
  double left = 0.0, right = 0.0;  // m/s
};

inline Interval measureInterval(sim::World& w, double settle, double measure) {
  Interval i;
  runFor(w, settle);
  i.start = w.robot(0).pose;
  runFor(w, measure);
  i.end = w.robot(0).pose;
  std::tie(i.left, i.right) = w.beltSpeedsUsed(0);
  return i;
}

// rad/s, the yaw rate the calibrated track width predicts for the belt speeds that ran.
inline double predictedYawRate(const sim::World& w, const Interval& i) {
  return w.description().robots.drive.steering_efficiency * (i.right - i.left) / kGauge;
}

}  // namespace zt::test
