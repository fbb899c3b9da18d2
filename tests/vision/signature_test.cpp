#include "vision/signature.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "core/rng.hpp"
#include "test_images.hpp"
#include "vision/ccc.hpp"

namespace zt::vision {
namespace {

using test::greyFrame;
using test::paint;

std::uint8_t noisy(Rng& rng, int mean, int spread) {
  return static_cast<std::uint8_t>(mean + static_cast<int>(rng.uniform(-spread, spread + 1)));
}

// A red patch (R 200 +- 20, G and B 40 +- 15, independent per pixel) over columns x..x+w-1.
void paintNoisyRed(ImageRgba8& img, int x, int y, int w, int h, Rng& rng) {
  for (int row = y; row < y + h; ++row) {
    for (int col = x; col < x + w; ++col) {
      img.set(col, row, Rgba8{noisy(rng, 200, 20), noisy(rng, 40, 15), noisy(rng, 40, 15), 255});
    }
  }
}

TEST(Signature, RuntimeBoxMovesEachBoundAwayFromTheCentreByRange) {
  const ChromaBox box = runtimeBox(Signature{1, 0.4f, 0.6f, -0.1f, 0.3f, 3.0f});
  EXPECT_FLOAT_EQ(box.u_min, 0.2f);
  EXPECT_FLOAT_EQ(box.u_max, 0.8f);
  EXPECT_FLOAT_EQ(box.v_min, -0.5f);
  EXPECT_FLOAT_EQ(box.v_max, 0.7f);
  EXPECT_FALSE(box.containsStrictly(Chroma{0.2f, 0.0f}));  // on the bound: outside
  EXPECT_TRUE(box.containsStrictly(Chroma{0.21f, 0.0f}));
}

TEST(Signature, BrightnessThresholdsTruncateLikeTheFirmware) {
  EXPECT_EQ(brightnessThreshold(0.1f), 76);   // 765 * 0.1 = 76.5
  EXPECT_EQ(brightnessThreshold(0.05f), 38);  // CL_MIN_Y
  EXPECT_EQ(brightnessThreshold(0.0f), 1);
}

TEST(TeachSignature, BoundsAreTheOrderStatisticsTheBinarySearchLandsOn) {
  // Ten pixels with v = 0 and u rising with i: G = B = g, R = g + 10 i, R + G + B ~ 300.
  ImageRgba8 img = ImageRgba8::filled(10, 1, Rgba8{});
  for (int i = 0; i < 10; ++i) {
    const int g = (300 - 10 * i) / 3;
    img.set(i, 0,
            Rgba8{static_cast<std::uint8_t>(g + 10 * i), static_cast<std::uint8_t>(g),
                  static_cast<std::uint8_t>(g), 255});
  }
  const Signature sig = teachSignature(img, Rect{0, 0, 10, 1}, 4);
  // n = 10, k = 2: the 2nd smallest and 2nd largest u; 8 of 10 pixels lie on the inner side.
  EXPECT_EQ(sig.id, 4);
  EXPECT_FLOAT_EQ(sig.u_min, chromaOf(img.at(1, 0)).u);
  EXPECT_FLOAT_EQ(sig.u_max, chromaOf(img.at(8, 0)).u);
  EXPECT_FLOAT_EQ(sig.v_min, 0.0f);
  EXPECT_FLOAT_EQ(sig.v_max, 0.0f);
  EXPECT_FLOAT_EQ(sig.range, 3.0f);
}

TEST(TeachSignature, NoisyRedPatchSignatureDetectsThatPatchAndNotAGreenOne) {
  Rng rng(deriveSeed(7, 0, kNoRobot, "vision.teach"));
  ImageRgba8 img = greyFrame();
  paintNoisyRed(img, 40, 60, 50, 40, rng);  // columns 40..89, rows 60..99
  paint(img, 200, 60, 50, 40, test::kGreen);
  const Signature sig = teachSignature(img, Rect{50, 70, 30, 20}, 1);  // inside the patch
  EXPECT_LT(sig.u_min, sig.u_max);
  const std::vector<Block> blocks = detectBlocks(img, {sig});
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0], (Block{1, 40 + 49 / 2, 60 + 39 / 2, 49, 39}));
}

TEST(TeachSignature, PixelsBelowFivePercentBrightnessAreIgnored) {
  Rng rng(deriveSeed(7, 1, kNoRobot, "vision.teach"));
  ImageRgba8 img = greyFrame();
  paintNoisyRed(img, 40, 60, 50, 40, rng);
  const Signature bright_part = teachSignature(img, Rect{40, 73, 50, 27}, 1);
  // The top third of the patch turns near-black green: R+G+B = 37 < 38 = trunc(765 * 0.05).
  paint(img, 40, 60, 50, 13, Rgba8{1, 35, 1, 255});
  const Signature whole = teachSignature(img, Rect{40, 60, 50, 40}, 1);
  EXPECT_EQ(whole.u_min, bright_part.u_min);
  EXPECT_EQ(whole.u_max, bright_part.u_max);
  EXPECT_EQ(whole.v_min, bright_part.v_min);
  EXPECT_EQ(whole.v_max, bright_part.v_max);
  // One step brighter (38) they count, and drag the lower u bound far down.
  paint(img, 40, 60, 50, 13, Rgba8{1, 36, 1, 255});
  EXPECT_LT(teachSignature(img, Rect{40, 60, 50, 40}, 1).u_min, 0.0f);
}

TEST(TeachSignature, RegionIsClippedAndMustHoldABrightPixel) {
  ImageRgba8 img = greyFrame(20, 10);
  paint(img, 10, 0, 10, 10, test::kRed);
  const Signature sig = teachSignature(img, Rect{10, -5, 100, 100}, 2);
  EXPECT_FLOAT_EQ(sig.u_min, chromaOf(test::kRed).u);
  EXPECT_FLOAT_EQ(sig.u_max, chromaOf(test::kRed).u);
  EXPECT_THROW(teachSignature(img, Rect{30, 0, 5, 5}, 1), std::invalid_argument);
  EXPECT_THROW(
      teachSignature(ImageRgba8::filled(4, 4, Rgba8{10, 10, 10, 255}), Rect{0, 0, 4, 4}, 1),
      std::invalid_argument);
  EXPECT_THROW(teachSignature(img, Rect{10, 0, 10, 10}, 8), std::invalid_argument);
}

TEST(Signature, RangeWidensDetectionOfADesaturatedPatch) {
  // Taught box u 0.56..0.60 (centre 0.58). The desaturated patch has u = 155 / 290 = 0.534:
  // outside at range 1, inside at range 3 (0.52..0.64).
  ImageRgba8 img = greyFrame();
  paint(img, 100, 100, 30, 30, Rgba8{200, 45, 45, 255});
  Signature sig{1, 0.56f, 0.60f, -0.02f, 0.02f, 1.0f};
  EXPECT_TRUE(detectBlocks(img, {sig}).empty());
  sig.range = 3.0f;
  EXPECT_EQ(detectBlocks(img, {sig}).size(), 1u);
}

}  // namespace
}  // namespace zt::vision
