#include "vision/view_flags.hpp"

#include <gtest/gtest.h>

#include "test_images.hpp"

namespace zt::vision {
namespace {

constexpr int kPuck = 1;
constexpr int kRobot = 2;

Block robot(int x, int width) {
  return Block{kRobot, x, 100, width, 10};
}
Block puck(int x, int width) {
  return Block{kPuck, x, 100, width, 10};
}

TEST(SideFlags, BlockLeftOfTheCentreLineIsLeftOnly) {
  EXPECT_EQ(sideFlags({robot(60, 40)}, kPuck, kRobot), (ViewFlags{false, true, false}));
  EXPECT_EQ(sideFlags({puck(60, 40)}, kPuck, kRobot), (ViewFlags{true, false, false}));
}

TEST(SideFlags, BlockRightOfTheCentreLineIsRightOnly) {
  EXPECT_EQ(sideFlags({robot(260, 40)}, kPuck, kRobot), (ViewFlags{false, false, true}));
  EXPECT_EQ(sideFlags({puck(260, 40)}, kPuck, kRobot), (ViewFlags{}));
}

TEST(SideFlags, BlockStraddlingTheCentreLineIsBoth) {
  EXPECT_EQ(sideFlags({robot(160, 40)}, kPuck, kRobot), (ViewFlags{false, true, true}));
  // Width 1 at x = 160: edges 159.5 and 160.5.
  EXPECT_EQ(sideFlags({robot(160, 1)}, kPuck, kRobot), (ViewFlags{false, true, true}));
}

TEST(SideFlags, EdgeExactlyOnTheCentreLineDoesNotCount) {
  // x - w/2 == 160: not left; x + w/2 == 160: not right (strict inequalities of paper §II).
  EXPECT_EQ(sideFlags({robot(170, 20)}, kPuck, kRobot), (ViewFlags{false, false, true}));
  EXPECT_EQ(sideFlags({robot(150, 20)}, kPuck, kRobot), (ViewFlags{false, true, false}));
  EXPECT_EQ(sideFlags({puck(170, 20)}, kPuck, kRobot), (ViewFlags{}));
  // Half-pixel edges: x = 170, w = 21 gives x - w/2 = 159.5 < 160, so left after all.
  EXPECT_EQ(sideFlags({robot(170, 21)}, kPuck, kRobot), (ViewFlags{false, true, true}));
  // A zero-width block exactly on the line is neither.
  EXPECT_EQ(sideFlags({robot(160, 0)}, kPuck, kRobot), (ViewFlags{}));
}

TEST(SideFlags, FlagsAreAnyOverBlocksAndOtherSignaturesAreIgnored) {
  const std::vector<Block> blocks{puck(300, 10), robot(20, 10), robot(300, 10),
                                  Block{5, 20, 50, 30, 5}};
  EXPECT_EQ(sideFlags(blocks, kPuck, kRobot), (ViewFlags{false, true, true}));
  EXPECT_EQ(sideFlags({}, kPuck, kRobot), (ViewFlags{}));
}

TEST(SideFlags, ImageWidthSetsTheCentreLine) {
  EXPECT_EQ(sideFlags({robot(60, 40)}, kPuck, kRobot, 80), (ViewFlags{false, false, true}));
  EXPECT_TRUE(isLeft(robot(60, 40), 320));
  EXPECT_FALSE(isRight(robot(60, 40), 320));
}

}  // namespace
}  // namespace zt::vision
