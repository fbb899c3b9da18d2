#pragma once
// Random walk with obstacle avoidance, from the two front proximity counts only.
//
// In the open the robot drives straight at (cruise, cruise). When either front proximity count
// (prox_left_leds, prox_right_leds; 0..6, higher = closer) is >= obstacle_level it spins in place
// away from the side that reads higher (a tie picks a side at random): (+turn, -turn) turns right
// (clockwise), (-turn, +turn) turns left (counter-clockwise). In the open, spontaneous turns in a
// random direction arrive as a Poisson process of rate random_turn_rate: each tick starts one with
// probability 1 - exp(-random_turn_rate * dt). Every turn lasts a duration uniform in
// [turn_min, turn_max] (measured on readings.time; at least the tick that starts it) and runs to
// its end whatever the sensors read meanwhile; at its end the sensors are checked again at once.
//
// Each tick draws exactly three numbers from the controller's own xorshift64* stream (event, side,
// duration), used or not, so the stream stays aligned with the tick count and the same seed with
// the same readings gives the same commands.
#include "controller.hpp"
#include "params.hpp"
#include "prng.hpp"

namespace zt::ctl {

class WanderController final : public Controller {
 public:
  explicit WanderController(WanderParams params);
  MotorCommand update(const Readings& readings) override;
  bool readsCamera() const override { return false; }
  bool readsFieldSensors() const override { return false; }

 private:
  enum class Spin : unsigned char { kLeft, kRight };

  MotorCommand startTurn(Spin spin, double now, double u_duration);
  MotorCommand spinCommand() const;

  WanderParams params_;
  Xorshift64Star rng_;
  bool turning_ = false;
  Spin spin_ = Spin::kLeft;
  double turn_start_ = 0.0;  // s, readings.time of the tick that started the current turn
  double turn_end_ = 0.0;    // s, first time at which the current turn is over
};

}  // namespace zt::ctl
