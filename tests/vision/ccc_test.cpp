#include "vision/ccc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "test_images.hpp"

namespace zt::vision {
namespace {

using test::greenSignature;
using test::greyFrame;
using test::kGreen;
using test::kRed;
using test::paint;
using test::redSignature;

// The block a rectangle covering columns x..x+w-1 and rows y..y+h-1 gives (inclusive edges).
Block blockOf(int sig, int x, int y, int w, int h) {
  return Block{sig, x + (w - 1) / 2, y + (h - 1) / 2, w - 1, h - 1};
}

std::vector<Block> byX(std::vector<Block> blocks) {
  std::sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) { return a.x < b.x; });
  return blocks;
}

TEST(DetectBlocks, SingleRedRectangleGivesOneBlockWithTheExactBox) {
  ImageRgba8 img = greyFrame();
  paint(img, 100, 50, 40, 30, kRed);
  const std::vector<Block> blocks = detectBlocks(img, {redSignature()});
  ASSERT_EQ(blocks.size(), 1u);
  // Columns 100..139, rows 50..79: width 139 - 100 = 39, x = 100 + 39 / 2 = 119; y = 50 + 14.
  EXPECT_EQ(blocks[0], (Block{1, 119, 64, 39, 29}));
}

TEST(DetectBlocks, BlockAtTheImageCornersUsesPixyCoordinates) {
  ImageRgba8 img = greyFrame();
  paint(img, 0, 0, 320, 200, kRed);
  EXPECT_EQ(detectBlocks(img, {redSignature()}), (std::vector<Block>{Block{1, 159, 99, 319, 199}}));
}

TEST(DetectBlocks, TwoSameColourRectanglesFivePixelsApartMergeIntoOneBox) {
  ImageRgba8 img = greyFrame();
  paint(img, 50, 40, 20, 20, kRed);  // columns 50..69
  paint(img, 75, 40, 20, 20, kRed);  // columns 75..94: five empty columns between
  const std::vector<Block> blocks = detectBlocks(img, {redSignature()});
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0], blockOf(1, 50, 40, 45, 20));
}

TEST(DetectBlocks, TwoSameColourRectanglesNinePixelsApartStayTwo) {
  ImageRgba8 img = greyFrame();
  paint(img, 50, 40, 20, 20, kRed);
  paint(img, 79, 40, 20, 20, kRed);  // columns 79..98: nine empty columns between
  EXPECT_EQ(byX(detectBlocks(img, {redSignature()})),
            (std::vector<Block>{blockOf(1, 50, 40, 20, 20), blockOf(1, 79, 40, 20, 20)}));
}

TEST(DetectBlocks, BoxesMergeUpToSevenBetweenFacingEdges) {
  for (const int gap_columns : {6, 7}) {  // facing edges 7 and 8 apart
    ImageRgba8 img = greyFrame();
    paint(img, 50, 40, 20, 20, kRed);
    paint(img, 70 + gap_columns, 40, 20, 20, kRed);
    EXPECT_EQ(detectBlocks(img, {redSignature()}).size(), gap_columns == 6 ? 1u : 2u)
        << gap_columns << " empty columns";
  }
}

TEST(DetectBlocks, VerticallyStackedBoxesMergeAcrossASmallRowGap) {
  ImageRgba8 img = greyFrame();
  paint(img, 50, 20, 20, 20, kRed);  // rows 20..39
  paint(img, 50, 45, 20, 20, kRed);  // rows 45..64, five empty rows between
  EXPECT_EQ(detectBlocks(img, {redSignature()}), (std::vector<Block>{blockOf(1, 50, 20, 20, 45)}));
}

// An L (columns 100..149, rows 50..99) whose box holds a separate square. The square's runs
// never overlap the L's runs on the row above, so it stays its own blob until box removal.
void paintLWithSquare(ImageRgba8& img, Rgba8 square) {
  paint(img, 100, 50, 5, 50, kRed);
  paint(img, 100, 95, 50, 5, kRed);
  paint(img, 120, 60, 15, 15, square);
}

TEST(DetectBlocks, BoxFullyInsideAnotherOfTheSameSignatureIsRemoved) {
  ImageRgba8 img = greyFrame();
  paintLWithSquare(img, kRed);
  EXPECT_EQ(detectBlocks(img, {redSignature()}), (std::vector<Block>{blockOf(1, 100, 50, 50, 50)}));
  // Alone, the square is detected: it was removed for lying inside the L's box.
  paint(img, 100, 50, 5, 50, test::kGrey);
  paint(img, 100, 95, 50, 5, test::kGrey);
  EXPECT_EQ(detectBlocks(img, {redSignature()}), (std::vector<Block>{blockOf(1, 120, 60, 15, 15)}));
}

TEST(DetectBlocks, BoxInsideABoxOfAnotherSignatureIsRemovedToo) {
  // The firmware's combine() does not compare signatures.
  ImageRgba8 img = greyFrame();
  paintLWithSquare(img, kGreen);
  EXPECT_EQ(detectBlocks(img, {redSignature(), greenSignature()}),
            (std::vector<Block>{blockOf(1, 100, 50, 50, 50)}));
}

TEST(DetectBlocks, BlobUnderTheMinimumAreaIsDropped) {
  ImageRgba8 img = greyFrame();
  paint(img, 20, 20, 4, 4, kRed);   // 16 px < 20
  paint(img, 200, 20, 5, 4, kRed);  // 20 px: kept
  EXPECT_EQ(detectBlocks(img, {redSignature()}), (std::vector<Block>{blockOf(1, 200, 20, 5, 4)}));
}

TEST(DetectBlocks, OneLineTallBlobIsDropped) {
  for (const int rows : {1, 2, 3}) {  // bottom - top = rows - 1; the firmware drops <= 1
    ImageRgba8 img = greyFrame();
    paint(img, 50, 100, 60, rows, kRed);
    EXPECT_EQ(detectBlocks(img, {redSignature()}).size(), rows == 3 ? 1u : 0u) << rows << " rows";
    CccParams keep;
    keep.drop_one_line_blobs = false;
    EXPECT_EQ(detectBlocks(img, {redSignature()}, keep).size(), 1u) << rows << " rows";
  }
}

TEST(DetectBlocks, BlocksOrderBySignatureThenArea) {
  ImageRgba8 img = greyFrame();
  paint(img, 10, 10, 60, 60, kGreen);  // signature 2, the largest
  paint(img, 100, 10, 10, 10, kRed);   // signature 1, small
  paint(img, 200, 10, 30, 30, kRed);   // signature 1, large
  paint(img, 100, 120, 20, 20, kGreen);
  EXPECT_EQ(detectBlocks(img, {greenSignature(), redSignature()}),
            (std::vector<Block>{blockOf(1, 200, 10, 30, 30), blockOf(1, 100, 10, 10, 10),
                                blockOf(2, 10, 10, 60, 60), blockOf(2, 100, 120, 20, 20)}));
}

TEST(DetectBlocks, DarkPixelsBelowMinBrightnessAreIgnoredEvenWithTheRightChroma) {
  // Both patches have the red signature's chroma (u ~ 0.56, v = 0); only their brightness differs.
  ImageRgba8 img = greyFrame();
  paint(img, 20, 20, 30, 30, Rgba8{53, 11, 11, 255});   // R+G+B = 75 < 76 = trunc(765 * 0.1)
  paint(img, 200, 20, 30, 30, Rgba8{54, 11, 11, 255});  // R+G+B = 76: bright enough
  EXPECT_EQ(detectBlocks(img, {redSignature()}), (std::vector<Block>{blockOf(1, 200, 20, 30, 30)}));
}

TEST(DetectBlocks, RunsBridgeUpToFourMissingPixels) {
  // Three rows of dots: every 5th column joins one run per row (area 3 x 31 = 93 >= 20); every
  // 6th column leaves one-pixel runs stacked into columns of area 3, all below the minimum area.
  for (const int step : {5, 6}) {
    ImageRgba8 img = greyFrame();
    for (int x = 100; x <= 130; x += step) paint(img, x, 50, 1, 3, kRed);
    const std::vector<Block> blocks = detectBlocks(img, {redSignature()});
    if (step == 5) {
      EXPECT_EQ(blocks, (std::vector<Block>{blockOf(1, 100, 50, 31, 3)}));
    } else {
      EXPECT_TRUE(blocks.empty()) << blocks.size() << " blocks";
    }
  }
}

TEST(DetectBlocks, AnotherSignaturesPixelEndsARunButAMissedPixelDoesNot) {
  // A 9 x 3 red bar whose middle column is green (or, for the red-only list, a miss).
  ImageRgba8 img = greyFrame();
  paint(img, 100, 50, 9, 3, kRed);
  paint(img, 104, 50, 1, 3, kGreen);
  CccParams params;
  params.min_block_area = 13;  // the whole bar (9 x 3 = 27 px) passes, a half (4 x 3) does not
  EXPECT_TRUE(detectBlocks(img, {redSignature(), greenSignature()}, params).empty());
  EXPECT_EQ(detectBlocks(img, {redSignature()}, params),
            (std::vector<Block>{blockOf(1, 100, 50, 9, 3)}));
}

TEST(DetectBlocks, LowerSignatureIdWinsAPixelInsideTwoBoxes) {
  ImageRgba8 img = greyFrame();
  paint(img, 50, 50, 20, 20, kRed);
  Signature wide_red = redSignature(5);
  wide_red.u_min = 0.3f;
  wide_red.u_max = 0.9f;
  wide_red.range = 1.0f;  // wider still would take the grey background in too
  EXPECT_EQ(detectBlocks(img, {wide_red, redSignature(3)}),
            (std::vector<Block>{blockOf(3, 50, 50, 20, 20)}));
}

TEST(DetectBlocks, PerSignatureAndTotalLimitsCapTheBlocks) {
  ImageRgba8 img = greyFrame();
  for (int i = 0; i < 25; ++i) paint(img, 5 + 60 * (i % 5), 5 + 40 * (i / 5), 8, 8, kRed);
  paint(img, 5, 190, 60, 8, kGreen);  // rows 190..197
  const std::vector<Signature> sigs{redSignature(), greenSignature()};
  const std::vector<Block> all = detectBlocks(img, sigs);
  ASSERT_EQ(all.size(), 21u);  // 20 red (MAX_BLOBS_PER_MODEL) + 1 green
  EXPECT_EQ(std::count_if(all.begin(), all.end(), [](const Block& b) { return b.signature == 1; }),
            20);
  CccParams few;
  few.max_blocks = 3;
  const std::vector<Block> capped = detectBlocks(img, sigs, few);
  ASSERT_EQ(capped.size(), 3u);  // all red: signature 1 fills the total cap first
  for (const Block& b : capped) EXPECT_EQ(b.signature, 1);
  few.max_blocks = 1000;  // clamped to MAX_BLOBS = 100
  few.max_blocks_per_signature = 1000;
  EXPECT_EQ(detectBlocks(img, sigs, few).size(), 26u);
}

TEST(DetectBlocks, RejectsBadSignatureIdsAndBrokenImages) {
  const ImageRgba8 img = greyFrame(32, 20);
  EXPECT_THROW(detectBlocks(img, {redSignature(0)}), std::invalid_argument);
  EXPECT_THROW(detectBlocks(img, {redSignature(8)}), std::invalid_argument);
  EXPECT_THROW(detectBlocks(img, {redSignature(1), greenSignature(1)}), std::invalid_argument);
  ImageRgba8 broken = img;
  broken.rgba.pop_back();
  EXPECT_THROW(detectBlocks(broken, {redSignature()}), std::invalid_argument);
}

TEST(DetectBlocks, EmptyImageOrNoSignaturesGiveNoBlocks) {
  EXPECT_TRUE(detectBlocks(ImageRgba8{}, {redSignature()}).empty());
  ImageRgba8 img = greyFrame();
  paint(img, 10, 10, 30, 30, kRed);
  EXPECT_TRUE(detectBlocks(img, {}).empty());
}

}  // namespace
}  // namespace zt::vision

namespace zt::vision {
namespace {

// The hits a signature set gives each pixel, as the geometric Pixy hands them over.
SignatureHits hitsOf(const ImageRgba8& img, int red_id, int green_id) {
  SignatureHits h{img.width, img.height, std::vector<std::uint8_t>(img.rgba.size() / 4, 0)};
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const Rgba8 p = img.at(x, y);
      const std::size_t i = static_cast<std::size_t>(y * img.width + x);
      if (p.r == test::kRed.r && p.g == test::kRed.g) h.sig[i] = static_cast<std::uint8_t>(red_id);
      if (p.r == test::kGreen.r && p.g == test::kGreen.g)
        h.sig[i] = static_cast<std::uint8_t>(green_id);
    }
  }
  return h;
}

TEST(DetectBlocksInHits, GivesTheSameBlocksAsTheImagePathForTheSameHits) {
  ImageRgba8 img = test::greyFrame();
  test::paint(img, 0, 10, 12, 9, test::kRed);    // touches the left edge
  test::paint(img, 50, 40, 20, 20, test::kRed);  // merges with the next (5 px apart)
  test::paint(img, 75, 40, 20, 20, test::kRed);
  test::paint(img, 300, 150, 20, 50, test::kRed);  // bottom-right corner
  test::paint(img, 150, 90, 30, 12, test::kGreen);
  test::paint(img, 157, 95, 3, 3, test::kGrey);   // a hole bridged by the run gap
  test::paint(img, 200, 20, 3, 3, test::kGreen);  // below the minimum area
  const auto from_image = detectBlocks(img, {test::redSignature(1), test::greenSignature(2)});
  ASSERT_EQ(from_image.size(), 4u);
  EXPECT_EQ(detectBlocksInHits(hitsOf(img, 1, 2)), from_image);
}

TEST(DetectBlocksInHits, ScansOnlyTheRowsTheProducerSaysHoldHits) {
  ImageRgba8 img = test::greyFrame();
  test::paint(img, 50, 40, 20, 20, test::kRed);    // rows 40-59
  test::paint(img, 200, 120, 30, 12, test::kRed);  // rows 120-131
  SignatureHits hits = hitsOf(img, 1, 2);
  const auto every_row = detectBlocksInHits(hits);
  ASSERT_EQ(every_row.size(), 2u);
  hits.first_row = 40;
  hits.last_row = 131;
  EXPECT_EQ(detectBlocksInHits(hits), every_row);
  hits.last_row = 100;  // a producer that claims less than it drew loses the rest
  const auto upper = detectBlocksInHits(hits);
  ASSERT_EQ(upper.size(), 1u);
  EXPECT_LT(upper[0].y, 100);
}

TEST(DetectBlocksInHits, ScansOnlyTheColumnsEachRowSpanNames) {
  ImageRgba8 img = test::greyFrame();
  test::paint(img, 50, 40, 20, 20, test::kRed);   // columns 50-69
  test::paint(img, 200, 40, 30, 12, test::kRed);  // columns 200-229, same rows
  SignatureHits hits = hitsOf(img, 1, 2);
  const auto every_column = detectBlocksInHits(hits);
  ASSERT_EQ(every_column.size(), 2u);
  hits.row_spans.assign(static_cast<std::size_t>(hits.height), SignatureHits::Span{50, 230});
  EXPECT_EQ(detectBlocksInHits(hits), every_column);
  hits.row_spans.assign(static_cast<std::size_t>(hits.height), SignatureHits::Span{40, 120});
  const auto left = detectBlocksInHits(hits);  // the right box lies outside every span
  ASSERT_EQ(left.size(), 1u);
  EXPECT_LT(left[0].x, 120);
  hits.row_spans.resize(3);
  EXPECT_THROW(detectBlocksInHits(hits), std::invalid_argument);
}

TEST(DetectBlocksInHits, RejectsABufferOfTheWrongSizeOrSignature) {
  EXPECT_THROW(detectBlocksInHits(SignatureHits{4, 4, std::vector<std::uint8_t>(15, 0)}),
               std::invalid_argument);
  SignatureHits bad{4, 4, std::vector<std::uint8_t>(16, 0)};
  bad.sig[5] = 8;
  EXPECT_THROW(detectBlocksInHits(bad), std::invalid_argument);
}

}  // namespace
}  // namespace zt::vision

namespace zt::vision {
namespace {

// The integer chroma test against the firmware's float one, for every one of the 2^24 colours,
// with the shipped signatures, narrow and wide ranges and a box that straddles zero.
TEST(ClassifyPixels, GivesTheFloatChromaTestsAnswerForEveryColour) {
  ImageRgba8 img;
  img.width = 4096;
  img.height = 4096;
  img.rgba.resize(std::size_t{4096} * 4096 * 4);
  for (std::size_t i = 0; i < std::size_t{1} << 24; ++i) {
    img.rgba[4 * i] = static_cast<std::uint8_t>(i >> 16);
    img.rgba[4 * i + 1] = static_cast<std::uint8_t>(i >> 8);
    img.rgba[4 * i + 2] = static_cast<std::uint8_t>(i);
    img.rgba[4 * i + 3] = 255;
  }
  std::vector<Signature> sigs = {
      {1, 0.446601927f, 0.471698105f, -0.00952380989f, 0.00956937764f, 3.0f},
      {2, -0.357512951f, -0.329787225f, -0.357575744f, -0.330097079f, 3.0f},
      {4, -0.05f, 0.1f, 0.2f, 0.2000001f, 11.0f},
      {7, 0.1f, 0.3f, -0.3f, -0.1f, 0.5f}};
  const SignatureHits hits = classifyPixels(img, sigs, 0.1f);
  const int min_c = brightnessThreshold(0.1f);
  std::size_t mismatches = 0, hit_count = 0;
  for (std::size_t i = 0; i < hits.sig.size(); ++i) {
    const Rgba8 p{img.rgba[4 * i], img.rgba[4 * i + 1], img.rgba[4 * i + 2], 255};
    int expected = 0;
    if (brightnessOf(p) >= min_c) {
      const Chroma c = chromaOf(p);
      for (const Signature& s : sigs)  // in id order: the lowest id wins
        if (runtimeBox(s).containsStrictly(c)) {
          expected = s.id;
          break;
        }
    }
    mismatches += hits.sig[i] != expected;
    hit_count += expected != 0;
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(hit_count, 100000u);  // every signature's box holds many colours
}

}  // namespace
}  // namespace zt::vision
