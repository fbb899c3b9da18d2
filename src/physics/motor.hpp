#pragma once
// One Zumo track's drive as the robot experiences it: Zumo32U4Motors::setSpeeds(-400..400) sets PWM
// duty, open loop; a DC gearmotor turns the sprocket. Linear torque-speed curve at the track
// surface,
//   F_motor = F_stall * (duty - v / v_free),
// and a reflected belt/rotor inertia m_eff, so that
//   m_eff * dv/dt = F_motor(v) - F_load,
// where F_load is the traction force the ground takes from the track (from the contact solver, one
// step late). Unloaded this is a first-order lag of time constant tau = m_eff v_free / F_stall
// toward duty * v_free; loaded (pushing a wall, squeezed) the belt slows and the force is capped by
// F_stall. No Bullet here: physics/ applies the belt speed as contact surface velocity.
#include <cstdint>

#include "description/world_description.hpp"

namespace zt::phys {

struct GearboxSpec {
  double ratio;        // exact gear ratio (Pololu 0J63 text; docs/hardware.md §3)
  double free_speed;   // m/s, belt speed at full duty, no load, 4 x NiMH (docs/hardware.md §3)
  double stall_force;  // N per track at full duty (0.10-0.16 N m / 18.75 mm; docs/hardware.md §3)
};

// Nominal 50, 75 or 100 -> spec; asserts on anything else (the loader validates).
GearboxSpec gearboxFor(int nominal_ratio);

class TrackMotor {
 public:
  TrackMotor(const desc::MotorDef& def, double sprocket_radius);

  // setSpeeds units; values beyond +-400 are clamped as the Pololu library does.
  void command(int speed);
  // Advances the belt by dt given the traction force the ground took last step (N, along the
  // belt's driving direction: positive opposes forward belt motion when driving forward).
  void step(double dt, double load_force);

  double beltSpeed() const { return belt_speed_; }    // m/s, track surface relative to the robot
  double beltTravel() const { return belt_travel_; }  // m, integrated belt motion
  double countsPerMetre() const { return counts_per_metre_; }
  std::int64_t encoderCounts() const;    // 12 x ratio per sprocket revolution
  double duty() const { return duty_; }  // -1..1

 private:
  double free_speed_;        // m/s
  double stall_force_;       // N
  double effective_mass_;    // kg, reflected inertia m_eff = tau F_stall / v_free
  double counts_per_metre_;  // encoder counts per metre of belt travel
  double duty_ = 0.0;
  double belt_speed_ = 0.0;
  double belt_travel_ = 0.0;
};

}  // namespace zt::phys
