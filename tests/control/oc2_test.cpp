#include "control/oc2.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "control/drive.hpp"

namespace zt::ctl {
namespace {

constexpr double kDt = 0.02;  // 50 Hz, the default control rate

struct Field {
  float l;
  float c;
  float r;
};

// One strict (tie-free) reading per order bit, all well above the black threshold.
struct OrderCase {
  std::uint8_t bit;
  Field field;
  const char* name;
};
constexpr std::array<OrderCase, 6> kOrders{{
    {kOrderRCL, {0.2f, 0.5f, 0.8f}, "R>C>L"},
    {kOrderCRL, {0.2f, 0.8f, 0.5f}, "C>R>L"},
    {kOrderRLC, {0.5f, 0.2f, 0.8f}, "R>L>C"},
    {kOrderLRC, {0.8f, 0.2f, 0.5f}, "L>R>C"},
    {kOrderCLR, {0.5f, 0.8f, 0.2f}, "C>L>R"},
    {kOrderLCR, {0.8f, 0.5f, 0.2f}, "L>C>R"},
}};

struct Seen {
  bool puck_left = false;
  bool robot_left = false;
  bool robot_right = false;
};

Readings tick(long k, Field f, Seen seen = {}) {
  Readings readings;
  readings.time = kDt * static_cast<double>(k);
  readings.dt = kDt;
  readings.left = f.l;
  readings.centre = f.c;
  readings.right = f.r;
  readings.right_now = f.r;  // a steady field: the right sensor reads now what its queue gives
  readings.puck_left = seen.puck_left;
  readings.robot_left = seen.robot_left;
  readings.robot_right = seen.robot_right;
  return readings;
}

// Decisions of lines 5-25 from one tick of a fresh controller (no history, so no recovery).
struct Decision {
  Oc2Branch branch;
  std::uint8_t order;
  Twist twist;
  MotorCommand command;
};
Decision decideOnce(Field f, Seen seen = {}, const Oc2Params& params = Oc2Params{}) {
  Oc2Controller controller(params);
  const MotorCommand command = controller.update(tick(0, f, seen));
  return {controller.lastBranch(), controller.lastOrder(), controller.lastTwist(), command};
}

std::string describe(const Decision& d) {
  return std::string(oc2BranchName(d.branch)) + " order " + std::to_string(d.order) + " v " +
         std::to_string(d.twist.v) + " w " + std::to_string(d.twist.omega);
}

bool isVeerLeft(const Decision& d, const Oc2Params& p = Oc2Params{}) {
  return d.twist.v == p.v_max && d.twist.omega == p.omega_max;
}
bool isVeerRight(const Decision& d, const Oc2Params& p = Oc2Params{}) {
  return d.twist.v == p.v_max && d.twist.omega == -p.omega_max;
}
bool isSlowForward(const Decision& d, const Oc2Params& p = Oc2Params{}) {
  return d.twist.v == p.slow_fraction * p.v_max && d.twist.omega == 0.0;
}

// ---- Lines 5-16: the order -------------------------------------------------------------------

TEST(Oc2Order, EachStrictOrderingSetsItsBitInThePapersSequence) {
  for (const OrderCase& o : kOrders) {
    EXPECT_EQ(oc2Order(o.field.l, o.field.c, o.field.r), o.bit) << o.name;
    EXPECT_EQ(decideOnce(o.field).order, o.bit) << o.name;
  }
}

// The name is the ordering itself: the three sensors from the brightest reading down.
TEST(Oc2Order, EachBitIsNamedByTheOrderingItStandsFor) {
  for (const OrderCase& o : kOrders) {
    std::array<std::pair<float, char>, 3> readings{
        {{o.field.l, 'L'}, {o.field.c, 'C'}, {o.field.r, 'R'}}};
    std::sort(readings.begin(), readings.end(), [](auto a, auto b) { return a.first > b.first; });
    const std::string expected = std::string(1, readings[0].second) + " >= " + readings[1].second +
                                 " >= " + readings[2].second;
    EXPECT_EQ(oc2OrderName(o.bit), expected) << o.name;
  }
  EXPECT_STREQ(oc2OrderName(0), "");
  EXPECT_STREQ(oc2OrderName(kOrderRCL | kOrderCRL), "");
}

TEST(Oc2Order, TiesFallToTheEarlierCondition) {
  // Each tie satisfies two lines; the earlier one wins.
  EXPECT_EQ(oc2Order(0.5f, 0.5f, 0.5f), kOrderRCL) << "all equal: line 5";
  EXPECT_EQ(oc2Order(0.2f, 0.6f, 0.6f), kOrderRCL) << "R = C > L: R>=C>=L before C>=R>=L";
  EXPECT_EQ(oc2Order(0.6f, 0.2f, 0.6f), kOrderRLC) << "R = L > C: R>=L>=C before L>=R>=C";
  EXPECT_EQ(oc2Order(0.6f, 0.6f, 0.2f), kOrderCLR) << "C = L > R: C>=L>=R before L>=C>=R";
  EXPECT_EQ(oc2Order(0.2f, 0.6f, 0.2f), kOrderCRL) << "C > R = L: C>=R>=L before C>=L>=R";
  EXPECT_EQ(oc2Order(0.2f, 0.2f, 0.6f), kOrderRCL) << "R > C = L: R>=C>=L before R>=L>=C";
  EXPECT_EQ(oc2Order(0.6f, 0.2f, 0.2f), kOrderLRC) << "L > C = R: L>=R>=C before L>=C>=R";
  // The tie decides the action: L > C = R is order 8 (in PUCK_MASK 13), not 32 (not in it), so a
  // puck on the left is gathered.
  const Decision d = decideOnce({0.6f, 0.2f, 0.2f}, Seen{.puck_left = true});
  EXPECT_EQ(d.branch, Oc2Branch::kPuckVeerLeft) << describe(d);
}

TEST(Oc2Order, ANanReadingMatchesNoOrderingAndFallsToTheRightTurn) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(oc2Order(nan, 0.5f, 0.5f), 0);
  EXPECT_EQ(oc2Order(0.5f, nan, 0.5f), 0);
  EXPECT_EQ(oc2Order(0.5f, 0.5f, nan), 0);
  const Decision d = decideOnce({0.5f, nan, 0.5f}, Seen{.puck_left = true});
  EXPECT_EQ(d.branch, Oc2Branch::kVeerRight) << describe(d);
}

// ---- Lines 17-25: the actions ----------------------------------------------------------------

TEST(Oc2Controller, PuckOnTheLeftTurnsLeftInEveryOrderingWhosePuckMaskBitIsSet) {
  const Oc2Params params;
  ASSERT_EQ(params.puck_mask, 13);
  ASSERT_EQ(params.align_mask, 18);
  for (const OrderCase& o : kOrders) {
    const Decision d = decideOnce(o.field, Seen{.puck_left = true});
    ASSERT_EQ(d.order, o.bit) << o.name;
    if ((params.puck_mask & o.bit) != 0) {  // bits 1, 4, 8
      EXPECT_EQ(d.branch, Oc2Branch::kPuckVeerLeft) << o.name << ": " << describe(d);
      EXPECT_TRUE(isVeerLeft(d)) << o.name << ": " << describe(d);
    } else {  // 2 and 16 are caught by the align rule, 32 is the one the paper keeps clear
      EXPECT_NE(d.branch, Oc2Branch::kPuckVeerLeft) << o.name << ": " << describe(d);
    }
  }
}

TEST(Oc2Controller, WithAPuckOnTheLeftOnlyTheLCROrderingVeersRight) {
  for (const OrderCase& o : kOrders) {
    const Decision d = decideOnce(o.field, Seen{.puck_left = true});
    const Oc2Branch expected = o.bit == kOrderLCR                     ? Oc2Branch::kVeerRight
                               : (Oc2Params{}.puck_mask & o.bit) != 0 ? Oc2Branch::kPuckVeerLeft
                                                                      : Oc2Branch::kAlignVeerLeft;
    EXPECT_EQ(d.branch, expected) << o.name << ": " << describe(d);
  }
}

TEST(Oc2Controller, WithoutAPuckTurnsLeftOnlyInOrderingsWhoseAlignMaskBitIsSet) {
  const Oc2Params params;
  for (const OrderCase& o : kOrders) {
    const Decision d = decideOnce(o.field);
    if ((params.align_mask & o.bit) != 0) {  // bits 2, 16: C is the largest reading
      EXPECT_EQ(d.branch, Oc2Branch::kAlignVeerLeft) << o.name << ": " << describe(d);
      EXPECT_TRUE(isVeerLeft(d)) << o.name;
    } else {
      EXPECT_EQ(d.branch, Oc2Branch::kVeerRight) << o.name << ": " << describe(d);
      EXPECT_TRUE(isVeerRight(d)) << o.name;
    }
  }
}

TEST(Oc2Controller, PuckRuleFallsThroughToAlignThenRightInOrderingsOutsideThePuckMask) {
  // With puck_left, orderings outside PUCK_MASK behave exactly as without a puck.
  const Oc2Params params;
  for (const OrderCase& o : kOrders) {
    if ((params.puck_mask & o.bit) != 0) continue;
    EXPECT_EQ(decideOnce(o.field, Seen{.puck_left = true}).branch, decideOnce(o.field).branch)
        << o.name;
  }
}

TEST(Oc2Controller, MasksAreParametersEveryBitOfEachMaskActsAlone) {
  for (const OrderCase& o : kOrders) {
    for (const OrderCase& set : kOrders) {
      Oc2Params puck_only;
      puck_only.puck_mask = set.bit;
      puck_only.align_mask = 0;
      const Decision with_puck = decideOnce(o.field, Seen{.puck_left = true}, puck_only);
      EXPECT_EQ(with_puck.branch,
                o.bit == set.bit ? Oc2Branch::kPuckVeerLeft : Oc2Branch::kVeerRight)
          << "puck mask " << int(set.bit) << ", " << o.name;
      EXPECT_EQ(decideOnce(o.field, Seen{}, puck_only).branch, Oc2Branch::kVeerRight)
          << "the puck mask needs a puck";

      Oc2Params align_only;
      align_only.puck_mask = 0;
      align_only.align_mask = set.bit;
      EXPECT_EQ(decideOnce(o.field, Seen{}, align_only).branch,
                o.bit == set.bit ? Oc2Branch::kAlignVeerLeft : Oc2Branch::kVeerRight)
          << "align mask " << int(set.bit) << ", " << o.name;
    }
  }
}

TEST(Oc2Controller, RightIndicatingBlackWithCentreAtLeastLeftVeersLeftAwayFromTheGoal) {
  const Oc2Params params;
  for (const Field f : {Field{0.3f, 0.5f, 0.0f}, Field{0.3f, 0.3f, 0.0f}, Field{0.0f, 0.0f, 0.0f},
                        Field{0.0f, 0.9f, 0.04f}, Field{0.01f, 0.02f, 0.049f}}) {
    // Whatever the camera sees: the goal rule comes before the robot checks.
    for (const Seen seen :
         {Seen{}, Seen{.puck_left = true, .robot_left = true, .robot_right = true},
          Seen{.robot_left = true}}) {
      const Decision d = decideOnce(f, seen);
      EXPECT_EQ(d.branch, Oc2Branch::kGoalVeerLeft) << f.l << " " << f.c << " " << f.r;
      EXPECT_TRUE(isVeerLeft(d, params));
    }
  }
}

TEST(Oc2Controller, RightBlackButCentreBelowLeftIsNotTheGoalRule) {
  // R black, C < L: L >= C >= R is order 32, in neither mask -> veer right (or slow if blocked).
  Decision d = decideOnce({0.5f, 0.3f, 0.0f});
  EXPECT_EQ(d.order, kOrderLCR);
  EXPECT_EQ(d.branch, Oc2Branch::kVeerRight) << describe(d);
  d = decideOnce({0.5f, 0.3f, 0.0f}, Seen{.robot_right = true});
  EXPECT_EQ(d.branch, Oc2Branch::kSlowForward) << describe(d);
  // R black, C < L in the ordering L >= R >= C (order 8): a puck on the left is gathered by the
  // puck rule, not by the goal rule.
  d = decideOnce({0.5f, 0.0f, 0.02f}, Seen{.puck_left = true});
  EXPECT_EQ(d.order, kOrderLRC);
  EXPECT_EQ(d.branch, Oc2Branch::kPuckVeerLeft) << describe(d);
}

TEST(Oc2Controller, RightAtOrAboveTheBlackThresholdIsNotBlack) {
  Oc2Params params;
  params.black_threshold = 0.05;
  // R = 0.05 is not below 0.05: C > R > L is order 2 -> the align rule, here blocked on the left.
  Decision d = decideOnce({0.01f, 0.5f, 0.05f}, Seen{.robot_left = true}, params);
  EXPECT_NE(d.branch, Oc2Branch::kGoalVeerLeft) << describe(d);
  EXPECT_EQ(d.branch, Oc2Branch::kVeerRight) << "align blocked by the robot: " << describe(d);
  // The threshold is a parameter.
  params.black_threshold = 0.1;
  d = decideOnce({0.01f, 0.5f, 0.05f}, Seen{.robot_left = true}, params);
  EXPECT_EQ(d.branch, Oc2Branch::kGoalVeerLeft) << describe(d);
}

TEST(Oc2Controller, BlackMeansStrictlyBelowTheThreshold) {
  Oc2Params params;
  params.black_threshold = 0.0625;  // exact in float and double
  EXPECT_EQ(decideOnce({0.01f, 0.5f, 0.0625f}, Seen{.robot_left = true}, params).branch,
            Oc2Branch::kVeerRight);
  EXPECT_EQ(decideOnce({0.01f, 0.5f, 0.0624f}, Seen{.robot_left = true}, params).branch,
            Oc2Branch::kGoalVeerLeft);
}

TEST(Oc2Controller, CentreOnBlackWithABrightLeftIsNotTheGoalRuleAsThePaperWritesIt) {
  // Entering the band head-on: C and R black, L (an older reading) still bright. C >= L fails, so
  // line 17 does not fire: L >= R >= C is order 8, veer right without a puck.
  const Decision d = decideOnce({0.9f, 0.0f, 0.0f});
  EXPECT_EQ(d.order, kOrderLRC);
  EXPECT_EQ(d.branch, Oc2Branch::kVeerRight) << describe(d);
}

TEST(Oc2Controller, SimulatorGoalRuleVeersLeftWheneverTheCentreIsBlack) {
  Oc2Params params;
  params.simulator_goal_rule = true;
  EXPECT_EQ(decideOnce({0.9f, 0.0f, 0.0f}, {}, params).branch, Oc2Branch::kGoalVeerLeft);
  EXPECT_EQ(decideOnce({0.9f, 0.01f, 0.8f}, {}, params).branch, Oc2Branch::kGoalVeerLeft);
  // R black with C bright is no longer the goal rule: C > L > R is the align ordering.
  const Decision d = decideOnce({0.5f, 0.8f, 0.0f}, {}, params);
  EXPECT_EQ(d.branch, Oc2Branch::kAlignVeerLeft) << describe(d);
}

TEST(Oc2Controller, CurrentRightSensorOptionTestsTheUnqueuedReadingForBlack) {
  // The right outer sensor is on the band now; its queued reading R is still bright, C > L.
  Readings readings = tick(0, {0.5f, 0.8f, 0.9f});
  readings.right_now = 0.0f;
  Oc2Params current;
  current.black_from_current_right = true;
  Oc2Controller with_current(current);
  with_current.update(readings);
  EXPECT_EQ(with_current.lastBranch(), Oc2Branch::kGoalVeerLeft);
  EXPECT_EQ(with_current.lastOrder(), kOrderRCL) << "the order still uses the queued R";
  Oc2Params queued;
  queued.black_from_current_right = false;
  Oc2Controller as_written(queued);
  as_written.update(readings);
  EXPECT_EQ(as_written.lastBranch(), Oc2Branch::kVeerRight) << "line 17 reads the queued R";
  // And the other way round: the queued R black but the sensor bright now is not the goal rule.
  readings = tick(0, {0.5f, 0.8f, 0.0f});
  readings.right_now = 0.9f;
  Oc2Controller bright_now(current);
  bright_now.update(readings);
  EXPECT_NE(bright_now.lastBranch(), Oc2Branch::kGoalVeerLeft);
}

TEST(Oc2Controller, RobotOnTheLeftBlocksBothLeftRules) {
  for (const OrderCase& o : kOrders) {
    // Puck and align orderings alike: with a robot on the left no left turn, the right turn
    // instead.
    for (const bool puck : {false, true}) {
      const Decision d = decideOnce(o.field, Seen{.puck_left = puck, .robot_left = true});
      EXPECT_EQ(d.branch, Oc2Branch::kVeerRight)
          << o.name << " puck " << puck << ": " << describe(d);
      EXPECT_TRUE(isVeerRight(d));
    }
  }
}

TEST(Oc2Controller, RobotOnTheRightBlocksTheRightTurnGoingSlowlyForward) {
  const Oc2Params params;
  for (const OrderCase& o : kOrders) {
    const Decision d = decideOnce(o.field, Seen{.robot_right = true});
    if ((params.align_mask & o.bit) != 0) {
      EXPECT_EQ(d.branch, Oc2Branch::kAlignVeerLeft) << o.name << ": a free left side still turns";
    } else {
      EXPECT_EQ(d.branch, Oc2Branch::kSlowForward) << o.name << ": " << describe(d);
      EXPECT_TRUE(isSlowForward(d, params)) << describe(d);
    }
  }
}

TEST(Oc2Controller, RobotsOnBothSidesGoSlowlyForwardInEveryOrdering) {
  const Oc2Params params;
  for (const OrderCase& o : kOrders) {
    for (const bool puck : {false, true}) {
      const Decision d =
          decideOnce(o.field, Seen{.puck_left = puck, .robot_left = true, .robot_right = true});
      EXPECT_EQ(d.branch, Oc2Branch::kSlowForward) << o.name << ": " << describe(d);
      EXPECT_DOUBLE_EQ(d.twist.v, 0.25 * params.v_max);
      EXPECT_EQ(d.twist.omega, 0.0);
    }
  }
}

TEST(Oc2Controller, CommandIsTheTwistThroughToSetSpeeds) {
  Oc2Params params;
  params.v_max = 0.15;
  params.omega_max = 4.0;
  params.drive.full_speed = 0.5;
  for (const OrderCase& o : kOrders) {
    for (const Seen seen : {Seen{}, Seen{.puck_left = true}, Seen{.robot_left = true},
                            Seen{.robot_left = true, .robot_right = true}}) {
      const Decision d = decideOnce(o.field, seen, params);
      const MotorCommand expected = toSetSpeeds(d.twist, params.drive);
      EXPECT_EQ(d.command.left, expected.left);
      EXPECT_EQ(d.command.right, expected.right);
    }
  }
  // Left turn: the right track faster; right turn: the left one; slow forward: equal.
  EXPECT_GT(decideOnce(kOrders[1].field, {}, params).command.right,
            decideOnce(kOrders[1].field, {}, params).command.left);
  EXPECT_GT(decideOnce(kOrders[0].field, {}, params).command.left,
            decideOnce(kOrders[0].field, {}, params).command.right);
  const MotorCommand slow =
      decideOnce(kOrders[0].field, Seen{.robot_left = true, .robot_right = true}, params).command;
  EXPECT_EQ(slow.left, slow.right);
  EXPECT_EQ(slow.left, std::lround(0.25 * 0.15 / 0.5 * 400.0));
}

TEST(Oc2Controller, DecisionsAreStatelessOutsideRecovery) {
  // Lines 5-25 depend on the current readings only: any sequence of changing readings gives, tick
  // by tick, what a fresh controller gives.
  Oc2Controller controller(Oc2Params{});
  for (long k = 0; k < 3000; ++k) {
    const OrderCase& o = kOrders[static_cast<std::size_t>(k % 6)];
    const Seen seen{.puck_left = (k / 6) % 2 == 1,
                    .robot_left = (k / 12) % 2 == 1,
                    .robot_right = (k / 24) % 2 == 1};
    controller.update(tick(k, o.field, seen));
    ASSERT_NE(controller.lastBranch(), Oc2Branch::kRecovery) << k;
    ASSERT_EQ(controller.lastBranch(), decideOnce(o.field, seen).branch) << k;
  }
}

// ---- Lines 1-4: recovery ---------------------------------------------------------------------

constexpr Field kFrozen{0.2f, 0.8f, 0.5f};  // order 2: align -> veer left when not recovering

// A field that keeps changing by more than recovery_change (0.02) between consecutive ticks.
Field moving(long k) {
  const float phase = static_cast<float>(k % 20) * 0.03f;
  return Field{0.1f + phase, 0.8f, 0.4f};
}

// First tick (from `from`) on which the controller is in recovery, or -1.
long firstRecovery(Oc2Controller& controller, long from, long to, Field f) {
  for (long k = from; k < to; ++k) {
    controller.update(tick(k, f));
    if (controller.lastBranch() == Oc2Branch::kRecovery) return k;
  }
  return -1;
}

TEST(Oc2Recovery, RecoveryStartsOnceTheFieldSensorsStayedFrozenForTheWindow) {
  Oc2Params params;
  params.recovery_window = 2.0;  // 100 intervals at 50 Hz: the 101st identical sample triggers
  Oc2Controller controller(params);
  EXPECT_EQ(firstRecovery(controller, 0, 1000, kFrozen), 100);
  EXPECT_LT(controller.lastTwist().v, 0.0);
  // Small noise below the change threshold counts as frozen too.
  Oc2Controller noisy(params);
  long k = 0;
  for (; k < 1000; ++k) {
    const float wiggle = (k % 2 == 0 ? 0.008f : -0.008f);  // range 0.016 <= 0.02
    noisy.update(tick(k, {0.3f + wiggle, 0.6f - wiggle, 0.45f + wiggle}));
    if (noisy.lastBranch() == Oc2Branch::kRecovery) break;
  }
  EXPECT_EQ(k, 100);
}

TEST(Oc2Recovery, AChangeOfExactlyTheThresholdIsNotAChange) {
  // "Not changed by more than recovery_change": max - min <= 0.02 is frozen. Readings are compared
  // at readCalibrated resolution (1/1000): 0.300 / 0.320 differ by 20 counts, 0.300 / 0.321 by 21.
  Oc2Controller at(Oc2Params{});
  Oc2Controller above(Oc2Params{});
  long k = 0;
  for (; k < 1000; ++k) {
    const float c_at = k % 2 == 0 ? 0.300f : 0.320f;
    const float c_above = k % 2 == 0 ? 0.300f : 0.321f;
    at.update(tick(k, {0.1f, c_at, 0.2f}));
    above.update(tick(k, {0.1f, c_above, 0.2f}));
    ASSERT_NE(above.lastBranch(), Oc2Branch::kRecovery) << k;
    if (at.lastBranch() == Oc2Branch::kRecovery) break;
  }
  EXPECT_EQ(k, 100);
}

TEST(Oc2Recovery, NoRecoveryWhileTheFieldSensorsChange) {
  Oc2Controller controller(Oc2Params{});
  for (long k = 0; k < 20000; ++k) {
    controller.update(tick(k, moving(k)));
    ASSERT_NE(controller.lastBranch(), Oc2Branch::kRecovery) << k;
  }
  // One changing sensor is enough, whichever it is.
  for (int channel = 0; channel < 3; ++channel) {
    Oc2Controller one(Oc2Params{});
    for (long k = 0; k < 2000; ++k) {
      Field f = kFrozen;
      const float step = (k / 40) % 2 == 0 ? 0.0f : 0.05f;  // a 0.05 step every 0.8 s
      (channel == 0 ? f.l : channel == 1 ? f.c : f.r) += step;
      one.update(tick(k, f));
      ASSERT_NE(one.lastBranch(), Oc2Branch::kRecovery) << "channel " << channel << " tick " << k;
    }
  }
}

TEST(Oc2Recovery, AChangeRestartsTheWindow) {
  Oc2Controller controller(Oc2Params{});
  // Frozen for 99 intervals, one jump, then frozen again: the window counts from the jump.
  EXPECT_EQ(firstRecovery(controller, 0, 100, kFrozen), -1);
  controller.update(tick(100, {0.3f, 0.8f, 0.5f}));
  ASSERT_NE(controller.lastBranch(), Oc2Branch::kRecovery);
  EXPECT_EQ(firstRecovery(controller, 101, 1000, {0.3f, 0.8f, 0.5f}), 200);
}

TEST(Oc2Recovery, RecoveryReversesForItsDurationThenResumes) {
  Oc2Params params;
  params.recovery_duration = 0.5;  // 25 ticks at 50 Hz
  Oc2Controller controller(params);
  const long start = firstRecovery(controller, 0, 1000, kFrozen);
  ASSERT_EQ(start, 100);
  const Twist reverse = controller.lastTwist();
  const MotorCommand reverse_command = toSetSpeeds(reverse, params.drive);
  // Backing away changes the readings, so the timer is not restarted.
  long k = start + 1;
  long recovery_ticks = 1;
  for (; k < start + 100; ++k) {
    const MotorCommand command = controller.update(tick(k, moving(k)));
    if (controller.lastBranch() != Oc2Branch::kRecovery) break;
    ++recovery_ticks;
    // The same reverse throughout one recovery.
    ASSERT_EQ(controller.lastTwist().v, reverse.v);
    ASSERT_EQ(controller.lastTwist().omega, reverse.omega);
    ASSERT_EQ(command.left, reverse_command.left);
    ASSERT_EQ(command.right, reverse_command.right);
    ASSERT_EQ(controller.lastOrder(), 0) << "lines 5-16 are not reached";
  }
  // duration / dt = 25 ticks (26 if k * dt rounds just below the end time).
  EXPECT_GE(recovery_ticks, 25);
  EXPECT_LE(recovery_ticks, 26);
  // Then Algorithm 1 resumes at once with the current readings.
  EXPECT_EQ(controller.lastBranch(), decideOnce(moving(k)).branch);
  EXPECT_GT(controller.lastTwist().v, 0.0);
}

TEST(Oc2Recovery, RecoveryTimerKeepsRestartingWhileTheSensorsStayFrozen) {
  // Line 1 runs before line 3 on every tick: a robot that cannot move keeps reversing, with the
  // reverse drawn when its recovery started.
  Oc2Controller controller(Oc2Params{});
  ASSERT_EQ(firstRecovery(controller, 0, 1000, kFrozen), 100);
  const Twist reverse = controller.lastTwist();
  for (long k = 101; k < 2000; ++k) {
    controller.update(tick(k, kFrozen));
    ASSERT_EQ(controller.lastBranch(), Oc2Branch::kRecovery) << k;
    ASSERT_EQ(controller.lastTwist().v, reverse.v) << k;
    ASSERT_EQ(controller.lastTwist().omega, reverse.omega) << k;
  }
}

TEST(Oc2Recovery, ReverseIsDrawnWithinItsRangesOncePerRecovery) {
  const Oc2Params params;
  std::vector<Twist> draws;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Oc2Params seeded = params;
    seeded.seed = seed;
    Oc2Controller controller(seeded);
    ASSERT_EQ(firstRecovery(controller, 0, 1000, kFrozen), 100);
    draws.push_back(controller.lastTwist());
  }
  double v_lo = 1e9, v_hi = -1e9, w_lo = 1e9, w_hi = -1e9;
  int positive_omega = 0;
  for (const Twist& t : draws) {
    EXPECT_LE(t.v, -params.recovery_speed_min);
    EXPECT_GE(t.v, -params.recovery_speed_max);
    EXPECT_GE(t.omega, params.recovery_omega_min);
    EXPECT_LE(t.omega, params.recovery_omega_max);
    v_lo = std::fmin(v_lo, t.v);
    v_hi = std::fmax(v_hi, t.v);
    w_lo = std::fmin(w_lo, t.omega);
    w_hi = std::fmax(w_hi, t.omega);
    if (t.omega > 0.0) ++positive_omega;
  }
  // The ranges are covered, and omega turns both ways.
  const double v_span = params.recovery_speed_max - params.recovery_speed_min;
  const double w_span = params.recovery_omega_max - params.recovery_omega_min;
  EXPECT_LT(v_lo, -params.recovery_speed_max + 0.05 * v_span);
  EXPECT_GT(v_hi, -params.recovery_speed_min - 0.05 * v_span);
  EXPECT_LT(w_lo, params.recovery_omega_min + 0.05 * w_span);
  EXPECT_GT(w_hi, params.recovery_omega_max - 0.05 * w_span);
  EXPECT_GT(positive_omega, 100);
  EXPECT_LT(positive_omega, 200);
}

TEST(Oc2Recovery, EachRecoveryDrawsANewReverse) {
  Oc2Params params;
  params.recovery_duration = 0.2;
  Oc2Controller controller(params);
  std::set<double> omegas;
  long k = 0;
  for (int recovery = 0; recovery < 10; ++recovery) {
    const long start = firstRecovery(controller, k, k + 1000, kFrozen);
    ASSERT_GE(start, 0);
    omegas.insert(controller.lastTwist().omega);
    // Let it end: changing readings until the recovery is over.
    for (k = start + 1; k < start + 200; ++k) {
      controller.update(tick(k, moving(k)));
      if (controller.lastBranch() != Oc2Branch::kRecovery) break;
    }
    ASSERT_NE(controller.lastBranch(), Oc2Branch::kRecovery);
    ++k;
  }
  EXPECT_EQ(omegas.size(), 10u);
}

std::vector<Twist> recoveryDraws(std::uint64_t seed) {
  Oc2Params params;
  params.seed = seed;
  params.recovery_duration = 0.1;
  Oc2Controller controller(params);
  std::vector<Twist> draws;
  long k = 0;
  while (draws.size() < 20) {
    // 150 frozen ticks (one recovery), then 10 changing ones.
    for (long i = 0; i < 150; ++i, ++k) {
      controller.update(tick(k, kFrozen));
      if (i == 100) draws.push_back(controller.lastTwist());
    }
    for (long i = 0; i < 10; ++i, ++k) controller.update(tick(k, moving(k)));
  }
  return draws;
}

TEST(Oc2Recovery, RecoveryIsReproducibleBySeed) {
  const std::vector<Twist> a = recoveryDraws(42);
  const std::vector<Twist> b = recoveryDraws(42);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].v, b[i].v) << i;
    EXPECT_EQ(a[i].omega, b[i].omega) << i;
    EXPECT_LT(a[i].v, 0.0) << i;
  }
  for (const std::uint64_t other : {0ULL, 1ULL, 43ULL}) {
    const std::vector<Twist> c = recoveryDraws(other);
    bool differs = false;
    for (std::size_t i = 0; i < a.size(); ++i) differs = differs || a[i].omega != c[i].omega;
    EXPECT_TRUE(differs) << "seed " << other;
  }
}

TEST(Oc2Recovery, WindowFollowsDtAndIsClampedToTheHistoryBuffer) {
  {
    // 100 Hz: the same 2 s window is 200 intervals.
    Oc2Controller controller(Oc2Params{});
    long k = 0;
    for (; k < 1000; ++k) {
      Readings r = tick(k, kFrozen);
      r.time = 0.01 * static_cast<double>(k);
      r.dt = 0.01;
      controller.update(r);
      if (controller.lastBranch() == Oc2Branch::kRecovery) break;
    }
    EXPECT_EQ(k, 200);
  }
  {
    // 10 s at 50 Hz would be 500 intervals: clamped to the buffer's 255.
    Oc2Params params;
    params.recovery_window = 10.0;
    Oc2Controller controller(params);
    EXPECT_EQ(firstRecovery(controller, 0, 2000, kFrozen), static_cast<long>(kOc2HistoryTicks) - 1);
  }
  {
    // A window shorter than a tick compares two consecutive ticks.
    Oc2Params params;
    params.recovery_window = 0.001;
    Oc2Controller controller(params);
    EXPECT_EQ(firstRecovery(controller, 0, 10, kFrozen), 1);
  }
}

TEST(Oc2Recovery, RecoveryCanBeSwitchedOffAsInThe2DSimulator) {
  Oc2Params params;
  params.recovery = false;
  Oc2Controller controller(params);
  EXPECT_EQ(firstRecovery(controller, 0, 5000, kFrozen), -1);
  EXPECT_EQ(controller.lastBranch(), Oc2Branch::kAlignVeerLeft);
}

TEST(Oc2Recovery, AClockThatGoesBackForgetsTheHistoryAndTheRecovery) {
  Oc2Controller controller(Oc2Params{});
  ASSERT_EQ(firstRecovery(controller, 0, 1000, kFrozen), 100);
  // A new trial from t = 0: no recovery, and a full window is needed again.
  EXPECT_EQ(firstRecovery(controller, 0, 1000, kFrozen), 100);
}

TEST(Oc2Controller, BranchNamesAreStable) {
  EXPECT_STREQ(oc2BranchName(Oc2Branch::kNone), "none");
  EXPECT_STREQ(oc2BranchName(Oc2Branch::kRecovery), "recovery");
  EXPECT_STREQ(oc2BranchName(Oc2Branch::kGoalVeerLeft), "goal_veer_left");
  EXPECT_STREQ(oc2BranchName(Oc2Branch::kPuckVeerLeft), "puck_veer_left");
  EXPECT_STREQ(oc2BranchName(Oc2Branch::kAlignVeerLeft), "align_veer_left");
  EXPECT_STREQ(oc2BranchName(Oc2Branch::kVeerRight), "veer_right");
  EXPECT_STREQ(oc2BranchName(Oc2Branch::kSlowForward), "slow_forward");
  EXPECT_EQ(Oc2Controller(Oc2Params{}).lastBranch(), Oc2Branch::kNone);
}

}  // namespace
}  // namespace zt::ctl
