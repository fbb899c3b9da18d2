#include "vision/box_merge.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace zt::vision {
namespace {

void expectBox(const Box& b, int sig, int left, int right, int top, int bottom) {
  EXPECT_EQ(b.signature, sig);
  EXPECT_EQ(b.left, left);
  EXPECT_EQ(b.right, right);
  EXPECT_EQ(b.top, top);
  EXPECT_EQ(b.bottom, bottom);
}

TEST(MergeNearbyBoxes, OnlyTheFacingEdgeOfTheFirstBoxMoves) {
  std::vector<Box> boxes{{1, 10, 30, 10, 30}, {1, 35, 50, 20, 40}};
  EXPECT_EQ(mergeNearbyBoxes(boxes, 7), 1);
  expectBox(boxes[0], 1, 10, 50, 10, 30);  // bottom stays 30, as in the firmware's combine2()
  EXPECT_EQ(boxes[1].signature, 0);
}

TEST(MergeNearbyBoxes, OverlappingBoxesMerge) {
  std::vector<Box> boxes{{1, 10, 30, 10, 30}, {1, 25, 40, 15, 25}};
  EXPECT_EQ(mergeNearbyBoxes(boxes, 7), 1);
  expectBox(boxes[0], 1, 10, 40, 10, 30);
}

TEST(MergeNearbyBoxes, MergeDistanceIsTheDifferenceOfFacingEdges) {
  std::vector<Box> near{{1, 10, 30, 10, 30}, {1, 10, 30, 37, 50}};  // 37 - 30 = 7
  EXPECT_EQ(mergeNearbyBoxes(near, 7), 1);
  expectBox(near[0], 1, 10, 30, 10, 50);
  std::vector<Box> far{{1, 10, 30, 10, 30}, {1, 10, 30, 38, 50}};  // 8
  EXPECT_EQ(mergeNearbyBoxes(far, 7), 0);
}

TEST(MergeNearbyBoxes, NeighbourSpanningBothEndsOfTheOtherAxisIsNotMerged) {
  // The firmware tests only whether B's top or bottom row lies within A's rows.
  std::vector<Box> boxes{{1, 10, 30, 20, 30}, {1, 35, 50, 10, 40}};
  EXPECT_EQ(mergeNearbyBoxes(boxes, 7), 0);
}

TEST(RemoveEnclosedBoxes, RemovesTheInnerBoxWhicheverComesFirst) {
  std::vector<Box> outer_first{{1, 0, 50, 0, 50}, {1, 10, 20, 10, 20}};
  EXPECT_EQ(removeEnclosedBoxes(outer_first), 1);
  EXPECT_EQ(outer_first[0].signature, 1);
  EXPECT_EQ(outer_first[1].signature, 0);
  std::vector<Box> inner_first{{2, 10, 20, 10, 20}, {1, 0, 50, 0, 50}};
  EXPECT_EQ(removeEnclosedBoxes(inner_first), 1);
  EXPECT_EQ(inner_first[0].signature, 0);
  EXPECT_EQ(inner_first[1].signature, 1);
}

TEST(RemoveEnclosedBoxes, OfTwoEqualBoxesTheLaterGoes) {
  std::vector<Box> boxes{{1, 0, 10, 0, 10}, {2, 0, 10, 0, 10}};
  EXPECT_EQ(removeEnclosedBoxes(boxes), 1);
  EXPECT_EQ(boxes[0].signature, 1);
  EXPECT_EQ(boxes[1].signature, 0);
}

TEST(RemoveEnclosedBoxes, PartlyOverlappingBoxesStay) {
  std::vector<Box> boxes{{1, 0, 10, 0, 10}, {1, 5, 15, 5, 15}};
  EXPECT_EQ(removeEnclosedBoxes(boxes), 0);
}

}  // namespace
}  // namespace zt::vision
