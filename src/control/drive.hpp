#pragma once
// (v, omega) -> Zumo32U4Motors::setSpeeds for a skid-steered tracked robot, from the firmware's own
// calibration constants (DriveCalibration in params.hpp).
#include "controller.hpp"
#include "params.hpp"

namespace zt::ctl {

// Forward speed v (m/s) and turn rate omega (rad/s, > 0 counter-clockwise, i.e. left), SI units.
struct Twist {
  double v = 0.0;
  double omega = 0.0;
};

// Track speeds v -+ omega * gauge / (2 * steering_efficiency) (left -, right +: the right track
// runs faster in a left turn; only steering_efficiency of the speed difference becomes yaw, so the
// difference is scaled up by its inverse), each converted to duty speed / full_speed * 400 and
// rounded to the nearest integer (halves away from zero).
//
// Clamping: if either side exceeds +-400, BOTH sides are scaled by the same factor 400 /
// max(|left|, |right|) before rounding, so the ratio of the track speeds, hence the turn radius v /
// omega, is kept and only the speed along the path drops (clamping each side alone would straighten
// the turn, which for OC 2.0's bang-bang veering changes where the robot goes). The larger side
// then reads exactly +-400.
//
// Non-finite v or omega, or an unusable calibration (full_speed <= 0, steering_efficiency <= 0, a
// non-finite gauge) give (0, 0): stop rather than drive on garbage.
MotorCommand toSetSpeeds(double v, double omega, const DriveCalibration& calibration);

inline MotorCommand toSetSpeeds(const Twist& twist, const DriveCalibration& calibration) {
  return toSetSpeeds(twist.v, twist.omega, calibration);
}

}  // namespace zt::ctl
