// The health check's escape (sim/world.hpp puckEscaped): judged against the walls' inner face.
#include <gtest/gtest.h>

#include "sim/world.hpp"

namespace zt::sim {
namespace {

// A 4x4 plate on its edge against the east wall: its origin 16 mm up, 10.5 mm past the lit area.
TEST(Escape, APuckOnEdgeAgainstWallsMovedOutwardsHasNotEscaped) {
  desc::ArenaDef arena;  // 1.649 x 0.928 m
  const Vec3 on_edge{arena.width + 0.0105, 0.7, 0.016};
  EXPECT_TRUE(puckEscaped(on_edge, arena));  // walls on the lit edge: it is 10.5 mm through them
  arena.wall_offset = 0.01;
  EXPECT_FALSE(puckEscaped(on_edge, arena));  // walls 10 mm out: it leans on their inner face
  EXPECT_TRUE(puckEscaped({arena.width + 0.021, 0.7, 0.016}, arena));
  EXPECT_TRUE(puckEscaped({-0.021, 0.4, 0.005}, arena));
  EXPECT_TRUE(puckEscaped({0.8, 0.4, -0.006}, arena));  // under the screen
  EXPECT_FALSE(puckEscaped({0.8, 0.4, 0.005}, arena));
}

}  // namespace
}  // namespace zt::sim
