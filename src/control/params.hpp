#pragma once
// Parameters of the calibration controllers, as plain structs the world file maps onto
// (robots.controller.*). Units: motor commands are Zumo32U4Motors::setSpeeds units (-400..400).
#include <cstdint>
#include <vector>

namespace zt::ctl {

struct ConstantParams {
  std::int16_t left = 0;   // setSpeeds units
  std::int16_t right = 0;  // setSpeeds units
};

struct ScriptStep {
  double t = 0.0;          // s since trial start; the command holds until the next step's t
  std::int16_t left = 0;   // setSpeeds units
  std::int16_t right = 0;  // setSpeeds units
};

struct ScriptedParams {
  std::vector<ScriptStep> steps;  // strictly increasing t; before the first step: (0, 0)
};

// Drive, and turn away at random from what the front proximity sensors see (walls, robots).
struct WanderParams {
  std::int16_t cruise = 300;       // setSpeeds units, forward command when the way is clear
  std::int16_t turn = 250;         // setSpeeds units, per-track magnitude while spinning away
  std::uint8_t obstacle_level = 3; // proximity counts (0..6) at or above which a turn starts
  double turn_min = 0.3;           // s, shortest turn-away
  double turn_max = 1.2;           // s, longest turn-away
  double random_turn_rate = 0.2;   // 1/s, Poisson rate of spontaneous turns in the open
  std::uint64_t seed = 0;          // set per robot by the simulator: deriveSeed(.., robot, "wander")
};

}  // namespace zt::ctl
