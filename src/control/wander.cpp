#include "wander.hpp"

#include <algorithm>
#include <cmath>

namespace zt::ctl {

WanderController::WanderController(WanderParams params) : params_(params), rng_(params.seed) {}

MotorCommand WanderController::update(const Readings& readings) {
  // Fixed draw pattern: three numbers every tick, whatever the branch.
  const double u_event = rng_.uniform();
  const double u_side = rng_.uniform();
  const double u_duration = rng_.uniform();
  const double now = readings.time;

  // A turn in progress runs to its end (a clock that went back ends it).
  if (turning_ && now < turn_end_ && now >= turn_start_) return spinCommand();
  turning_ = false;

  const std::uint8_t left = readings.prox_left_leds;
  const std::uint8_t right = readings.prox_right_leds;
  if (left >= params_.obstacle_level || right >= params_.obstacle_level) {
    Spin away;
    if (left > right) {
      away = Spin::kRight;
    } else if (right > left) {
      away = Spin::kLeft;
    } else {
      away = u_side < 0.5 ? Spin::kLeft : Spin::kRight;
    }
    return startTurn(away, now, u_duration);
  }

  const double rate_dt = params_.random_turn_rate * readings.dt;
  const double p_turn = rate_dt > 0.0 ? -std::expm1(-rate_dt) : 0.0;  // 1 - exp(-rate dt)
  if (u_event < p_turn) {
    return startTurn(u_side < 0.5 ? Spin::kLeft : Spin::kRight, now, u_duration);
  }
  return MotorCommand{params_.cruise, params_.cruise};
}

MotorCommand WanderController::startTurn(Spin spin, double now, double u_duration) {
  const double lo = std::max(0.0, std::min(params_.turn_min, params_.turn_max));
  const double hi = std::max(lo, std::max(params_.turn_min, params_.turn_max));
  turning_ = true;
  spin_ = spin;
  turn_start_ = now;
  turn_end_ = now + lo + u_duration * (hi - lo);
  return spinCommand();
}

MotorCommand WanderController::spinCommand() const {
  const std::int16_t turn = params_.turn;
  const std::int16_t minus_turn = static_cast<std::int16_t>(-turn);
  return spin_ == Spin::kLeft ? MotorCommand{minus_turn, turn} : MotorCommand{turn, minus_turn};
}

}  // namespace zt::ctl
