// The direct fisheye path (each vertex projected through the lens, render/lod.hpp) against the
// reference it replaces by default: one pinhole render warped into the lens (lens_warp.hpp). The
// two differ only along edges, by a fraction of a pixel; the label images give the count
// (measured: 0.50 %, 0.19 % and 0.50 % of pixels in the three scenes, mean colour difference
// 0.94, 0.25 and 0.66 levels of 255).
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/renderer.hpp"
#include "scene.hpp"

namespace zt::render {
namespace {

using test::centreRobot;
using test::lineWorld;
using test::planar;

struct Difference {
  double labels = 0.0;      // fraction of pixels whose object id differs
  double mean_level = 0.0;  // mean |difference| per colour channel, 0..255
};

Difference compare(const SceneState& s, int robot) {
  static Renderer direct(lineWorld(), RenderOptions{});
  static Renderer warp(lineWorld(), [] {
    RenderOptions o;
    o.fisheye = FisheyeMethod::Warp;
    return o;
  }());
  const Iso3 cam =
      pixyCameraPose(lineWorld().robots.body, s.robots[static_cast<std::size_t>(robot)]);
  LabelImage ld, lw;
  const ImageRgba8 a = direct.renderCamera(s, cam, LensDef{}, &ld);
  const ImageRgba8 b = warp.renderCamera(s, cam, LensDef{}, &lw);
  Difference d;
  for (std::size_t i = 0; i < ld.ids.size(); ++i) d.labels += ld.ids[i] != lw.ids[i];
  d.labels /= static_cast<double>(ld.ids.size());
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) d.mean_level += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
  d.mean_level /= static_cast<double>(a.rgba.size()) * 0.75;
  return d;
}

// Pucks near the wedge, at the sides and far away; a robot ahead facing back.
SceneState busyCentre() {
  SceneState s;
  s.robots = {centreRobot(), centreRobot() * planar(0.25, 0.05, M_PI)};
  for (auto [x, y] : {std::pair{0.13, 0.0},
                      {0.15, 0.06},
                      {0.12, -0.08},
                      {0.35, 0.2},
                      {0.6, -0.2},
                      {0.05, 0.12},
                      {0.4, 0.0}})
    s.pucks.push_back(centreRobot() * planar(x, y, 0.3));
  return s;
}

TEST(DirectFisheye, AgreesWithTheWarpedPinholeRenderInTheMiddleOfTheArena) {
  const Difference d = compare(busyCentre(), 0);
  EXPECT_LT(d.labels, 0.01);
  EXPECT_LT(d.mean_level, 1.5);
}

TEST(DirectFisheye, AgreesWithTheWarpedPinholeRenderFacingAWallAtTouchingDistance) {
  const auto& w = lineWorld();
  SceneState s;
  // Wedge apex (119 mm ahead) 5 mm from the east wall's inner face.
  s.robots = {planar(w.arena.width - 0.124, w.arena.height / 2, 0.0)};
  s.pucks = {planar(w.arena.width - 0.03, w.arena.height / 2 + 0.1, 0.0)};
  const Difference d = compare(s, 0);
  EXPECT_LT(d.labels, 0.01);
  EXPECT_LT(d.mean_level, 1.5);
}

TEST(DirectFisheye, AgreesWithTheWarpedPinholeRenderAlongAWallIntoACorner) {
  const auto& w = lineWorld();
  SceneState s;
  s.robots = {planar(w.arena.width - 0.5, 0.09, 0.3), planar(w.arena.width - 0.3, 0.2, 2.5)};
  s.pucks = {planar(w.arena.width - 0.1, 0.05, 0.0), planar(w.arena.width - 0.35, 0.06, 1.0)};
  const Difference d = compare(s, 0);
  EXPECT_LT(d.labels, 0.01);
  EXPECT_LT(d.mean_level, 1.5);
}

}  // namespace
}  // namespace zt::render
