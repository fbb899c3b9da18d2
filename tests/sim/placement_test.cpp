#include "sim/placement.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "description/world_loader.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

TEST(Placement, RandomBodiesDoNotOverlapAndKeepTheWallDistance) {
  const auto world = zt::test::publishedLine({{"robots.count", "16"}, {"pucks.count", "100"}});
  const Placement p = placeBodies(world);
  ASSERT_EQ(p.robots.size(), 16u);
  ASSERT_EQ(p.pucks.size(), 100u);
  std::vector<Polygon> all;
  for (const auto& r : p.robots) all.push_back(placed(footprint(world.robots.body), r));
  for (const auto& q : p.pucks) all.push_back(placed(footprint(world.pucks.body), q));
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (const auto& v : all[i]) {
      EXPECT_GE(v.x(), 0.05 - 1e-9);
      EXPECT_LE(v.x(), world.arena.width - 0.05 + 1e-9);
      EXPECT_GE(v.y(), 0.05 - 1e-9);
      EXPECT_LE(v.y(), world.arena.height - 0.05 + 1e-9);
    }
    for (std::size_t j = i + 1; j < all.size(); ++j) EXPECT_FALSE(overlap(all[i], all[j], 0.0));
  }
}

TEST(Placement, SameSeedSamePlacementOtherSeedOther) {
  const auto a = zt::test::publishedLine({{"trial.seed", "5"}});
  const auto b = zt::test::publishedLine({{"trial.seed", "6"}});
  EXPECT_EQ(placeBodies(a).pucks[3].x, placeBodies(a).pucks[3].x);
  EXPECT_NE(placeBodies(a).pucks[3].x, placeBodies(b).pucks[3].x);
}

TEST(Placement, OverlappingGivenPosesAreAnInputError) {
  const auto w = zt::test::publishedLine(
      {{"robots.count", "2"}, {"robots.poses", "[[0.5, 0.5, 0], [0.55, 0.5, 0]]"}});
  EXPECT_THROW(placeBodies(w), InputError);
}

TEST(Placement, TooManyBodiesIsAnInputErrorNamingTheCount) {
  const auto w = zt::test::publishedLine({{"robots.count", "80"}});
  try {
    placeBodies(w);
    FAIL() << "80 robots cannot fit";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "robots.count");
  }
}

}  // namespace
}  // namespace zt::sim
