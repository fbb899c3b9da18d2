#include "scripted.hpp"

#include <cstddef>

namespace zt::ctl {

ScriptedController::ScriptedController(const ScriptedParams& params) : steps_(params.steps) {
  // Stable insertion sort: no buffer (std::stable_sort allocates one), linear on sorted input.
  for (std::size_t i = 1; i < steps_.size(); ++i) {
    const ScriptStep step = steps_[i];
    std::size_t j = i;
    for (; j > 0 && steps_[j - 1].t > step.t; --j) steps_[j] = steps_[j - 1];
    steps_[j] = step;
  }
}

MotorCommand ScriptedController::update(const Readings& readings) {
  const double now = readings.time;
  while (reached_ < steps_.size() && steps_[reached_].t <= now) ++reached_;
  while (reached_ > 0 && steps_[reached_ - 1].t > now) --reached_;
  if (reached_ == 0) return MotorCommand{};
  const ScriptStep& step = steps_[reached_ - 1];
  return MotorCommand{step.left, step.right};
}

}  // namespace zt::ctl
