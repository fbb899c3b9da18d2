#pragma once
// Calibration controller: a timed list of motor commands. At time t the command is that of the last
// step with step.t <= t, and (0, 0) before the first step.
#include <cstddef>
#include <vector>

#include "controller.hpp"
#include "params.hpp"

namespace zt::ctl {

class ScriptedController final : public Controller {
 public:
  // Copies the steps (the only allocation). They should be strictly increasing in t; if they are
  // not, they are stably sorted by t, so of steps with equal t the one listed last wins.
  explicit ScriptedController(const ScriptedParams& params);

  // Amortised O(1): an index follows readings.time forward (and back, should time ever go back),
  // never a search from the start. No allocation.
  MotorCommand update(const Readings& readings) override;
  bool readsProximity() const override { return false; }
  bool readsCamera() const override { return false; }
  bool readsFieldSensors() const override { return false; }

 private:
  std::vector<ScriptStep> steps_;
  std::size_t reached_ = 0;  // number of steps with t <= the latest readings.time
};

}  // namespace zt::ctl
