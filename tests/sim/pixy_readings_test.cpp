// The world's control tick takes a Pixy frame per robot and hands the controller the flags of the
// frame the latency picks.
#include <gtest/gtest.h>

#include "description/world_loader.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

// One still robot facing +x with a puck 20 cm ahead and 7 cm to its left. Its constant controller
// reads no camera, so the tests make the world read every sensor (Sensing::kEverySensor).
desc::WorldDescription stillRobotWithPuckAheadLeft(const std::string& latency) {
  return zt::test::publishedLine({{"robots.count", "1"},
                                  {"robots.poses", "[[0.6, 0.46, 0.0]]"},
                                  {"robots.controller", "{type: constant, left: 0, right: 0}"},
                                  {"pucks.count", "1"},
                                  {"pucks.poses", "[[0.8, 0.53]]"},
                                  {"camera.latency", latency}});
}

// Control ticks (robots.control_rate 50 Hz, physics 250 Hz: 5 steps each) until the controller's
// frame has puck_left; -1 if never within 10 ticks.
int firstTickWithPuckLeft(World& w) {
  for (int tick = 0; tick < 10; ++tick) {
    for (int s = 0; s < 5; ++s) w.step();
    EXPECT_FALSE(w.pixyBlocks(0).empty()) << "tick " << tick;  // every tick captures a frame
    if (w.pixyFrame(0).flags.puck_left) return tick;
  }
  return -1;
}

TEST(PixyReadings, ThePuckLeftFlagReachesTheControllerAfterTheLatency) {
  World now(stillRobotWithPuckAheadLeft("0"), phys::Mode::Full, Sensing::kEverySensor);
  EXPECT_EQ(firstTickWithPuckLeft(now), 0);
  // 3 frames at 50 Hz
  World later(stillRobotWithPuckAheadLeft("0.06"), phys::Mode::Full, Sensing::kEverySensor);
  EXPECT_EQ(firstTickWithPuckLeft(later), 3);
}

TEST(PixyReadings, TheBlocksOfTheFrameAreKeptForTools) {
  World w(stillRobotWithPuckAheadLeft("0.03"), phys::Mode::Full, Sensing::kEverySensor);
  w.step();
  ASSERT_EQ(w.pixyBlocks(0).size(), 1u);
  EXPECT_EQ(w.pixyBlocks(0)[0].signature, w.description().camera.puck_signature);
  EXPECT_TRUE(w.pixyFrame(0).blocks.empty());  // not yet delivered: 30 ms latency
}

TEST(PixyReadings, AControllerThatReadsNoCameraGetsNoFramesUnlessEverySensorIsRead) {
  World logged(stillRobotWithPuckAheadLeft("0"), phys::Mode::Full, Sensing::kEverySensor);
  World unlogged(stillRobotWithPuckAheadLeft("0"));
  for (int s = 0; s < 10; ++s) {
    logged.step();
    unlogged.step();
  }
  EXPECT_TRUE(logged.readings(0).puck_left);
  EXPECT_GT(logged.readings(0).right_now, 0.f);
  EXPECT_TRUE(unlogged.pixyBlocks(0).empty());
  EXPECT_FALSE(unlogged.readings(0).puck_left);
  EXPECT_EQ(unlogged.readings(0).right_now, 0.f);  // nor its phototransistors
}

}  // namespace
}  // namespace zt::sim
