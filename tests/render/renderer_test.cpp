// The OSMesa renderer against exact ground truth: label images, orientation of the TV image,
// determinism, and a tiny golden image.
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <thread>

#include "description/image_file.hpp"
#include "scene.hpp"

namespace zt::render {
namespace {

using test::centreRobot;
using test::lineWorld;
using test::planar;

// Label ids seen in the left and right halves of an image.
struct Halves {
  std::set<std::uint32_t> left, right;
};
Halves halvesOf(const LabelImage& l) {
  Halves h;
  for (int y = 0; y < l.height; ++y)
    for (int x = 0; x < l.width; ++x) (x < l.width / 2 ? h.left : h.right).insert(l.at(x, y));
  return h;
}

SceneState robotAndPuck(double ahead, double left) {
  SceneState s;
  s.robots = {centreRobot()};
  s.pucks = {centreRobot() * planar(ahead, left)};
  return s;
}

LabelImage cameraLabels(Renderer& r, const SceneState& s, const LensDef& lens = {}) {
  LabelImage labels;
  r.renderCamera(s, pixyCameraPose(lineWorld().robots.body, s.robots[0]), lens, &labels);
  return labels;
}

TEST(Renderer, PuckAheadLeftAppearsOnlyInTheLeftHalfOfTheLabelImage) {
  Renderer r(lineWorld());
  for (const LensDef& lens : {LensDef{}, LensDef::stock()}) {
    const Halves h = halvesOf(cameraLabels(r, robotAndPuck(0.20, 0.06), lens));
    EXPECT_TRUE(h.left.count(kLabelPuck));
    EXPECT_FALSE(h.right.count(kLabelPuck));
  }
}

TEST(Renderer, PuckAheadRightAppearsOnlyInTheRightHalfOfTheLabelImage) {
  Renderer r(lineWorld());
  for (const LensDef& lens : {LensDef{}, LensDef::stock()}) {
    const Halves h = halvesOf(cameraLabels(r, robotAndPuck(0.20, -0.06), lens));
    EXPECT_TRUE(h.right.count(kLabelPuck));
    EXPECT_FALSE(h.left.count(kLabelPuck));
  }
}

TEST(Renderer, OtherRobotShowsItsMarkerIdsAndOwnBodyIsInTheLowerImage) {
  Renderer r(lineWorld());
  SceneState s;
  s.robots = {centreRobot(), centreRobot() * planar(0.30, 0.0, M_PI)};
  const LabelImage l = cameraLabels(r, s);
  int marker = 0, own_lower = 0, own_upper = 0, acrylic_seen_through = 0;
  for (int y = 0; y < l.height; ++y)
    for (int x = 0; x < l.width; ++x) {
      const std::uint32_t id = l.at(x, y);
      marker += id == kLabelMarker + 1;
      if (id == kLabelRobot + 0) (y >= l.height / 2 ? own_lower : own_upper) += 1;
      acrylic_seen_through += id == kLabelMarker + 0;
    }
  EXPECT_GT(marker, 200);   // the collar is ~40 px wide at 30 cm
  EXPECT_GT(own_lower, 0);  // the real camera sees its own skirt/plate
  EXPECT_EQ(own_upper, 0);
  (void)acrylic_seen_through;
  // Left out on request (tests only), the own body is gone.
  LabelImage skipped;
  r.renderCamera(s, pixyCameraPose(lineWorld().robots.body, s.robots[0]), LensDef{}, &skipped, 0);
  for (std::uint32_t id : skipped.ids) EXPECT_NE(id, kLabelRobot + 0);
}

TEST(Renderer, SameStateGivesIdenticalBytesTwiceAcrossRenderersAndThreads) {
  SceneState s = robotAndPuck(0.15, 0.02);
  s.robots.push_back(centreRobot() * planar(0.3, -0.1, 2.0));
  const Iso3 cam = pixyCameraPose(lineWorld().robots.body, s.robots[0]);
  Renderer a(lineWorld());
  Renderer b(lineWorld());
  LabelImage la1, la2, lb;
  const ImageRgba8 a1 = a.renderCamera(s, cam, LensDef{}, &la1);
  const ImageRgba8 a2 = a.renderCamera(s, cam, LensDef{}, &la2);
  const ImageRgba8 b1 = b.renderCamera(s, cam, LensDef{}, &lb);
  EXPECT_EQ(a1.rgba, a2.rgba);
  EXPECT_EQ(a1.rgba, b1.rgba);
  EXPECT_EQ(la1.ids, la2.ids);
  EXPECT_EQ(la1.ids, lb.ids);
  EXPECT_EQ(a.renderOverhead(s, 100).rgba, b.renderOverhead(s, 100).rgba);
  ImageRgba8 t1, t2;
  std::thread th1([&] { t1 = Renderer(lineWorld()).renderCamera(s, cam, LensDef{}); });
  std::thread th2([&] { t2 = Renderer(lineWorld()).renderCamera(s, cam, LensDef{}); });
  th1.join();
  th2.join();
  EXPECT_EQ(t1.rgba, a1.rgba);
  EXPECT_EQ(t2.rgba, a1.rgba);
}

// A field image: black left half, white right half, one white square in the top-left quarter.
ImageRgba8 leftDarkField() {
  ImageRgba8 f = ImageRgba8::filled(64, 36, Rgba8{255, 255, 255, 255});
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width / 2; ++x) f.set(x, y, Rgba8{0, 0, 0, 255});
  for (int y = 4; y < 10; ++y)
    for (int x = 8; x < 16; ++x) f.set(x, y, Rgba8{255, 255, 255, 255});
  return f;
}

double meanGrey(const ImageRgba8& img, double x0, double x1, double y0, double y1) {
  double sum = 0;
  int n = 0;
  for (int y = int(y0 * img.height); y < int(y1 * img.height); ++y)
    for (int x = int(x0 * img.width); x < int(x1 * img.width); ++x) {
      const Rgba8 p = img.at(x, y);
      sum += (p.r + p.g + p.b) / 3.0;
      ++n;
    }
  return sum / n;
}

TEST(Renderer, OverheadShowsTheFieldImageTheRightWayRound) {
  Renderer r(lineWorld());
  const ImageRgba8 field = leftDarkField();
  SceneState s;
  s.field = &field;
  s.field_version = 1;
  const ImageRgba8 img = r.renderOverhead(s, 160);
  // Arena x = image right: dark left half (black level 11), bright right half.
  EXPECT_LT(meanGrey(img, 0.1, 0.4, 0.4, 0.9), 20);
  EXPECT_GT(meanGrey(img, 0.6, 0.9, 0.1, 0.9), 240);
  // The field's top rows (arena y high) at the image top: the white square is in the top-left.
  EXPECT_GT(meanGrey(img, 0.15, 0.22, 0.15, 0.25), 200);
  EXPECT_LT(meanGrey(img, 0.15, 0.22, 0.75, 0.85), 20);
  // A new version of the same buffer is uploaded again.
  ImageRgba8 changed = field;
  for (std::size_t i = 0; i < changed.rgba.size(); ++i)
    if (i % 4 != 3) changed.rgba[i] = 255;
  s.field = &changed;
  s.field_version = 2;
  EXPECT_GT(meanGrey(r.renderOverhead(s, 160), 0.1, 0.4, 0.4, 0.9), 240);
}

TEST(Renderer, TvTextureIsUploadedOncePerFieldChangeNotPerFrame) {
  Renderer r(lineWorld());
  const ImageRgba8 field = leftDarkField();
  SceneState s;
  s.robots = {centreRobot()};
  const Iso3 cam = pixyCameraPose(lineWorld().robots.body, s.robots[0]);
  r.renderCamera(s, cam, LensDef::stock());
  r.renderCamera(s, cam, LensDef::stock());
  EXPECT_EQ(r.fieldUploads(), 1u);  // the description's (empty = white) field
  s.field = &field;
  s.field_version = 7;
  r.renderCamera(s, cam, LensDef::stock());
  r.renderOverhead(s, 40);
  EXPECT_EQ(r.fieldUploads(), 2u);
  s.field_version = 8;
  r.renderCamera(s, cam, LensDef::stock());
  EXPECT_EQ(r.fieldUploads(), 3u);
  LabelImage labels;  // the label pass never needs the texture
  s.field_version = 9;
  r.renderCamera(s, cam, LensDef::stock(), &labels);
  EXPECT_EQ(r.fieldUploads(), 4u);
}

// tests/golden/overhead_80x50.png: a robot and two pucks over leftDarkField(). Regenerate with
// ZT_UPDATE_GOLDEN=1 after a deliberate change of the image formation (and look at it).
TEST(Renderer, SmallOverheadMatchesTheGoldenImageWithinTwoLevels) {
  Renderer r(lineWorld());
  const ImageRgba8 field = leftDarkField();
  SceneState s;
  s.field = &field;
  s.robots = {planar(0.5, 0.45, 0.7)};
  s.pucks = {planar(1.1, 0.3), planar(0.3, 0.7, 0.4)};
  const ImageRgba8 img = r.renderOverhead(s, 80);
  ASSERT_EQ(img.width, 80);
  const std::string golden = ZT_SOURCE_ROOT "/tests/golden/overhead_80x50.png";
  if (std::getenv("ZT_UPDATE_GOLDEN") != nullptr) desc::writePngFile(golden, img);
  const ImageRgba8 ref = desc::readPngFile(golden, "golden");
  ASSERT_EQ(ref.width, img.width);
  ASSERT_EQ(ref.height, img.height);
  int worst = 0;
  for (std::size_t i = 0; i < img.rgba.size(); ++i)
    worst = std::max(worst, std::abs(int(img.rgba[i]) - int(ref.rgba[i])));
  EXPECT_LE(worst, 2);
}

TEST(Renderer, LensItCannotCoverIsRejected) {
  Renderer r(lineWorld());
  LensDef wide;
  wide.h_fov = 3.0;  // 172 deg: corners beyond 75 deg
  EXPECT_THROW(r.renderCamera(SceneState{}, Iso3::Identity(), wide), std::invalid_argument);
  LensDef broken;
  broken.width = 0;
  EXPECT_THROW(r.renderCamera(SceneState{}, Iso3::Identity(), broken), std::invalid_argument);
}

}  // namespace
}  // namespace zt::render
