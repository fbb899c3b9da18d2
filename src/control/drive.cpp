#include "drive.hpp"

#include <cmath>
#include <cstdint>

namespace zt::ctl {

namespace {
constexpr double kFullDuty = 400.0;  // Zumo32U4Motors: setSpeeds +-400 = 100 % PWM duty
}  // namespace

MotorCommand toSetSpeeds(double v, double omega, const DriveCalibration& calibration) {
  const bool usable = calibration.full_speed > 0.0 && calibration.steering_efficiency > 0.0 &&
                      std::isfinite(calibration.full_speed) && std::isfinite(calibration.gauge) &&
                      std::isfinite(calibration.steering_efficiency);
  if (!usable || !std::isfinite(v) || !std::isfinite(omega)) return MotorCommand{};

  const double half_difference =
      omega * calibration.gauge / (2.0 * calibration.steering_efficiency);
  const double to_duty = kFullDuty / calibration.full_speed;
  double left = (v - half_difference) * to_duty;
  double right = (v + half_difference) * to_duty;
  if (!std::isfinite(left) || !std::isfinite(right)) return MotorCommand{};

  const double largest = std::fmax(std::fabs(left), std::fabs(right));
  if (largest > kFullDuty) {
    const double scale = kFullDuty / largest;
    left *= scale;
    right *= scale;
  }
  // |left|, |right| <= 400 (+ rounding), so the casts are in range; the final clamp guards the
  // one-ulp case where the scaled side comes out a hair above 400.
  const auto round_clamped = [](double duty) {
    const long rounded = std::lround(duty);
    const long clamped = rounded > 400 ? 400 : (rounded < -400 ? -400 : rounded);
    return static_cast<std::int16_t>(clamped);
  };
  return MotorCommand{round_clamped(left), round_clamped(right)};
}

}  // namespace zt::ctl
