#pragma once
// `zumotwin camera-check`: the geometric and the rendered Pixy held against each other. One trial
// is driven with the geometric camera; at every camera frame each robot's view is computed both
// ways from the same physics state, passed through the same transfer limit and range estimate
// (sensors::receive), and the controller's Booleans (puck_left, robot_left, robot_right) are
// compared. Every disagreement gets a reason from the blocks that caused it.
#include <array>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "description/world_description.hpp"

namespace zt::tools {

struct FlagDisagreement {
  double time = 0.0;  // s, capture time
  int robot = 0;
  std::string flag;  // puck_left, robot_left or robot_right
  bool geometric = false;
  bool rendered = false;
  std::string reason;  // see reasonFor() in camera_check.cpp
};

struct CameraCheckResult {
  int frames = 0;                      // robot frames compared
  int agreeing_frames = 0;             // all three flags equal
  std::array<int, 3> agreeing{};       // per flag: puck_left, robot_left, robot_right
  std::array<int, 3> set_geometric{};  // frames with the flag set, per camera
  std::array<int, 3> set_rendered{};
  std::vector<FlagDisagreement> disagreements;
  std::map<std::string, int> reasons;  // reason -> count
  int renders = 0;                     // renders actually made (the rest reused)
  double agreement() const { return frames ? double(agreeing_frames) / frames : 1.0; }
};

// world: loaded in rendered mode (its signatures read); the trial runs `duration` s of it with
// the geometric camera driving.
CameraCheckResult runCameraCheck(const desc::WorldDescription& world, double duration);
void printCameraCheck(std::ostream& out, const CameraCheckResult& r, std::size_t max_listed = 20);

}  // namespace zt::tools
