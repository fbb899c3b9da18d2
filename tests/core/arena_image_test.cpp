#include "core/arena_image.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace zt {
namespace {

constexpr double kW = 1.649, kH = 0.928;  // m, the LG screen's active area
constexpr int kPx = 960, kPy = 540;       // px, the field images' size

TEST(ArenaImage, CornersMapToTheImageCorners) {
  // Arena origin = the image's bottom-left corner: x = 0, y = the image height (below the last
  // row).
  const PixelPos bl = arenaToPixel(0, 0, kW, kH, kPx, kPy);
  EXPECT_DOUBLE_EQ(bl.x, 0.0);
  EXPECT_DOUBLE_EQ(bl.y, kPy);
  const PixelPos tr = arenaToPixel(kW, kH, kW, kH, kPx, kPy);
  EXPECT_DOUBLE_EQ(tr.x, kPx);
  EXPECT_DOUBLE_EQ(tr.y, 0.0);
  // Just inside the bottom-left corner: the bottom-left pixel, column 0 of the LAST row.
  const PixelPos in_bl = arenaToPixel(1e-4, 1e-4, kW, kH, kPx, kPy);
  EXPECT_EQ(static_cast<int>(std::floor(in_bl.x)), 0);
  EXPECT_EQ(static_cast<int>(std::floor(in_bl.y)), kPy - 1);
  // Just inside the top-right corner: the last column of row 0.
  const PixelPos in_tr = arenaToPixel(kW - 1e-4, kH - 1e-4, kW, kH, kPx, kPy);
  EXPECT_EQ(static_cast<int>(std::floor(in_tr.x)), kPx - 1);
  EXPECT_EQ(static_cast<int>(std::floor(in_tr.y)), 0);
  // Top-left arena corner (x = 0, y = H) is pixel row 0.
  EXPECT_DOUBLE_EQ(arenaToPixel(0, kH, kW, kH, kPx, kPy).y, 0.0);
}

TEST(ArenaImage, CentreMapsToTheImageCentreAndEveryPointRoundTrips) {
  const PixelPos c = arenaToPixel(kW / 2, kH / 2, kW, kH, kPx, kPy);
  EXPECT_DOUBLE_EQ(c.x, kPx / 2.0);
  EXPECT_DOUBLE_EQ(c.y, kPy / 2.0);
  for (const auto& [x, y] :
       {std::pair{0.0, 0.0}, {kW, kH}, {kW / 2, kH / 2}, {0.1, 0.8}, {1.6, 0.05}}) {
    const PixelPos p = arenaToPixel(x, y, kW, kH, kPx, kPy);
    const ArenaPos a = pixelToArena(p.x, p.y, kW, kH, kPx, kPy);
    EXPECT_NEAR(a.x, x, 1e-12);
    EXPECT_NEAR(a.y, y, 1e-12);
  }
  // The centre of pixel (0, last row) lies half a pixel inside the arena origin.
  const ArenaPos a = pixelToArena(0.5, kPy - 0.5, kW, kH, kPx, kPy);
  EXPECT_NEAR(a.x, 0.5 * kW / kPx, 1e-12);
  EXPECT_NEAR(a.y, 0.5 * kH / kPy, 1e-12);
}

}  // namespace
}  // namespace zt
