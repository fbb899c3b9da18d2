#pragma once
// The TV as the light source and the four modified front sensors (Rohm RPM-075PT phototransistors,
// docs/hardware.md §5, §11, §12) read as Zumo32U4LineSensors::read() / readCalibrated() do, IR
// emitters off, turned into the Orbital Construction inputs L, C, R (ctl::Readings).
//
//   screen:   L(x, y) = black + (peak - black) * (grey / 255)^gamma, grey = mean of R, G, B of the
//             NEAREST field-image pixel (no interpolation; core/arena_image.hpp maps arena ->
//             pixel); no field image = uniformly white; outside the active area no light (the
//             bezel).
//   optics:   `rays` fixed cosine-weighted directions in the acceptance cone (a Fibonacci spiral,
//             uniform in sin^2 of the off-axis angle, no randomness), each meeting the screen plane
//             z = 0 analytically. A ray blocked on its way by any body but the sensor's own robot
//             (a puck, another robot, a wall) brings no light. The own robot is skipped because its
//             collision proxies are solid (the skirt is a filled cylinder around the sensors).
//             Lambertian screen: E = pi * mean(L over rays) * sin^2(half_angle).
//   read:     I = responsivity * E; t = min(timeout, C * dV / I) + N(0, noise), clamped to
//             [0, timeout]; reported in whole microseconds (uint16) as the Zumo library does.
//   calibrate: per sensor min/max raw as Zumo32U4LineSensors::calibrate() would record them,
//   computed
//             through the same model without noise from the panel's full-white and full-black
//             luminance over an unobstructed screen (this stands in for the user's calibration
//             sweep over the field); readCalibrated = (raw - min) * 1000 / (max - min) clamped to
//             0..1000 (1000 = darkest); the field value is 1 - calibrated / 1000 (0 = black).
//   L, C, R:  C = mean of the two middle sensors' field values; L and R are the outer sensors'
//   values
//             through fixed-length queues: the value used is the one queue_length ticks old (before
//             the queue fills, the oldest available).
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "core/rng.hpp"
#include "description/world_description.hpp"
#include "physics/physics_world.hpp"

namespace zt::sensors {

// The screen's luminance, cd/m^2, at arena points.
class TvScreen {
 public:
  explicit TvScreen(const desc::ArenaDef& arena);
  double luminance(double x, double y) const;
  double white() const { return peak_; }  // cd/m^2, a full-white pixel
  double black() const { return black_; }

 private:
  const ImageRgba8* image_ = nullptr;  // the ArenaDef's field image; nullptr = uniformly white
  double width_ = 0.0;
  double height_ = 0.0;
  double peak_ = 0.0;
  double black_ = 0.0;
  std::array<double, 766> by_rgb_sum_{};  // luminance by R + G + B
};

// The fixed ray pattern: unit directions in the sensor frame (z = the optical axis).
std::vector<Vec3> coneDirections(double half_angle, int rays);

// Illuminance (lx) at a sensor whose frame (z toward the screen) is `sensor` in the arena frame.
double illuminance(const phys::PhysicsWorld& world, const TvScreen& screen, const Iso3& sensor,
                   const std::vector<Vec3>& directions, double half_angle,
                   std::optional<int> skip_robot = std::nullopt);

// RC discharge time (s) for an illuminance, without noise: min(timeout, C * dV / (responsivity *
// E)).
double dischargeTime(double illuminance, const desc::PhototransistorDef& def);
std::uint16_t toMicros(double seconds);  // rounded, clamped to 0..65535

struct LineCalibration {
  std::uint16_t min = 0;  // us, brightest raw reading seen while calibrating (white)
  std::uint16_t max = 0;  // us, darkest (black)
};
LineCalibration calibrationFor(const TvScreen& screen, const desc::PhototransistorDef& def);
std::uint16_t readCalibrated(std::uint16_t raw,
                             const LineCalibration& cal);          // 0..1000, 1000 = darkest
double fieldValue(std::uint16_t raw, const LineCalibration& cal);  // 0..1, 0 = black

struct FieldReading {
  std::array<std::uint16_t, 4> raw{};  // us, this tick, sensors in PhototransistorDef order
  float left = 0;                      // L, queued
  float centre = 0;                    // C
  float right = 0;                     // R, queued
  float right_now = 0;                 // the right outer sensor this tick, before the queue
};

// One robot's phototransistors: frames, noise streams, calibration and the L/R queues.
class Phototransistors {
 public:
  Phototransistors(const desc::WorldDescription& world, int robot);
  // One read of all four sensors, at a control tick (advances the queues and the noise streams).
  FieldReading read(const phys::PhysicsWorld& world, const TvScreen& screen,
                    const Iso3& robot_pose);
  const LineCalibration& calibration() const { return cal_; }

 private:
  desc::PhototransistorDef def_;
  int robot_ = 0;
  std::array<Iso3, 4> in_body_;
  std::array<Rng, 4> noise_;
  std::vector<Vec3> directions_;
  LineCalibration cal_;
  std::deque<float> left_queue_;
  std::deque<float> right_queue_;
};

}  // namespace zt::sensors
