#include "core/lens.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace zt {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Lens, OpticalAxisLandsOnTheImageCentre) {
  for (const LensDef& def : {LensDef{}, LensDef::stock()}) {
    const auto p = Lens(def).project(Vec3(0, 0, 1));
    ASSERT_TRUE(p);
    EXPECT_DOUBLE_EQ(p->x, 160.0);
    EXPECT_DOUBLE_EQ(p->y, 100.0);
  }
}

TEST(Lens, StockLensEdgesSitAtHalfItsFieldOfView) {
  const Lens lens(LensDef::stock());
  const auto right = lens.projectUnclipped(Vec3(std::tan(37.5 * kDeg), 0, 1));
  const auto bottom = lens.projectUnclipped(Vec3(0, std::tan(23.5 * kDeg), 1));
  EXPECT_NEAR(right->x, 320.0, 1e-9);
  EXPECT_NEAR(bottom->y, 200.0, 1e-9);
}

TEST(Lens, EquidistantRadiusGrowsLinearlyWithAngle) {
  const Lens lens{LensDef{}};  // 110 deg across 320 px
  const double f = 320.0 / (110.0 * kDeg);
  for (double deg : {10.0, 30.0, 55.0}) {
    const auto p = lens.projectUnclipped(Vec3(std::sin(deg * kDeg), 0, std::cos(deg * kDeg)));
    EXPECT_NEAR(p->x - 160.0, f * deg * kDeg, 1e-9) << deg;
  }
}

TEST(Lens, UnprojectInvertsProject) {
  for (const LensDef& def : {LensDef{}, LensDef::stock()}) {
    const Lens lens(def);
    for (double px : {0.5, 37.0, 160.0, 300.25})
      for (double py : {0.5, 100.0, 199.5}) {
        const auto p = lens.project(lens.unproject(px, py));
        ASSERT_TRUE(p);
        EXPECT_NEAR(p->x, px, 1e-9);
        EXPECT_NEAR(p->y, py, 1e-9);
      }
  }
}

TEST(Lens, DirectionsBehindOrOutsideDoNotProject) {
  const Lens lens{LensDef{}};
  EXPECT_FALSE(lens.project(Vec3(0, 0, -1)));
  EXPECT_FALSE(lens.project(Vec3(1, 0, 0.01)));  // 89 deg off axis: outside the 55 deg half-width
}

TEST(Lens, ImpossibleParametersAreRejected) {
  LensDef wide;
  wide.h_fov = 170 * kDeg;  // corners beyond 90 deg
  EXPECT_NE(Lens::validate(wide), "");
  LensDef flat = LensDef::stock();
  flat.v_fov = 0;
  EXPECT_NE(Lens::validate(flat), "");
  EXPECT_EQ(Lens::validate(LensDef{}), "");
  EXPECT_EQ(Lens::validate(LensDef::stock()), "");
}

}  // namespace
}  // namespace zt
