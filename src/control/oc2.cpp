#include "oc2.hpp"

#include <algorithm>
#include <cmath>

namespace zt::ctl {

namespace {

constexpr double kCountsPerUnit = 1000.0;  // Zumo32U4LineSensors::readCalibrated: 0..1000
constexpr std::size_t kMaxWindowIntervals = kOc2HistoryTicks - 1;

std::uint16_t toCounts(float value) {
  if (!(value > 0.0f)) return 0;  // also NaN
  if (value >= 1.0f) return static_cast<std::uint16_t>(kCountsPerUnit);
  return static_cast<std::uint16_t>(std::lround(static_cast<double>(value) * kCountsPerUnit));
}

}  // namespace

std::uint8_t oc2Order(float left, float centre, float right) {
  const float l = left;
  const float c = centre;
  const float r = right;
  if (r >= c && c >= l) return kOrderRCL;
  if (c >= r && r >= l) return kOrderCRL;
  if (r >= l && l >= c) return kOrderRLC;
  if (l >= r && r >= c) return kOrderLRC;
  if (c >= l && l >= r) return kOrderCLR;
  if (l >= c && c >= r) return kOrderLCR;
  return 0;
}

const char* oc2OrderName(std::uint8_t order) {
  switch (order) {
    case kOrderRCL:
      return "R >= C >= L";
    case kOrderCRL:
      return "C >= R >= L";
    case kOrderRLC:
      return "R >= L >= C";
    case kOrderLRC:
      return "L >= R >= C";
    case kOrderCLR:
      return "C >= L >= R";
    case kOrderLCR:
      return "L >= C >= R";
    default:
      return "";
  }
}

const char* oc2BranchName(Oc2Branch branch) {
  switch (branch) {
    case Oc2Branch::kNone:
      return "none";
    case Oc2Branch::kRecovery:
      return "recovery";
    case Oc2Branch::kGoalVeerLeft:
      return "goal_veer_left";
    case Oc2Branch::kPuckVeerLeft:
      return "puck_veer_left";
    case Oc2Branch::kAlignVeerLeft:
      return "align_veer_left";
    case Oc2Branch::kVeerRight:
      return "veer_right";
    case Oc2Branch::kSlowForward:
      return "slow_forward";
  }
  return "unknown";
}

Oc2Controller::Oc2Controller(const Oc2Params& params) : params_(params), rng_(params.seed) {}

MotorCommand Oc2Controller::update(const Readings& readings) {
  twist_ = decide(readings);
  return toSetSpeeds(twist_, params_.drive);
}

Twist Oc2Controller::decide(const Readings& readings) {
  const double now = readings.time;
  // A clock that went back (a new trial on the same object) forgets the history and any recovery.
  if (count_ > 0 && now < last_time_) {
    count_ = 0;
    next_ = 0;
    recovering_ = false;
  }
  last_time_ = now;
  record(readings);
  order_ = 0;

  // Lines 1-4: handle getting stuck.
  if (params_.recovery) {
    if (stuck(readings.dt)) {
      if (!recovering_ || now >= recovery_end_) reverse_ = drawReverse();  // a new recovery
      recovering_ = true;
      recovery_end_ = now + params_.recovery_duration;  // set (or restart) the recovery timer
    }
    if (recovering_ && now < recovery_end_) {
      branch_ = Oc2Branch::kRecovery;
      return reverse_;
    }
    recovering_ = false;
  }

  // Lines 5-16: the order as a binary number.
  const float l = readings.left;
  const float c = readings.centre;
  const float r = readings.right;
  order_ = oc2Order(l, c, r);

  // Lines 17-25: choose the action.
  const Twist veer_left{params_.v_max, params_.omega_max};
  const float black_test = params_.black_from_current_right ? readings.right_now : r;
  const bool goal = params_.simulator_goal_rule
                        ? static_cast<double>(c) < params_.black_threshold
                        : static_cast<double>(black_test) < params_.black_threshold && c >= l;
  if (goal) {
    branch_ = Oc2Branch::kGoalVeerLeft;  // veer left away from the goal zone
    return veer_left;
  }
  if ((params_.puck_mask & order_) != 0 && readings.puck_left && !readings.robot_left) {
    branch_ = Oc2Branch::kPuckVeerLeft;  // veer left to gather the puck
    return veer_left;
  }
  if ((params_.align_mask & order_) != 0 && !readings.robot_left) {
    branch_ = Oc2Branch::kAlignVeerLeft;  // veer left to align with the scalar field
    return veer_left;
  }
  if (!readings.robot_right) {
    branch_ = Oc2Branch::kVeerRight;
    return Twist{params_.v_max, -params_.omega_max};
  }
  branch_ = Oc2Branch::kSlowForward;  // go slowly forwards
  return Twist{params_.slow_fraction * params_.v_max, 0.0};
}

void Oc2Controller::record(const Readings& readings) {
  // The belt travel the previous tick's command asked for (the twist before toSetSpeeds, both
  // tracks' speeds from the firmware's own drive calibration).
  const double half = twist_.omega * params_.drive.gauge /
                      (2.0 * std::max(params_.drive.steering_efficiency, 1e-6));
  const double dt = readings.dt > 0.0 && std::isfinite(readings.dt) ? readings.dt : 0.0;
  const double commanded =
      (std::fabs(twist_.v - half) + std::fabs(twist_.v + half)) * (count_ > 0 ? dt : 0.0);
  history_[next_] = Sample{toCounts(readings.left),  toCounts(readings.centre),
                           toCounts(readings.right), readings.encoder_left,
                           readings.encoder_right,   static_cast<float>(commanded)};
  next_ = (next_ + 1) % kOc2HistoryTicks;
  if (count_ < kOc2HistoryTicks) ++count_;
}

std::size_t Oc2Controller::windowIntervals(double dt) const {
  if (!(dt > 0.0) || !std::isfinite(dt)) return kMaxWindowIntervals;
  const double ticks = params_.recovery_window / dt;
  if (!(ticks >= 1.0)) return 1;  // a window shorter than a tick (or NaN): two ticks
  if (ticks >= static_cast<double>(kMaxWindowIntervals)) return kMaxWindowIntervals;
  return static_cast<std::size_t>(std::lround(ticks));
}

bool Oc2Controller::fieldFrozen(double dt) const {
  // The window of n intervals ends at this tick: the n + 1 newest samples.
  const std::size_t samples = windowIntervals(dt) + 1;
  if (count_ < samples) return false;  // not watched for a whole window yet
  std::uint16_t lo[3] = {0xFFFF, 0xFFFF, 0xFFFF};
  std::uint16_t hi[3] = {0, 0, 0};
  std::size_t index = next_;
  for (std::size_t k = 0; k < samples; ++k) {
    index = (index + kOc2HistoryTicks - 1) % kOc2HistoryTicks;
    const Sample& s = history_[index];
    const std::uint16_t values[3] = {s.left, s.centre, s.right};
    for (int ch = 0; ch < 3; ++ch) {
      lo[ch] = std::min(lo[ch], values[ch]);
      hi[ch] = std::max(hi[ch], values[ch]);
    }
  }
  const double limit = params_.recovery_change * kCountsPerUnit;
  for (int ch = 0; ch < 3; ++ch) {
    if (static_cast<double>(hi[ch] - lo[ch]) > limit) return false;  // this sensor changed
  }
  return true;
}

bool Oc2Controller::tracksStalled(double dt) const {
  const std::size_t samples = windowIntervals(dt) + 1;
  if (count_ < samples) return false;
  double measured = 0.0;   // counts, both tracks
  double commanded = 0.0;  // m
  std::size_t index = next_;
  for (std::size_t k = 0; k + 1 < samples; ++k) {
    index = (index + kOc2HistoryTicks - 1) % kOc2HistoryTicks;
    const Sample& now = history_[index];
    const Sample& before = history_[(index + kOc2HistoryTicks - 1) % kOc2HistoryTicks];
    // int16 differences, as the firmware would take them across the counters' wrap
    measured += std::abs(static_cast<std::int16_t>(now.encoder_left - before.encoder_left));
    measured += std::abs(static_cast<std::int16_t>(now.encoder_right - before.encoder_right));
    commanded += now.commanded;
  }
  if (!(commanded > 0.0)) return false;  // nothing asked of the motors: not a stall
  return measured / params_.encoder_counts_per_metre <
         params_.recovery_stall_fraction * commanded;
}

bool Oc2Controller::stuck(double dt) const {
  if (!(params_.recovery_stall_fraction > 0.0)) return fieldFrozen(dt);
  if (params_.recovery_encoders_gate) return fieldFrozen(dt) && tracksStalled(dt);
  return fieldFrozen(dt) || tracksStalled(dt);
}

Twist Oc2Controller::drawReverse() {
  // Two draws per recovery, speed first: the sequence depends on the seed and the recovery count.
  const double u_speed = rng_.uniform();
  const double u_omega = rng_.uniform();
  const double a = std::fabs(params_.recovery_speed_min);
  const double b = std::fabs(params_.recovery_speed_max);
  const double speed_lo = std::min(a, b);
  const double speed_hi = std::max(a, b);
  const double omega_lo = std::min(params_.recovery_omega_min, params_.recovery_omega_max);
  const double omega_hi = std::max(params_.recovery_omega_min, params_.recovery_omega_max);
  return Twist{-(speed_lo + u_speed * (speed_hi - speed_lo)),
               omega_lo + u_omega * (omega_hi - omega_lo)};
}

}  // namespace zt::ctl
