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

  // Orbital Construction 2.0 inputs (paper §III), produced by the sensor layer, not by controllers.
  // Scalar-field values, calibrated 0..1 (0 = black, the goal band; 1 = the brightest calibrated
  // value), i.e. 1 - Zumo32U4LineSensors::readCalibrated() / 1000 on the modified phototransistors
  // (readCalibrated gives 1000 for the darkest; sensors/phototransistor.hpp):
  float left = 0;       // L: the left outer phototransistor, read through a fixed-length queue (an
                        // older reading, standing in for a sensor further back)
  float centre = 0;     // C: mean of the two middle phototransistors, current reading
  float right = 0;      // R: the right outer phototransistor, through a queue like L
  float right_now = 0;  // the right outer phototransistor's reading this tick (R before its queue)
  // Pixy blocks (paper §II): a block is on the left if x - w/2 < W/2, on the right if
  // x + w/2 > W/2; one block may be on both sides.
  bool puck_left = false;    // a "puck" block in the left half of the image
  bool robot_left = false;   // a "robot" block in the left half of the image
  bool robot_right = false;  // a "robot" block in the right half of the image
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
  // Whether update() reads prox_left_leds / prox_right_leds. Firmware that never calls
  // Zumo32U4ProximitySensors::read() leaves them 0, and the simulator then casts no rays for them.
  virtual bool readsProximity() const { return true; }
  // Whether update() reads puck_left / robot_left / robot_right, and left / centre / right /
  // right_now. A controller that reads neither gets them as 0 unless the control log records them:
  // the simulator then takes no Pixy frames and reads no phototransistors for it (the geometric
  // Pixy alone was about a quarter of a 16-robot wander run).
  virtual bool readsCamera() const { return true; }
  virtual bool readsFieldSensors() const { return true; }
};

}  // namespace zt::ctl
