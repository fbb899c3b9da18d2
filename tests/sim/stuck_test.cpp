// Stuck events: robot-robot contact that lasts longer than trial.stuck_contact_time, and OC2
// recovery episodes exposed through the World.
#include <gtest/gtest.h>

#include "description/world_loader.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"

namespace zt::sim {
namespace {

// Two robots on the mid line, 0.3 m apart, both driving forward at `speed` (constant controller).
desc::WorldDescription twoRobots(const std::string& poses, double seconds) {
  return zt::test::publishedLine({{"robots.count", "2"},
                                  {"robots.poses", poses},
                                  {"robots.controller", "{type: constant, left: 150, right: 150}"},
                                  {"pucks.count", "0"},
                                  {"trial.duration", std::to_string(seconds)}});
}

void runAll(World& w) {
  while (w.stepCount() < w.totalSteps()) w.step();
}

TEST(StuckEvents, TwoRobotsDrivenIntoEachOtherMakeOneStuckEvent) {
  World w(twoRobots("[[0.67, 0.464, 0.0], [0.97, 0.464, 3.14159265]]", 5.0));
  runAll(w);
  ASSERT_EQ(w.stuck().robots.size(), 2u);
  EXPECT_EQ(w.stuck().stuck_events, 1);  // one uninterrupted contact, counted once
  EXPECT_EQ(w.stuck().robots[0].stuck_events, 1);
  EXPECT_EQ(w.stuck().robots[1].stuck_events, 1);
  EXPECT_EQ(w.stuck().recoveryEpisodes(), 0);  // the constant controller has no recovery
}

TEST(StuckEvents, ShovingRobotsThatLoseContactForATickStayOneRun) {
  // Head-on, the two wedges shove and slide: contact drops out for single ticks. With no gap
  // allowed every break restarts the 2 s clock and the pair is never counted.
  desc::WorldDescription d = twoRobots("[[0.67, 0.464, 0.0], [0.97, 0.464, 3.14159265]]", 5.0);
  d.trial.stuck_contact_gap = 0.0;
  World w(d);
  runAll(w);
  EXPECT_EQ(w.stuck().stuck_events, 0);
}

TEST(StuckEvents, TwoRobotsDrivingApartMakeNone) {
  World w(twoRobots("[[0.67, 0.464, 3.14159265], [0.97, 0.464, 0.0]]", 5.0));
  runAll(w);
  EXPECT_EQ(w.stuck().stuck_events, 0);
}

TEST(StuckEvents, AContactShorterThanTheThresholdIsNoEvent) {
  auto d = twoRobots("[[0.67, 0.464, 0.0], [0.97, 0.464, 3.14159265]]", 5.0);
  d.trial.stuck_contact_time = 10.0;
  World w(d);
  runAll(w);
  EXPECT_EQ(w.stuck().stuck_events, 0);
}

TEST(StuckEvents, AnOc2RobotOnAUniformFieldRecoversAndTheTimeIsCounted) {
  // A white screen: L, C, R never change, so lines 1-4 fire once the 2 s window is full and keep
  // the recovery running (one episode) for as long as the readings stay frozen.
  const auto d = zt::test::publishedLine({{"robots.count", "1"},
                                          {"robots.poses", "[[0.8, 0.46, 0.0]]"},
                                          {"pucks.count", "0"},
                                          {"arena.field", "\"\""},
                                          {"arena.eval", "\"\""},
                                          {"trial.duration", "5"}});
  World w(d);
  runAll(w);
  const RobotStuck& r = w.stuck().robots.at(0);
  EXPECT_GE(r.recovery_episodes, 1);
  EXPECT_GT(r.recovery_time, 2.0);   // from ~2 s to the end at 5 s
  EXPECT_LE(r.recovery_time, 3.05);  // never before the window is full
  EXPECT_DOUBLE_EQ(w.stuck().recoveryTime(), r.recovery_time);
}

}  // namespace
}  // namespace zt::sim
