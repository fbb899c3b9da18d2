#include "core/rng.hpp"

#include <gtest/gtest.h>

namespace zt {

TEST(Rng, SameKeyGivesSameStream) {
  Rng a(deriveSeed(7, 0, 2, "wander"));
  Rng b(deriveSeed(7, 0, 2, "wander"));
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(Rng, EveryKeyPartChangesTheSeed) {
  const auto base = deriveSeed(7, 0, 2, "wander");
  EXPECT_NE(base, deriveSeed(8, 0, 2, "wander"));
  EXPECT_NE(base, deriveSeed(7, 1, 2, "wander"));
  EXPECT_NE(base, deriveSeed(7, 0, 3, "wander"));
  EXPECT_NE(base, deriveSeed(7, 0, 2, "proximity"));
}

TEST(Rng, UniformStaysInRangeWithMeanNearHalf) {
  Rng r(42);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

TEST(Rng, NormalHasUnitVariance) {
  Rng r(3);
  double s = 0, s2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 0.02);
  EXPECT_NEAR(s2 / n, 1.0, 0.02);
}

}  // namespace zt
