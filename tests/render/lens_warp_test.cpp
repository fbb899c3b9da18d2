// The GL-free camera geometry: the pinhole image covers the lens, the warp lands where the lens
// model says, averaging is exact.
#include "render/lens_warp.hpp"

#include <gtest/gtest.h>

namespace zt::render {
namespace {

TEST(LensWarp, PinholeLensIsRenderedDirectlyAtTheSupersampledSize) {
  const Lens lens(LensDef::stock());
  const PinholeIntrinsics p = pinholeFor(lens, 2.0);
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 400);
  EXPECT_DOUBLE_EQ(p.fx, 2.0 * lens.fx());
  EXPECT_DOUBLE_EQ(p.cx, 320.0);
}

TEST(LensWarp, EveryFisheyePixelReadsInsideThePinholeImage) {
  const Lens lens(LensDef{});
  const PinholeIntrinsics p = pinholeFor(lens, 1.0);
  const WarpTable t = warpTable(lens, 1, p);
  ASSERT_EQ(t.width, 320);
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const Vec3 r = lens.unproject(x + 0.5, y + 0.5);
      const double u = p.fx * r.x() / r.z() + p.cx, v = p.fy * r.y() / r.z() + p.cy;
      EXPECT_GE(u, 1.0);
      EXPECT_LE(u, p.width - 1.0);
      EXPECT_GE(v, 1.0);
      EXPECT_LE(v, p.height - 1.0);
    }
}

TEST(LensWarp, WarpMovesAPinholeDotToWhereTheFisheyeProjectsIt) {
  const Lens lens(LensDef{});
  const PinholeIntrinsics p = pinholeFor(lens, 1.0);
  // A bright dot in the pinhole image in direction d.
  const Vec3 d = Vec3(0.6, -0.3, 1.0).normalized();
  const int du = int(p.fx * d.x() / d.z() + p.cx), dv = int(p.fy * d.y() / d.z() + p.cy);
  std::vector<std::uint32_t> ids(std::size_t(p.width) * p.height, 0);
  ids[std::size_t(dv) * p.width + du] = 7;
  const WarpTable t = warpTable(lens, 1, p);
  const std::vector<std::uint32_t> out = warpNearest(ids, p, t);
  const LensPixel expected = *lens.project(d);
  int hits = 0;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x)
      if (out[std::size_t(y) * t.width + x] == 7) {
        ++hits;
        EXPECT_NEAR(x + 0.5, expected.x, 1.5);
        EXPECT_NEAR(y + 0.5, expected.y, 1.5);
      }
  EXPECT_GE(hits, 1);
}

TEST(LensWarp, AveragingRoundsTheMeanOfEachSquare) {
  ImageRgba8 img = ImageRgba8::filled(4, 2, Rgba8{0, 0, 0, 255});
  img.set(0, 0, Rgba8{255, 10, 1, 255});
  img.set(1, 1, Rgba8{255, 11, 2, 255});
  const ImageRgba8 out = averageDown(img, 2);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_EQ(out.at(0, 0).r, 128);  // 510 / 4 = 127.5 -> 128
  EXPECT_EQ(out.at(0, 0).g, 5);    // 21 / 4 = 5.25
  EXPECT_EQ(out.at(0, 0).b, 1);    // 3 / 4 = 0.75
  EXPECT_EQ(out.at(1, 0).r, 0);
}

TEST(LensWarp, TooWideAFisheyeIsRejected) {
  LensDef d;
  d.h_fov = 2.8;
  EXPECT_THROW(pinholeFor(Lens(d), 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace zt::render
