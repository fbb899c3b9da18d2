#include "control/drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/params.hpp"

namespace zt::ctl {
namespace {

// Independent statement of the mapping, unclamped: duty per side before rounding.
double dutyLeft(double v, double omega, const DriveCalibration& d) {
  return (v - omega * d.gauge / (2.0 * d.steering_efficiency)) / d.full_speed * 400.0;
}
double dutyRight(double v, double omega, const DriveCalibration& d) {
  return (v + omega * d.gauge / (2.0 * d.steering_efficiency)) / d.full_speed * 400.0;
}

TEST(ToSetSpeeds, StraightDrivingGivesEqualDutyProportionalToSpeed) {
  const DriveCalibration drive;  // 0.085 m, 0.77, 0.65 m/s
  MotorCommand c = toSetSpeeds(0.325, 0.0, drive);
  EXPECT_EQ(c.left, 200);
  EXPECT_EQ(c.right, 200);
  c = toSetSpeeds(0.65, 0.0, drive);
  EXPECT_EQ(c.left, 400);
  EXPECT_EQ(c.right, 400);
  c = toSetSpeeds(-0.1625, 0.0, drive);
  EXPECT_EQ(c.left, -100);
  EXPECT_EQ(c.right, -100);
  c = toSetSpeeds(0.0, 0.0, drive);
  EXPECT_EQ(c.left, 0);
  EXPECT_EQ(c.right, 0);
}

TEST(ToSetSpeeds, PureSpinRunsTheTracksInOppositeDirectionsRightForwardForPositiveOmega) {
  const DriveCalibration drive;
  // omega * gauge / (2 eta) = 1 * 0.085 / 1.54 = 0.05519 m/s -> 33.97 -> 34.
  MotorCommand c = toSetSpeeds(0.0, 1.0, drive);
  EXPECT_EQ(c.left, -34);
  EXPECT_EQ(c.right, 34);
  c = toSetSpeeds(0.0, -1.0, drive);
  EXPECT_EQ(c.left, 34);
  EXPECT_EQ(c.right, -34);
}

TEST(ToSetSpeeds, SteeringEfficiencyWidensTheTrackSpeedDifference) {
  DriveCalibration ideal;
  ideal.steering_efficiency = 1.0;
  DriveCalibration slipping;
  slipping.steering_efficiency = 0.5;
  const MotorCommand a = toSetSpeeds(0.0, 2.0, ideal);
  const MotorCommand b = toSetSpeeds(0.0, 2.0, slipping);
  EXPECT_EQ(a.right, std::lround(dutyRight(0.0, 2.0, ideal)));  // 0.085 m/s -> 52.3 -> 52
  EXPECT_EQ(a.right, 52);
  EXPECT_EQ(b.right, 105);  // twice the difference: 104.6 -> 105
  EXPECT_EQ(b.left, -105);
}

TEST(ToSetSpeeds, ArcAtTheDefaultOc2TurnNeedsNoClampingAndKeepsTheInnerTrackCrawling) {
  const Oc2Params params;
  const MotorCommand left_turn = toSetSpeeds(params.v_max, params.omega_max, params.drive);
  // 0.173 -+ 3 x 0.085 / (2 x 0.77) = 0.173 -+ 0.1656 m/s -> 4.6 and 208.4.
  EXPECT_EQ(left_turn.left, 5);
  EXPECT_EQ(left_turn.right, 208);
  EXPECT_EQ(left_turn.left, std::lround(dutyLeft(params.v_max, params.omega_max, params.drive)));
  EXPECT_EQ(left_turn.right, std::lround(dutyRight(params.v_max, params.omega_max, params.drive)));
  const MotorCommand right_turn = toSetSpeeds(params.v_max, -params.omega_max, params.drive);
  EXPECT_EQ(right_turn.left, 208);
  EXPECT_EQ(right_turn.right, 5);
  // A turn of radius v / omega = 5.8 cm (docs/oc2-diagnosis.md §7).
  EXPECT_NEAR(params.v_max / params.omega_max, 0.0577, 0.0001);
  // A gentle arc: both tracks forward, the right one faster.
  const MotorCommand arc = toSetSpeeds(0.3, 1.5, DriveCalibration{});
  EXPECT_EQ(arc.left, std::lround(dutyLeft(0.3, 1.5, DriveCalibration{})));    // 133.7 -> 134
  EXPECT_EQ(arc.right, std::lround(dutyRight(0.3, 1.5, DriveCalibration{})));  // 235.6 -> 236
  EXPECT_EQ(arc.left, 134);
  EXPECT_EQ(arc.right, 236);
}

TEST(ToSetSpeeds, RoundsToTheNearestDuty) {
  DriveCalibration drive;
  drive.full_speed = 0.4;  // 1 mm/s = 1 duty unit
  EXPECT_EQ(toSetSpeeds(0.1004, 0.0, drive).left, 100);
  EXPECT_EQ(toSetSpeeds(0.1006, 0.0, drive).left, 101);
  EXPECT_EQ(toSetSpeeds(-0.1006, 0.0, drive).right, -101);
  EXPECT_EQ(toSetSpeeds(-0.1004, 0.0, drive).right, -100);
}

TEST(ToSetSpeeds, ClampingScalesBothSidesAndKeepsTheTurnRadius) {
  const DriveCalibration drive;
  struct Case {
    double v;
    double omega;
  };
  for (const Case& k : {Case{1.0, 2.0}, Case{1.0, -2.0}, Case{-1.2, 3.0}, Case{0.5, 12.0},
                        Case{0.0, 30.0}, Case{2.0, 0.0}, Case{-2.0, 0.0}}) {
    const double l = dutyLeft(k.v, k.omega, drive);
    const double r = dutyRight(k.v, k.omega, drive);
    ASSERT_GT(std::fmax(std::fabs(l), std::fabs(r)), 400.0) << "the case must need clamping";
    const MotorCommand c = toSetSpeeds(k.v, k.omega, drive);
    // The faster side is at full duty with its sign...
    const bool right_faster = std::fabs(r) >= std::fabs(l);
    EXPECT_EQ(right_faster ? c.right : c.left, (right_faster ? r : l) > 0 ? 400 : -400)
        << k.v << ", " << k.omega;
    // ...and the other keeps the unclamped ratio (within the rounding of one duty unit).
    const double ratio = right_faster ? l / r : r / l;
    const double other = right_faster ? c.left : c.right;
    const double full = right_faster ? c.right : c.left;
    EXPECT_NEAR(other, ratio * full, 0.5 + 1e-9) << k.v << ", " << k.omega;
    EXPECT_LE(std::abs(c.left), 400);
    EXPECT_LE(std::abs(c.right), 400);
  }
  // Worked example: (1.0, 2.0) -> 547.4 and 683.3 -> scaled by 400/683.3 -> 320.4 and 400.
  const MotorCommand c = toSetSpeeds(1.0, 2.0, drive);
  EXPECT_EQ(c.left, 320);
  EXPECT_EQ(c.right, 400);
}

TEST(ToSetSpeeds, NonFiniteInputsOrAnUnusableCalibrationStop) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const DriveCalibration drive;
  for (const MotorCommand c : {toSetSpeeds(nan, 0.0, drive), toSetSpeeds(0.1, nan, drive),
                               toSetSpeeds(inf, 0.0, drive), toSetSpeeds(0.1, -inf, drive)}) {
    EXPECT_EQ(c.left, 0);
    EXPECT_EQ(c.right, 0);
  }
  DriveCalibration zero_speed;
  zero_speed.full_speed = 0.0;
  DriveCalibration zero_efficiency;
  zero_efficiency.steering_efficiency = 0.0;
  DriveCalibration nan_gauge;
  nan_gauge.gauge = nan;
  for (const DriveCalibration& bad : {zero_speed, zero_efficiency, nan_gauge}) {
    const MotorCommand c = toSetSpeeds(0.2, 1.0, bad);
    EXPECT_EQ(c.left, 0);
    EXPECT_EQ(c.right, 0);
  }
}

}  // namespace
}  // namespace zt::ctl
