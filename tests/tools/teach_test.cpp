// Teaching from rendered frames, and the taught signatures finding the objects again.
#include "tools/teach.hpp"

#include <gtest/gtest.h>

#include "render/scene.hpp"
#include "vision/ccc.hpp"
#include "vision/view_flags.hpp"

namespace zt::tools {
namespace {

using render::test::centreRobot;
using render::test::lineWorld;
using render::test::planar;

const TeachResult& taught() {
  static const TeachResult r = teachSignatures(lineWorld());
  return r;
}

std::vector<vision::Block> blocksSeen(const render::SceneState& s) {
  static render::Renderer r(lineWorld());
  const ImageRgba8 img =
      r.renderCamera(s, render::pixyCameraPose(lineWorld().robots.body, s.robots[0]), LensDef{});
  return vision::detectBlocks(img, taught().signatures);
}

TEST(Teach, TeachesAPuckSignatureAndARobotMarkerSignature) {
  const TeachResult& t = taught();
  ASSERT_EQ(t.signatures.size(), 2u);
  EXPECT_EQ(t.signatures[0].id, kPuckSignature);
  EXPECT_EQ(t.signatures[1].id, kRobotSignature);
  // Red puck: R - G large; green marker: R - G < 0 and B - G < 0.
  EXPECT_GT(t.signatures[0].u_min, 0.3f);
  EXPECT_LT(t.signatures[0].u_max - t.signatures[0].u_min, 0.1f);  // object pixels only
  EXPECT_LT(t.signatures[1].u_max, 0.0f);
  EXPECT_LT(t.signatures[1].v_max, 0.0f);
  for (const TeachSample& s : t.samples) EXPECT_GT(s.region.width * s.region.height, 80);
}

TEST(Teach, PuckAheadLeftGivesALeftPuckBlockOnly) {
  render::SceneState s;
  s.robots = {centreRobot()};
  s.pucks = {centreRobot() * planar(0.20, 0.06)};
  const std::vector<vision::Block> blocks = blocksSeen(s);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].signature, kPuckSignature);
  EXPECT_LT(blocks[0].x + blocks[0].width / 2, 160);
}

TEST(Teach, PuckAheadRightGivesARightPuckBlockOnly) {
  render::SceneState s;
  s.robots = {centreRobot()};
  s.pucks = {centreRobot() * planar(0.20, -0.06)};
  const std::vector<vision::Block> blocks = blocksSeen(s);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].signature, kPuckSignature);
  EXPECT_GT(blocks[0].x - blocks[0].width / 2, 160);
}

TEST(Teach, AnotherRobotAheadGivesARobotBlockAndNoPuckBlock) {
  render::SceneState s;
  s.robots = {centreRobot(), centreRobot() * planar(0.35, 0.05, 2.0)};
  const std::vector<vision::Block> blocks = blocksSeen(s);
  ASSERT_FALSE(blocks.empty());
  for (const vision::Block& b : blocks) EXPECT_EQ(b.signature, kRobotSignature);
}

TEST(Teach, EmptyArenaGivesNoBlocks) {
  render::SceneState s;
  s.robots = {centreRobot()};
  EXPECT_TRUE(blocksSeen(s).empty());
}

}  // namespace
}  // namespace zt::tools
