#include "render/annotate.hpp"

#include <gtest/gtest.h>

#include "vision/ccc.hpp"

namespace zt::render {
namespace {

TEST(Annotate, SignatureColourHasTheSignaturesChroma) {
  vision::Signature s;
  s.u_min = 0.5f;
  s.u_max = 0.6f;
  s.v_min = -0.05f;
  s.v_max = 0.05f;
  const Rgba8 c = signatureColour(s);
  const vision::Chroma ch = vision::chromaOf(c);
  EXPECT_NEAR(ch.u, 0.55f, 0.01f);
  EXPECT_NEAR(ch.v, 0.0f, 0.01f);
  EXPECT_EQ(c.r, 255);
}

TEST(Annotate, BoxIsDrawnOnTheBlocksInclusiveEdgesAndDetectedBack) {
  ImageRgba8 img = ImageRgba8::filled(40, 30, Rgba8{0, 0, 0, 255});
  vision::Signature s;
  s.id = 3;
  s.u_min = 0.5f;
  s.u_max = 0.7f;
  s.v_min = -0.1f;
  s.v_max = 0.1f;
  const vision::Block b{3, 20, 15, 10, 8};  // columns 15..25, rows 11..19
  drawBlocks(img, {b}, {s});
  const Rgba8 c = signatureColour(s);
  EXPECT_EQ(img.at(15, 11).r, c.r);
  EXPECT_EQ(img.at(25, 19).r, c.r);
  EXPECT_EQ(img.at(20, 15).r, 0);   // inside stays untouched
  EXPECT_EQ(img.at(14, 11).r, 0);   // outside too
  EXPECT_EQ(img.at(16, 5).r, c.r);  // the digit 3's top row, above the box
}

}  // namespace
}  // namespace zt::render
