#pragma once
// What a controller sees and returns: the code a Zumo 32U4 could run. Plain structs in and out, no
// simulator header, no heap in update(); compiles with -fno-exceptions -fno-rtti.
#include <cstdint>

namespace zt::ctl {

// Sensor readings as the firmware would have them at one control tick.
struct Readings {
  double time = 0.0;                 // s since the trial started (millis()/1000 on the robot)
  double dt = 0.0;                   // s since the previous tick
  std::int16_t encoder_left = 0;     // counts, Zumo32U4Encoders::getCountsLeft() (wraps at 2^15)
  std::int16_t encoder_right = 0;    // counts
  std::uint8_t prox_left_leds = 0;   // 0..6, Zumo32U4ProximitySensors::countsFrontWithLeftLeds()
  std::uint8_t prox_right_leds = 0;  // 0..6, countsFrontWithRightLeds()
};

// Zumo32U4Motors::setSpeeds(left, right): -400..400 each, clamped by the motor model.
struct MotorCommand {
  std::int16_t left = 0;
  std::int16_t right = 0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual MotorCommand update(const Readings& readings) = 0;
};

}  // namespace zt::ctl
