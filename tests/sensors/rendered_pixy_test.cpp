// The rendered Pixy on the shipped robot, pucks and taught signatures (OSMesa: label gl).
#include "sensors_rendered/rendered_pixy.hpp"

#include <gtest/gtest.h>

#include "description/world_loader.hpp"
#include "sensors/camera_factory.hpp"
#include "support/published_line.hpp"

namespace zt::sensors {
namespace {

desc::WorldDescription renderedWorld() {
  return zt::test::publishedLine(
      {{"robots.count", "0"}, {"pucks.count", "0"}, {"camera.mode", "rendered"}});
}

struct Scene {
  desc::WorldDescription world = renderedWorld();
  phys::PhysicsWorld physics{world.physics, world.arena.body};
  Scene() { physics.addRobot(world.robots.body, world.robots.drive, Pose2{0.6, 0.46, 0.0}); }
  std::vector<vision::Block> of(PixyCamera& cam, int signature) {
    std::vector<vision::Block> out;
    for (const auto& b : cam.frame(WorldView{physics, world}, 0)) {
      if (b.signature == signature) out.push_back(b);
    }
    return out;
  }
};

TEST(RenderedPixy, PuckAheadLeftGivesALeftPuckBlockLikeTheGeometricCamera) {
  Scene s;
  s.physics.addPuck(s.world.pucks.body, Pose2{0.8, 0.53, 0.0});
  RenderedPixy rendered(s.world);
  GeometricPixy geometric(s.world);
  const auto r = s.of(rendered, s.world.camera.puck_signature);
  const auto g = s.of(geometric, s.world.camera.puck_signature);
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_TRUE(vision::isLeft(r[0]));
  EXPECT_FALSE(vision::isRight(r[0]));
  // The two outlines agree to a few pixels.
  EXPECT_NEAR(r[0].x, g[0].x, 3);
  EXPECT_NEAR(r[0].y, g[0].y, 3);
  EXPECT_NEAR(r[0].width, g[0].width, 4);
  EXPECT_NEAR(r[0].height, g[0].height, 4);
}

// camera.render chooses the image formation: the Pixy's 640 x 400 sensor mode and the warped
// pinhole reference see the puck where the default does, to a pixel or two.
TEST(RenderedPixy, SupersampledAndWarpedRendersGiveThePuckBlockOfTheDefault) {
  Scene s;
  s.physics.addPuck(s.world.pucks.body, Pose2{0.8, 0.53, 0.0});
  RenderedPixy plain(s.world);
  const auto p = s.of(plain, s.world.camera.puck_signature);
  ASSERT_EQ(p.size(), 1u);
  for (const auto& [key, value] :
       {std::pair{"camera.render.supersample", "2"}, std::pair{"camera.render.fisheye", "warp"}}) {
    Scene other;
    other.world = zt::test::publishedLine(
        {{"robots.count", "0"}, {"pucks.count", "0"}, {"camera.mode", "rendered"}, {key, value}});
    other.physics.addPuck(other.world.pucks.body, Pose2{0.8, 0.53, 0.0});
    RenderedPixy cam(other.world);
    const auto q = other.of(cam, other.world.camera.puck_signature);
    ASSERT_EQ(q.size(), 1u) << key;
    EXPECT_NEAR(q[0].x, p[0].x, 2) << key;
    EXPECT_NEAR(q[0].y, p[0].y, 2) << key;
    EXPECT_NEAR(q[0].width, p[0].width, 3) << key;
    EXPECT_NEAR(q[0].height, p[0].height, 3) << key;
  }
}

TEST(RenderedPixy, AnotherRobotsMarkerAheadGivesARobotBlock) {
  Scene s;
  s.physics.addRobot(s.world.robots.body, s.world.robots.drive, Pose2{0.9, 0.46, 0.0});
  RenderedPixy rendered(s.world);
  const auto r = s.of(rendered, s.world.camera.robot_signature);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(vision::isLeft(r[0]));
  EXPECT_TRUE(vision::isRight(r[0]));
}

TEST(RenderedPixy, NothingIsRenderedAgainWhenNothingInViewMoved) {
  Scene s;
  s.physics.addPuck(s.world.pucks.body, Pose2{0.8, 0.53, 0.0});
  s.physics.addPuck(s.world.pucks.body, Pose2{0.3, 0.46, 0.0});  // behind the robot
  RenderedPixy rendered(s.world);
  const WorldView view{s.physics, s.world};
  const auto first = rendered.frame(view, 0);
  EXPECT_EQ(rendered.frame(view, 0), first);
  EXPECT_EQ(rendered.renders(), 1);
  EXPECT_EQ(rendered.frames(), 2);
}

TEST(RenderedPixy, RenderedModeMakesTheRenderedCameraOnceInstalled) {
  installRenderedCamera();
  const desc::WorldDescription world = renderedWorld();
  const auto camera = makePixyCamera(world);
  EXPECT_NE(dynamic_cast<RenderedPixy*>(camera.get()), nullptr);
}

}  // namespace
}  // namespace zt::sensors
