#include "physics/motor.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace zt::phys {

GearboxSpec gearboxFor(int nominal_ratio) {
  // Free speeds: 75:1 from 400-450 rpm x pi x 37.5 mm on 4 x NiMH under load (docs/hardware.md §3);
  // 50:1 and 100:1 scale with the ratio. Stall force per track scales with the ratio from the
  // 8.2 N that one Webots model uses for 75:1 (docs/hardware.md §3, L).
  switch (nominal_ratio) {
    case 50:
      return {51.45, 0.65 * 75.81 / 51.45, 8.2 * 51.45 / 75.81};
    case 75:
      return {75.81, 0.65, 8.2};
    case 100:
      return {100.37, 0.65 * 75.81 / 100.37, 8.2 * 100.37 / 75.81};
    default:
      assert(false && "gear ratio validated by the loader");
      return {75.81, 0.65, 8.2};
  }
}

TrackMotor::TrackMotor(const desc::MotorDef& def, double sprocket_radius) {
  const GearboxSpec spec = gearboxFor(def.gear_ratio);
  free_speed_ = def.free_speed > 0.0 ? def.free_speed : spec.free_speed;
  stall_force_ = def.stall_force > 0.0 ? def.stall_force : spec.stall_force;
  effective_mass_ = def.time_constant * stall_force_ / free_speed_;
  const double counts_per_rev = 12.0 * spec.ratio;  // both edges, both channels (Pololu 0J63)
  counts_per_metre_ = counts_per_rev / (2.0 * std::numbers::pi * sprocket_radius);
}

void TrackMotor::command(int speed) {
  duty_ = std::clamp(speed, -400, 400) / 400.0;
}

void TrackMotor::step(double dt, double load_force) {
  const double drive = stall_force_ * (duty_ - belt_speed_ / free_speed_);
  belt_speed_ +=
      (drive - load_force) / effective_mass_ * dt;  // dt / tau ~ 0.08: explicit Euler is stable
  belt_travel_ += belt_speed_ * dt;
}

std::int64_t TrackMotor::encoderCounts() const {
  return static_cast<std::int64_t>(std::floor(belt_travel_ * counts_per_metre_));
}

}  // namespace zt::phys
