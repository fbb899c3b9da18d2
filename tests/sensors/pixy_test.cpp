#include "sensors/pixy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "description/world_loader.hpp"
#include "sensors/camera_factory.hpp"
#include "sensors/pixy_geometry.hpp"
#include "support/published_line.hpp"

namespace zt::sensors {
namespace {

// The shipped robot, pucks and TV, with nothing placed: tests place bodies themselves.
desc::WorldDescription shippedWorld(std::vector<desc::Override> extra = {}) {
  std::vector<desc::Override> o{
      {"robots.count", "0"}, {"pucks.count", "0"}, {"robots.poses", "[]"}, {"pucks.poses", "[]"}};
  o.insert(o.end(), extra.begin(), extra.end());
  return zt::test::publishedLine(o);
}

// Robot 0 at the arena centre facing +x; everything else placed relative to it (robot frame:
// x ahead, y left).
struct Scene {
  desc::WorldDescription world;
  phys::PhysicsWorld physics;
  static constexpr double kX = 0.6;
  static constexpr double kY = 0.46;

  explicit Scene(desc::WorldDescription w)
      : world(std::move(w)), physics(world.physics, world.arena.body) {
    physics.addRobot(world.robots.body, world.robots.drive, Pose2{kX, kY, 0.0});
  }
  void puckAt(double ahead, double left) {
    physics.addPuck(world.pucks.body, Pose2{kX + ahead, kY + left, 0.0});
  }
  void robotAt(double ahead, double left, double yaw) {
    physics.addRobot(world.robots.body, world.robots.drive, Pose2{kX + ahead, kY + left, yaw});
  }
  std::vector<vision::Block> frame() {
    GeometricPixy camera(world);
    return camera.frame(WorldView{physics, world}, 0);
  }
  std::vector<vision::Block> blocksOf(int signature) {
    std::vector<vision::Block> out;
    for (const auto& b : frame()) {
      if (b.signature == signature) out.push_back(b);
    }
    return out;
  }
  PixyFrame received() { return receive(frame(), 0.0, world.camera, PixyRange(world)); }
};

TEST(GeometricPixy, PuckAheadLeftGivesALeftPuckBlock) {
  Scene s(shippedWorld());
  s.puckAt(0.20, 0.07);
  const auto pucks = s.blocksOf(s.world.camera.puck_signature);
  ASSERT_EQ(pucks.size(), 1u);
  EXPECT_TRUE(vision::isLeft(pucks[0]));
  EXPECT_FALSE(vision::isRight(pucks[0]));
  EXPECT_GE((pucks[0].width + 1) * (pucks[0].height + 1), s.world.camera.ccc.min_block_area);
  const PixyFrame f = s.received();
  EXPECT_TRUE(f.flags.puck_left);
  EXPECT_FALSE(f.flags.robot_left);
  EXPECT_FALSE(f.flags.robot_right);
}

TEST(GeometricPixy, PuckAheadRightGivesARightPuckBlockOnly) {
  Scene s(shippedWorld());
  s.puckAt(0.20, -0.07);
  const auto pucks = s.blocksOf(s.world.camera.puck_signature);
  ASSERT_EQ(pucks.size(), 1u);
  EXPECT_FALSE(vision::isLeft(pucks[0]));
  EXPECT_TRUE(vision::isRight(pucks[0]));
  EXPECT_FALSE(s.received().flags.puck_left);
}

TEST(GeometricPixy, PuckStraightAheadIsOnBothSides) {
  Scene s(shippedWorld());
  s.puckAt(0.30, 0.0);
  const auto pucks = s.blocksOf(s.world.camera.puck_signature);
  ASSERT_EQ(pucks.size(), 1u);
  EXPECT_TRUE(vision::isLeft(pucks[0]));
  EXPECT_TRUE(vision::isRight(pucks[0]));
}

TEST(GeometricPixy, PuckBehindGivesNothing) {
  Scene s(shippedWorld());
  s.puckAt(-0.20, 0.0);
  s.puckAt(-0.15, 0.10);
  EXPECT_TRUE(s.frame().empty());
}

TEST(GeometricPixy, TheOwnSkirtAndPlateFillTheBottomOfTheImageOnly) {
  // Pitched 30 deg down with a 34 deg half-height, the bottom row looks 64 deg down: at the
  // plate just ahead of the lens (0.07 m ahead of the centre, 0.11 m high). The top row looks 4 deg
  // below the horizon, far over the skirt.
  const desc::WorldDescription w = shippedWorld();
  GeometricPixy camera(w);
  const auto& own = camera.ownBodyMask();
  const auto at = [&](int x, int y) {
    return own[static_cast<std::size_t>(y * w.camera.lens.width + x)];
  };
  EXPECT_EQ(at(160, 199), 1);
  EXPECT_EQ(at(160, 0), 0);
  EXPECT_EQ(at(160, 80), 0);  // the plate's tip ends about row 92
  // From 0.07 m ahead of the centre the bottom corners look down past the skirt's and the plate's
  // sides at the screen beside the wedge: not masked.
  EXPECT_EQ(at(0, 199), 0);
  EXPECT_EQ(at(0, 120), 0);
}

TEST(GeometricPixy, AnotherRobotsMarkerAheadGivesARobotBlock) {
  Scene s(shippedWorld());
  s.robotAt(0.25, 0.0, 0.0);  // its marker collar 0.30 m ahead
  const auto robots = s.blocksOf(s.world.camera.robot_signature);
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_TRUE(vision::isLeft(robots[0]));
  EXPECT_TRUE(vision::isRight(robots[0]));
}

TEST(GeometricPixy, MarkerAheadLeftWithinRangeSetsRobotLeftOnly) {
  Scene s(shippedWorld({{"camera.robot_range", "0.5"}}));
  s.robotAt(0.25, 0.15, 1.5707963);
  const PixyFrame f = s.received();
  EXPECT_TRUE(f.flags.robot_left);
  EXPECT_FALSE(f.flags.robot_right);
  EXPECT_FALSE(f.flags.puck_left);
}

// The default range reaches as far as the 2D simulator's robot region (other robot's centre within
// 0.242 m): a robot whose skirt is still 3 cm from our wedge is seen before the two touch.
TEST(GeometricPixy, RobotAFewCentimetresBeyondSkirtContactSetsARobotFlag) {
  Scene s(shippedWorld());           // robot_range 0.242 m
  s.robotAt(0.16, 0.09, 1.5707963);  // centre 0.184 m away, 0.03 m from the apex; marker 0.21 m
  const PixyFrame f = s.received();
  EXPECT_TRUE(f.flags.robot_left);
  Scene narrow(shippedWorld({{"camera.robot_range", "0.1729"}}));  // the default before 16 Dec
  narrow.robotAt(0.16, 0.09, 1.5707963);
  EXPECT_FALSE(narrow.received().flags.robot_left);
}

TEST(GeometricPixy, RobotBeyondRobotRangeSetsNoFlag) {
  Scene s(shippedWorld());    // robot_range 0.242 m
  s.robotAt(0.25, 0.0, 0.0);  // marker 0.30 m away: drawn, beyond range
  ASSERT_FALSE(s.blocksOf(s.world.camera.robot_signature).empty());
  const PixyFrame f = s.received();
  EXPECT_FALSE(f.flags.robot_left);
  EXPECT_FALSE(f.flags.robot_right);
}

TEST(GeometricPixy, PuckBeyondPuckRangeSetsNoFlag) {
  Scene near(shippedWorld({{"camera.puck_range", "0.6"}}));
  near.puckAt(0.40, 0.10);
  EXPECT_TRUE(near.received().flags.puck_left);
  Scene far(shippedWorld({{"camera.puck_range", "0.3"}}));
  far.puckAt(0.40, 0.10);  // drawn (within range + cull margin), estimated ~0.39 m
  ASSERT_EQ(far.blocksOf(far.world.camera.puck_signature).size(), 1u);  // seen ...
  EXPECT_FALSE(far.received().flags.puck_left);                         // ... but beyond range
}

TEST(GeometricPixy, PuckHiddenBehindAnotherRobotGivesNoBlock) {
  Scene open(shippedWorld());
  open.puckAt(0.44, 0.0);
  ASSERT_EQ(open.blocksOf(open.world.camera.puck_signature).size(), 1u);
  Scene hidden(shippedWorld());
  hidden.puckAt(0.44, 0.0);
  hidden.robotAt(0.30, 0.0, 0.0);  // its wedge tip at 0.419 m, the puck just beyond it
  EXPECT_TRUE(hidden.blocksOf(hidden.world.camera.puck_signature).empty());
}

TEST(GeometricPixy, TransferLimitKeepsTheFirstBlocksSent) {
  Scene s(shippedWorld({{"camera.max_blocks_sent", "2"}}));
  for (int k = 0; k < 4; ++k) s.puckAt(0.30, -0.15 + 0.1 * k);
  ASSERT_EQ(s.blocksOf(s.world.camera.puck_signature).size(), 4u);
  EXPECT_EQ(s.received().blocks.size(), 2u);
}

TEST(GeometricPixy, FramesAreDeterministic) {
  Scene s(shippedWorld());
  for (int k = 0; k < 6; ++k) s.puckAt(0.2 + 0.05 * k, -0.2 + 0.07 * k);
  s.robotAt(0.35, 0.1, 0.5);
  EXPECT_EQ(s.frame(), s.frame());
}

// What the occlusion cells used before nearestColumnWith: a left-to-right scan keeping the first
// column at the least distance from the span's centre.
int nearestColumnByScan(const std::vector<std::uint16_t>& row, int xa, int xb,
                        std::uint16_t value) {
  int best = -1;
  for (int x = xa; x < xb; ++x) {
    if (row[static_cast<std::size_t>(x)] != value) continue;
    if (best < 0 || std::abs(2 * x + 1 - (xa + xb)) < std::abs(2 * best + 1 - (xa + xb))) best = x;
  }
  return best;
}

TEST(NearestColumnWith, AgreesWithALeftToRightScanOnEveryRowOfUpToTenColumns) {
  constexpr std::uint16_t kValue = 3;
  for (int width = 1; width <= 10; ++width) {
    for (unsigned bits = 0; bits < (1u << width); ++bits) {
      std::vector<std::uint16_t> row(static_cast<std::size_t>(width));
      for (int x = 0; x < width; ++x)
        row[static_cast<std::size_t>(x)] = (bits >> x) & 1u ? kValue : 7;
      for (int xa = 0; xa <= width; ++xa) {
        for (int xb = xa; xb <= width; ++xb) {
          ASSERT_EQ(nearestColumnWith(row.data(), xa, xb, kValue),
                    nearestColumnByScan(row, xa, xb, kValue))
              << "width " << width << " bits " << bits << " span [" << xa << ", " << xb << ")";
        }
      }
    }
  }
}

TEST(PixyRange, PuckRangeIsTheDistanceToItsNearEdge) {
  for (double ahead : {0.2, 0.35, 0.5}) {
    Scene s(shippedWorld());
    s.puckAt(ahead, 0.0);
    const auto pucks = s.blocksOf(s.world.camera.puck_signature);
    ASSERT_EQ(pucks.size(), 1u);
    const double half = 0.0159;  // m, half the 4x4 brick
    EXPECT_NEAR(PixyRange(s.world).puck(pucks[0]), ahead - half, 0.01 + 0.04 * ahead) << ahead;
  }
}

desc::CameraDef feedDef(double latency) {
  desc::CameraDef d;
  d.frame_rate = 50.0;
  d.latency = latency;
  return d;
}

// Runs 50 Hz ticks; the frame captured at tick `on` is the first with puck_left. Returns the tick
// at which the controller first sees it.
int tickSeen(double latency, int on) {
  PixyFeed feed(feedDef(latency));
  for (int k = 0; k < 20; ++k) {
    const double t = k * 0.02;
    if (feed.frameDue(t)) {
      PixyFrame f;
      f.capture_time = t;
      f.flags.puck_left = k >= on;
      feed.push(f);
    }
    if (feed.current(t).flags.puck_left) return k;
  }
  return -1;
}

TEST(PixyFeed, LatencyDelaysTheFlagByExactlyItsFrames) {
  EXPECT_EQ(tickSeen(0.0, 5), 5);
  EXPECT_EQ(tickSeen(0.02, 5), 6);
  EXPECT_EQ(tickSeen(0.04, 5), 7);
  EXPECT_EQ(tickSeen(0.1, 5), 10);
  // Between frames the newest frame at least `latency` old is used: 30 ms -> 2 frames at 50 Hz.
  EXPECT_EQ(tickSeen(0.03, 5), 7);
}

TEST(PixyFeed, SlowerFrameRateHoldsFramesBetweenCaptures) {
  desc::CameraDef d = feedDef(0.0);
  d.frame_rate = 25.0;
  PixyFeed feed(d);
  int captured = 0;
  for (int k = 0; k < 10; ++k) {
    const double t = k * 0.02;
    if (feed.frameDue(t)) {
      PixyFrame f;
      f.capture_time = t;
      feed.push(f);
      ++captured;
    }
    EXPECT_NEAR(feed.current(t).capture_time, (k / 2) * 0.04, 1e-12);
  }
  EXPECT_EQ(captured, 5);
}

TEST(PixyFeed, NoFrameBeforeTheFirstArrives) {
  PixyFeed feed(feedDef(0.04));
  PixyFrame f;
  f.capture_time = 0.0;
  f.flags = {true, true, true};
  ASSERT_TRUE(feed.frameDue(0.0));
  feed.push(f);
  EXPECT_FALSE(feed.current(0.0).flags.puck_left);
  EXPECT_FALSE(feed.current(0.02).flags.robot_left);
  EXPECT_TRUE(feed.current(0.04).flags.robot_right);
}

// This executable links no renderer and installs none, as a library below the CLI sees it.
TEST(MakePixyCamera, GeometricModeGivesTheGeometricCamera) {
  const auto world = zt::test::publishedLine({{"robots.count", "0"}});
  const auto camera = makePixyCamera(world);
  EXPECT_NE(dynamic_cast<GeometricPixy*>(camera.get()), nullptr);
}

TEST(MakePixyCamera, RenderedModeWithoutAnInstalledRenderedCameraThrows) {
  const auto world = zt::test::publishedLine({{"robots.count", "0"}, {"camera.mode", "rendered"}});
  EXPECT_THROW(makePixyCamera(world), std::logic_error);
}

}  // namespace
}  // namespace zt::sensors
