#include "vision/blob_assembler.hpp"

#include <gtest/gtest.h>

namespace zt::vision {
namespace {

std::vector<AssembledBlob> assemble(const std::vector<vision::Run>& runs) {
  BlobAssembler a;
  for (const vision::Run& r : runs) a.add(r);
  return a.finish();
}

void expectBlob(const AssembledBlob& b, int left, int top, int right, int bottom, int area) {
  EXPECT_EQ(b.left, left);
  EXPECT_EQ(b.top, top);
  EXPECT_EQ(b.right, right);
  EXPECT_EQ(b.bottom, bottom);
  EXPECT_EQ(b.area, area);
}

TEST(BlobAssembler, OverlappingRunsOnConsecutiveRowsFormOneBlobWithInclusiveBox) {
  const auto blobs = assemble({{0, 10, 19}, {1, 15, 24}, {2, 24, 30}});
  ASSERT_EQ(blobs.size(), 1u);
  expectBlob(blobs[0], 10, 0, 30, 2, 10 + 10 + 7);
}

TEST(BlobAssembler, DiagonalNeighboursAndRowGapsStaySeparate) {
  // Row 1's run starts right after row 0's ends: no shared column, so no connection.
  EXPECT_EQ(assemble({{0, 10, 19}, {1, 20, 29}}).size(), 2u);
  // A row without runs in between ends the first blob.
  EXPECT_EQ(assemble({{0, 10, 19}, {1, 10, 19}, {2, 10, 19}, {4, 10, 19}}).size(), 2u);
}

TEST(BlobAssembler, BridgingRunMergesTwoBlobs) {
  // Two bars, then a run under both (a U): one blob holding all the area.
  std::vector<vision::Run> runs;
  for (int row = 0; row < 5; ++row) {
    runs.push_back({row, 0, 4});
    runs.push_back({row, 20, 24});
  }
  runs.push_back({5, 0, 24});
  const auto blobs = assemble(runs);
  ASSERT_EQ(blobs.size(), 1u);
  expectBlob(blobs[0], 0, 0, 24, 5, 50 + 25);
}

TEST(BlobAssembler, RunUnderTheGapOfAUJoinsItBecauseTheSurfaceIsTheRowHull) {
  // Rows 0-1: a bar; rows 2-3: its two legs; row 4: a run under the gap between the legs only.
  // The firmware's attachment surface spans the legs' hull, so the run joins the U.
  const auto blobs = assemble(
      {{0, 0, 30}, {1, 0, 30}, {2, 0, 4}, {2, 26, 30}, {3, 0, 4}, {3, 26, 30}, {4, 12, 18}});
  ASSERT_EQ(blobs.size(), 1u);
  expectBlob(blobs[0], 0, 0, 30, 4, 31 * 2 + 10 * 2 + 7);
}

TEST(BlobAssembler, BlobsComeOutByDescendingArea) {
  const auto blobs = assemble(
      {{0, 0, 2}, {0, 10, 30}, {0, 40, 45}, {1, 0, 2}, {1, 10, 30}, {1, 40, 45}, {2, 100, 101}});
  ASSERT_EQ(blobs.size(), 4u);
  EXPECT_EQ(blobs[0].area, 42);
  EXPECT_EQ(blobs[1].area, 12);
  EXPECT_EQ(blobs[2].area, 6);
  EXPECT_EQ(blobs[3].area, 2);
}

TEST(BlobAssembler, ShortBlobFinishedMidFrameIsDroppedButOneOpenAtTheEndIsKept) {
  // Rows 0-1: a two-row blob, finished when row 3's run arrives; dropped there (bottom - top = 1).
  // Rows 3-4: another two-row blob, still open at the end of the frame: kept, as EndFrame() keeps
  // it (detectBlocks() drops it later with the same height rule).
  const auto blobs = assemble({{0, 0, 9}, {1, 0, 9}, {3, 0, 9}, {4, 0, 9}});
  ASSERT_EQ(blobs.size(), 1u);
  expectBlob(blobs[0], 0, 3, 9, 4, 20);
  BlobAssembler keep(false);
  for (const vision::Run& r : std::vector<vision::Run>{{0, 0, 9}, {1, 0, 9}, {3, 0, 9}, {4, 0, 9}})
    keep.add(r);
  EXPECT_EQ(keep.finish().size(), 2u);
}

TEST(BlobAssembler, EqualAreasFollowTheFirmwaresListOrder) {
  // Three equal blobs open at the end of the frame. EndFrame() prepends them left to right, so the
  // firmware's list is right to left; its merge sort keeps that order for this case.
  const auto blobs =
      assemble({{0, 0, 4}, {0, 20, 24}, {0, 40, 44}, {1, 0, 4}, {1, 20, 24}, {1, 40, 44}});
  ASSERT_EQ(blobs.size(), 3u);
  EXPECT_EQ(blobs[0].left, 40);
  EXPECT_EQ(blobs[1].left, 20);
  EXPECT_EQ(blobs[2].left, 0);
}

TEST(BlobAssembler, FinishLeavesTheAssemblerEmptyForTheNextFrame) {
  BlobAssembler a;
  a.add({0, 0, 9});
  a.add({1, 0, 9});
  EXPECT_EQ(a.finish().size(), 1u);
  EXPECT_TRUE(a.finish().empty());
  a.add({0, 0, 9});
  EXPECT_EQ(a.finish().size(), 1u);
}

}  // namespace
}  // namespace zt::vision
