#pragma once
// Orbital Construction 2.0: Algorithm 1 of Vardy & Ibrahim, "A Swarm of Simple Robots Constructing
// Planar Shapes", implemented as the paper writes it. Every tick (readings L, C, R, puck_left,
// robot_left, robot_right; parameters in Oc2Params):
//
//   lines 1-4   if the field sensors L, C, R have not changed by more than recovery_change
//               (max - min of each, over the last recovery_window) -> (re)start the recovery timer
//               (recovery_duration); while the timer runs return a randomised reverse
//               (v in -[recovery_speed_min, recovery_speed_max], omega in [recovery_omega_min,
//               recovery_omega_max]), drawn once when a recovery starts from the controller's own
//               xorshift64* seeded with params.seed. The check runs first on every tick, so the
//               timer keeps being restarted while the sensors stay frozen (the robot keeps the same
//               reverse) and a recovery ends recovery_duration after they last were frozen.
//   lines 5-16  order bit, first match wins (ties fall to the earlier line):
//               R>=C>=L -> 1, C>=R>=L -> 2, R>=L>=C -> 4, L>=R>=C -> 8, C>=L>=R -> 16,
//               L>=C>=R -> 32 (a NaN reading matches none: order 0)
//   lines 17-25 first match wins:
//               R < black_threshold and C >= L                    -> (v_max, +omega_max), goal
//               (puck_mask & order) and puck_left and !robot_left -> (v_max, +omega_max), puck
//               (align_mask & order) and !robot_left              -> (v_max, +omega_max), align
//               !robot_right                                      -> (v_max, -omega_max), right
//               otherwise                                         -> (slow_fraction v_max, 0)
//
// The (v, omega) twist goes to setSpeeds through toSetSpeeds (drive.hpp) with params.drive.
//
// Differences from the authors' 2D simulator (cwaggle orbital_av, docs/peer-2d-simulator.md
// §8), which this controller deliberately does NOT follow:
// - goal rule: the simulator turns left when C == 0 exactly; the paper (and this code) when R
//   indicates black (R < black_threshold) and C >= L. params.simulator_goal_rule switches to the
//   simulator's rule (C < black_threshold) for comparison (docs/oc2-diagnosis.md §2).
//   params.black_from_current_right (default true) tests the right outer sensor as read this
//   tick instead of the queued R (the paper does not say which one its firmware tests;
//   diagnosis §5-§7).
// - blocked side: the simulator picks a side first (puck or align rule -> left, else right) and
//   goes slowly straight if a robot is on that side; the paper checks robot_left inside both left
//   rules and falls through to "veer right if no robot_right", so e.g. an align ordering with a
//   robot on the left and none on the right veers right here, slowly straight in the simulator.
// - recovery: lines 1-4 are absent from the simulator (its backup-and-turn is commented out).
// - sign: the simulator's screen frame has +omega turning right; here +omega is counter-clockwise.
//
// Firmware rules: no heap (the sensor history is a fixed std::array), no exceptions, no RTTI.
#include <array>
#include <cstddef>
#include <cstdint>

#include "controller.hpp"
#include "drive.hpp"
#include "params.hpp"
#include "prng.hpp"

namespace zt::ctl {

// Ticks of L, C, R history kept for the "not changing" test. The window spans
// round(recovery_window / dt) tick intervals, clamped to 1 .. kOc2HistoryTicks - 1 (255: 5.1 s at
// 50 Hz, 2.55 s at 100 Hz); a dt <= 0 or non-finite uses the longest window. Samples are stored as
// readCalibrated counts (uint16, 1/1000 of the calibrated range, clamped to 0..1), 1.5 KB.
inline constexpr std::size_t kOc2HistoryTicks = 256;

// Order bits of lines 5-16.
inline constexpr std::uint8_t kOrderRCL = 1;   // R >= C >= L
inline constexpr std::uint8_t kOrderCRL = 2;   // C >= R >= L
inline constexpr std::uint8_t kOrderRLC = 4;   // R >= L >= C
inline constexpr std::uint8_t kOrderLRC = 8;   // L >= R >= C
inline constexpr std::uint8_t kOrderCLR = 16;  // C >= L >= R
inline constexpr std::uint8_t kOrderLCR = 32;  // L >= C >= R

// Lines 5-16: the first ordering that holds, or 0 if none does (a NaN among the readings).
std::uint8_t oc2Order(float left, float centre, float right);

// "R >= C >= L" for kOrderRCL and so on; "" for anything that is not one order bit.
const char* oc2OrderName(std::uint8_t order);

// Which line of Algorithm 1 produced the last twist.
enum class Oc2Branch : std::uint8_t {
  kNone,           // no update() yet
  kRecovery,       // lines 3-4: randomised reverse
  kGoalVeerLeft,   // lines 17-18: R indicates black and C >= L
  kPuckVeerLeft,   // lines 19-20: puck on the left, order in PUCK_MASK, no robot on the left
  kAlignVeerLeft,  // lines 21-22: order in ALIGN_MASK, no robot on the left
  kVeerRight,      // lines 23-24: no robot on the right
  kSlowForward,    // line 25
};

// Stable lower-case name ("recovery", "goal_veer_left", ...), for logs and metrics.
const char* oc2BranchName(Oc2Branch branch);

class Oc2Controller final : public Controller {
 public:
  explicit Oc2Controller(const Oc2Params& params);
  MotorCommand update(const Readings& readings) override;
  bool readsProximity() const override { return false; }  // Algorithm 1: field sensors and Pixy

  Oc2Branch lastBranch() const { return branch_; }
  // Order bits of the last tick (0 on a recovery tick, where lines 5-16 are not reached).
  std::uint8_t lastOrder() const { return order_; }
  // The twist of the last tick, before toSetSpeeds.
  Twist lastTwist() const { return twist_; }
  const Oc2Params& params() const { return params_; }

 private:
  struct Sample {
    std::uint16_t left;
    std::uint16_t centre;
    std::uint16_t right;
  };

  Twist decide(const Readings& readings);
  void record(const Readings& readings);
  bool fieldFrozen(double dt) const;
  std::size_t windowIntervals(double dt) const;
  Twist drawReverse();

  Oc2Params params_;
  Xorshift64Star rng_;
  std::array<Sample, kOc2HistoryTicks> history_{};
  std::size_t next_ = 0;    // index the next sample is written to
  std::size_t count_ = 0;   // samples held, <= kOc2HistoryTicks
  double last_time_ = 0.0;  // s, readings.time of the previous tick
  bool recovering_ = false;
  double recovery_end_ = 0.0;  // s, first time at which the running recovery is over
  Twist reverse_;              // the running recovery's twist
  Oc2Branch branch_ = Oc2Branch::kNone;
  std::uint8_t order_ = 0;
  Twist twist_;
};

}  // namespace zt::ctl
