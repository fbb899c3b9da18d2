// trial.reposition_pucks_at: the paper's perturbation, every puck moved at one instant.
#include <gtest/gtest.h>

#include "description/world_loader.hpp"
#include "sim/placement.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

desc::WorldDescription smallWorld(const std::string& at) {
  return zt::test::publishedLine({{"robots.count", "2"},
                                  {"pucks.count", "12"},
                                  {"trial.duration", "1"},
                                  {"trial.reposition_pucks_at", at}});
}

std::vector<Pose2> pucksOf(const World& w) {
  std::vector<Pose2> out;
  for (int i = 0; i < w.puckCount(); ++i) out.push_back(w.puckPose(i));
  return out;
}

void stepTo(World& w, double t) {
  while (w.time() < t - 1e-9) w.step();
}

TEST(Reposition, EveryPuckMovesAtTheGivenTimeClearOfRobotsAndEachOther) {
  const auto desc = smallWorld("0.5");
  World w(desc);
  stepTo(w, 0.5);
  const std::vector<Pose2> before = pucksOf(w);
  w.step();
  const std::vector<Pose2> after = pucksOf(w);
  ASSERT_EQ(after.size(), 12u);
  std::vector<Polygon> bodies;
  for (int i = 0; i < w.robotCount(); ++i)
    bodies.push_back(placed(footprint(desc.robots.body), w.robot(i).pose));
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_GT(std::hypot(after[i].x - before[i].x, after[i].y - before[i].y), 1e-3) << "puck " << i;
    const Polygon p = placed(footprint(desc.pucks.body), after[i]);
    for (const auto& v : p) {
      EXPECT_GE(v.x(), desc.pucks.min_wall_distance - 1e-3);
      EXPECT_LE(v.x(), desc.arena.width - desc.pucks.min_wall_distance + 1e-3);
    }
    for (const Polygon& b : bodies) EXPECT_FALSE(overlap(p, b, 0.0)) << "puck " << i;
    bodies.push_back(p);
  }
}

TEST(Reposition, NothingMovesBeforeAndTheNewPlacesAreSeeded) {
  World a(smallWorld("0.5")), b(smallWorld("0.5")), never(smallWorld("0"));
  stepTo(a, 0.5);
  stepTo(never, 0.5);
  EXPECT_EQ(a.stateHash(), never.stateHash());  // identical up to the repositioning
  stepTo(a, 1.0);
  stepTo(b, 1.0);
  stepTo(never, 1.0);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_NE(a.stateHash(), never.stateHash());
}

}  // namespace
}  // namespace zt::sim
