#include "control/wander.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace zt::ctl {
namespace {

constexpr double kDt = 0.01;

WanderParams quietParams(std::uint64_t seed = 7) {
  WanderParams params;
  params.cruise = 300;
  params.turn = 250;
  params.obstacle_level = 3;
  params.turn_min = 0.3;
  params.turn_max = 1.2;
  params.random_turn_rate = 0.0;
  params.seed = seed;
  return params;
}

Readings tick(long k, std::uint8_t prox_left = 0, std::uint8_t prox_right = 0) {
  Readings readings;
  readings.time = kDt * static_cast<double>(k);  // k * dt, not accumulated: no drift over long runs
  readings.dt = kDt;
  readings.prox_left_leds = prox_left;
  readings.prox_right_leds = prox_right;
  return readings;
}

bool isForward(const MotorCommand& c, const WanderParams& p) {
  return c.left == p.cruise && c.right == p.cruise;
}
bool isSpinLeft(const MotorCommand& c, const WanderParams& p) {
  return c.left == -p.turn && c.right == p.turn;
}
bool isSpinRight(const MotorCommand& c, const WanderParams& p) {
  return c.left == p.turn && c.right == -p.turn;
}

// Varied readings: mostly open, sometimes an obstacle on either side or both (ties).
Readings variedTick(long k) {
  const auto h = static_cast<std::uint32_t>(k) * 2654435761u;
  const auto left = static_cast<std::uint8_t>((h >> 8) % 97 < 6 ? (h >> 16) % 7 : (h >> 20) % 3);
  const auto right = static_cast<std::uint8_t>((h >> 12) % 89 < 6 ? (h >> 24) % 7 : (h >> 4) % 3);
  return tick(k, left, right);
}

std::vector<MotorCommand> run(WanderController& controller, long ticks) {
  std::vector<MotorCommand> commands;
  commands.reserve(static_cast<std::size_t>(ticks));
  for (long k = 0; k < ticks; ++k) commands.push_back(controller.update(variedTick(k)));
  return commands;
}

bool sameCommands(const std::vector<MotorCommand>& a, const std::vector<MotorCommand>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const MotorCommand& x, const MotorCommand& y) {
                      return x.left == y.left && x.right == y.right;
                    });
}

TEST(WanderController, WanderDrivesForwardWhenNothingIsNear) {
  const WanderParams params = quietParams();
  WanderController controller(params);
  for (long k = 0; k < 10000; ++k) {
    // Anything below obstacle_level (3) on either side is "nothing near".
    const auto left = static_cast<std::uint8_t>(k % 3);
    const auto right = static_cast<std::uint8_t>((k / 3) % 3);
    const MotorCommand command = controller.update(tick(k, left, right));
    ASSERT_TRUE(isForward(command, params))
        << "tick " << k << ": " << command.left << ", " << command.right;
  }
}

TEST(WanderController, WanderSpinsAwayFromTheCloserSide) {
  const WanderParams params = quietParams();
  {
    WanderController controller(params);
    EXPECT_TRUE(isSpinRight(controller.update(tick(0, 5, 1)), params)) << "left high: turn right";
  }
  {
    WanderController controller(params);
    EXPECT_TRUE(isSpinLeft(controller.update(tick(0, 1, 5)), params)) << "right high: turn left";
  }
  {
    WanderController controller(params);
    EXPECT_TRUE(isSpinRight(controller.update(tick(0, 3, 0)), params)) << "left at the level";
  }
  {
    WanderController controller(params);
    EXPECT_TRUE(isSpinLeft(controller.update(tick(0, 0, 3)), params)) << "right at the level";
  }
  {
    // Both above the level, the higher one still decides.
    WanderController controller(params);
    EXPECT_TRUE(isSpinLeft(controller.update(tick(0, 4, 6)), params));
  }
  // Ties pick a side at random: over many seeds both sides occur, roughly evenly.
  int left_turns = 0;
  int right_turns = 0;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    WanderController controller(quietParams(seed));
    const MotorCommand command = controller.update(tick(0, 4, 4));
    if (isSpinLeft(command, params)) ++left_turns;
    if (isSpinRight(command, params)) ++right_turns;
  }
  EXPECT_EQ(left_turns + right_turns, 400);
  EXPECT_GT(left_turns, 140);
  EXPECT_GT(right_turns, 140);
}

TEST(WanderController, WanderFinishesATurnBeforeLookingAgain) {
  WanderParams params = quietParams();
  params.turn_min = 0.5;
  params.turn_max = 0.5;
  WanderController controller(params);
  ASSERT_TRUE(isSpinRight(controller.update(tick(0, 6, 0)), params));
  // The obstacle moves to the right during the turn: the right turn goes on to its end...
  long k = 1;
  for (; k < 50; ++k) ASSERT_TRUE(isSpinRight(controller.update(tick(k, 0, 6)), params)) << k;
  // ...and at its end the sensors are read again, so a left turn starts at once.
  EXPECT_TRUE(isSpinLeft(controller.update(tick(k, 0, 6)), params));
}

TEST(WanderController, WanderTurnLastsBetweenMinAndMax) {
  const WanderParams params = quietParams(12345);
  WanderController controller(params);
  std::vector<double> durations;
  long k = 0;
  while (durations.size() < 400) {
    // One tick of obstacle on a side, then open space until the robot drives forward again.
    const bool left_side = durations.size() % 2 == 0;
    MotorCommand command = controller.update(tick(k++, left_side ? 6 : 0, left_side ? 0 : 6));
    ASSERT_TRUE(left_side ? isSpinRight(command, params) : isSpinLeft(command, params));
    long spin_ticks = 1;
    for (;;) {
      command = controller.update(tick(k++));
      if (isForward(command, params)) break;
      ASSERT_TRUE(left_side ? isSpinRight(command, params) : isSpinLeft(command, params));
      ++spin_ticks;
      ASSERT_LT(spin_ticks, 1000);
    }
    durations.push_back(static_cast<double>(spin_ticks) * kDt);
  }
  // A turn of duration d shows as ceil(d / dt) spin ticks: within [d, d + dt).
  const auto [lo, hi] = std::minmax_element(durations.begin(), durations.end());
  EXPECT_GE(*lo, params.turn_min - 1e-9);
  EXPECT_LE(*hi, params.turn_max + kDt + 1e-9);
  // Uniform over the range: the extremes are reached and the mean is the middle.
  const double range = params.turn_max - params.turn_min;
  EXPECT_LT(*lo, params.turn_min + 0.05 * range);
  EXPECT_GT(*hi, params.turn_max - 0.05 * range);
  double mean = 0.0;
  for (double d : durations) mean += d;
  mean /= static_cast<double>(durations.size());
  const double expected_mean = 0.5 * (params.turn_min + params.turn_max) + 0.5 * kDt;
  const double sigma_mean = range / std::sqrt(12.0 * static_cast<double>(durations.size()));
  EXPECT_NEAR(mean, expected_mean, 4.0 * sigma_mean);
}

TEST(WanderController, WanderSameSeedSameDecisions) {
  WanderParams params = quietParams(987654321);
  params.random_turn_rate = 1.0;
  WanderController a(params);
  WanderController b(params);
  const std::vector<MotorCommand> ca = run(a, 20000);
  const std::vector<MotorCommand> cb = run(b, 20000);
  EXPECT_TRUE(sameCommands(ca, cb));
  // Not trivially equal: the run holds forward driving and turns both ways.
  const auto count = [&](auto pred) {
    return std::count_if(ca.begin(), ca.end(),
                         [&](const MotorCommand& c) { return pred(c, params); });
  };
  EXPECT_GT(count(isForward), 1000);
  EXPECT_GT(count(isSpinLeft), 1000);
  EXPECT_GT(count(isSpinRight), 1000);
}

TEST(WanderController, WanderDifferentSeedsDiffer) {
  WanderParams params = quietParams();
  params.random_turn_rate = 1.0;
  std::vector<std::vector<MotorCommand>> runs;
  for (std::uint64_t seed : {0ULL, 1ULL, 2ULL, 3ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    params.seed = seed;
    WanderController controller(params);
    runs.push_back(run(controller, 20000));
    // Seed 0 too gives a working stream (a stuck all-zero stream would turn at every tick).
    const auto forward = std::count_if(runs.back().begin(), runs.back().end(),
                                       [&](const MotorCommand& c) { return isForward(c, params); });
    EXPECT_GT(forward, 1000) << "seed " << seed;
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (std::size_t j = i + 1; j < runs.size(); ++j) {
      EXPECT_FALSE(sameCommands(runs[i], runs[j])) << "runs " << i << " and " << j;
    }
  }
}

TEST(WanderController, WanderSpontaneousTurnRateMatchesParameter) {
  WanderParams params = quietParams(2024);
  params.random_turn_rate = 0.5;
  params.turn_min = 0.0;  // each spontaneous turn shows as exactly one spin tick
  params.turn_max = 0.0;
  WanderController controller(params);
  const double total_time = 10000.0;
  const long ticks = std::lround(total_time / kDt);
  long turns = 0;
  long left_turns = 0;
  for (long k = 0; k < ticks; ++k) {
    const MotorCommand command = controller.update(tick(k));
    if (isForward(command, params)) continue;
    ++turns;
    if (isSpinLeft(command, params)) ++left_turns;
  }
  // Each tick turns with probability p = 1 - exp(-rate dt): Binomial(ticks, p), mean ~ rate T.
  const double p = 1.0 - std::exp(-params.random_turn_rate * kDt);
  const double expected = static_cast<double>(ticks) * p;
  const double sigma = std::sqrt(expected * (1.0 - p));
  EXPECT_NEAR(static_cast<double>(turns), expected, 4.0 * sigma);
  EXPECT_NEAR(static_cast<double>(turns), params.random_turn_rate * total_time,
              4.0 * sigma + 0.01 * expected);
  // Random direction: about half each way.
  EXPECT_NEAR(static_cast<double>(left_turns), 0.5 * static_cast<double>(turns),
              4.0 * std::sqrt(0.25 * static_cast<double>(turns)));
}

TEST(WanderController, WanderNeverTurnsSpontaneouslyWhenNoTimePasses) {
  WanderParams params = quietParams(99);
  params.random_turn_rate = 5.0;
  WanderController controller(params);
  for (long k = 0; k < 10000; ++k) {
    Readings readings = tick(0);  // dt = 0: no time passes, no Poisson event can arrive
    readings.dt = 0.0;
    ASSERT_TRUE(isForward(controller.update(readings), params)) << k;
  }
}

}  // namespace
}  // namespace zt::ctl
