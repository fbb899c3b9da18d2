// Student's t quantiles against printed tables, and the 95 % interval of a known sample.
#include "experiment/stats.hpp"

#include <gtest/gtest.h>

namespace zt::exp {
namespace {

TEST(Stats, TwoSidedTQuantilesMatchTheTable) {
  // t_{0.975, dof} (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2)
  EXPECT_NEAR(studentTQuantileTwoSided(0.95, 1), 12.706, 1e-3);
  EXPECT_NEAR(studentTQuantileTwoSided(0.95, 2), 4.303, 1e-3);
  EXPECT_NEAR(studentTQuantileTwoSided(0.95, 4), 2.776, 1e-3);
  EXPECT_NEAR(studentTQuantileTwoSided(0.95, 9), 2.262, 1e-3);
  EXPECT_NEAR(studentTQuantileTwoSided(0.95, 29), 2.045, 1e-3);
  EXPECT_NEAR(studentTQuantileTwoSided(0.95, 100), 1.984, 1e-3);
}

TEST(Stats, NinetyFivePercentIntervalOfOneToFive) {
  // mean 3, s = sqrt(2.5), sem = sqrt(0.5), half-width t_{0.975,4} * sem = 2.7764451 * 0.7071068
  const SampleSummary s = summarize({1, 2, 3, 4, 5});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  ASSERT_TRUE(s.ci95);
  EXPECT_NEAR(s.ci95->first, 3.0 - 1.963243, 1e-5);
  EXPECT_NEAR(s.ci95->second, 3.0 + 1.963243, 1e-5);
}

TEST(Stats, OneValueHasNoInterval) {
  const SampleSummary s = summarize({0.4});
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.mean, 0.4);
  EXPECT_FALSE(s.ci95);
}

}  // namespace
}  // namespace zt::exp
