// physics.fidelity: full keeps every reference state, fast loads every shipped world and still
// drives, spins and squeezes as the tracked-drive calibration says (docs/fidelity.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "description/world_loader.hpp"
#include "sim/world.hpp"
#include "support/published_line.hpp"
#include "support/shipped_yaml.hpp"
#include "support/tracked_drive.hpp"

namespace zt::sim {
namespace {

namespace fs = std::filesystem;
using test::beltSpeedFor;
using test::measureInterval;
using test::predictedYawRate;
using test::runFor;
using test::wrap;

std::string hex(std::uint64_t v) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(v));
  return s;
}

// The state hashes of `zumotwin run` before physics.fidelity existed: full must keep them.
TEST(Fidelity, FullKeepsTheReferenceStateHashes) {
  {
    World w(zt::test::publishedLine({{"trial.duration", "5"}}));
    runFor(w, 5.0);
    EXPECT_EQ(hex(w.stateHash()), "3f822b14b84db267");
  }
  {
    World w(desc::loadWorld("worlds/stress_16x100.yaml", {{"trial.duration", "2"}}));
    runFor(w, 2.0);
    EXPECT_EQ(hex(w.stateHash()), "195513013bb9ca1c");
  }
}

TEST(Fidelity, FastReplacesRateAndIterationsAndChangesTheTrial) {
  const auto full = zt::test::publishedLine({{"trial.duration", "2"}});
  const auto fast = zt::test::publishedLine({{"trial.duration", "2"},
                                             {"physics.fidelity", "fast"},
                                             {"physics.fast.rate", "100"},
                                             {"physics.fast.solver_iterations", "7"}});
  EXPECT_EQ(full.physics.rate, 250.0);
  EXPECT_EQ(fast.physics.rate, 100.0);
  EXPECT_EQ(fast.physics.solver_iterations, 7);
  World a(full), b(fast);
  runFor(a, 2.0);
  runFor(b, 2.0);
  EXPECT_NE(a.stateHash(), b.stateHash());
}

// Every shipped world builds and steps at fast fidelity: one control tick's worth of steps.
TEST(Fidelity, FastLoadsAndStepsEveryShippedWorld) {
  const fs::path root(ZT_SOURCE_ROOT);
  int worlds = 0;
  for (const auto& e : fs::recursive_directory_iterator(root / "worlds")) {
    const fs::path& p = e.path();
    if (!e.is_regular_file() || p.extension() != ".yaml") continue;
    if (test::classifyShippedYaml(p) != test::ShippedYaml::World) continue;
    SCOPED_TRACE(p.string());
    const auto d = desc::loadWorld(p, {{"physics.fidelity", "fast"}, {"camera.mode", "geometric"}});
    EXPECT_EQ(d.physics.fidelity, desc::Fidelity::Fast);
    EXPECT_EQ(d.physics.rate, d.physics.fast.rate);
    World w(d);
    for (int i = 0; i < 5; ++i) w.step();
    EXPECT_EQ(w.health().nan_count, 0);
    ++worlds;
  }
  EXPECT_GT(worlds, 5);
}

// Fast's walls collide as boxes 10 cm high and 10 cm thick, grown upwards and outwards and closing
// the corners: a ray over full's 3 cm wall top, or one from outside that stops behind full's 2 cm
// or in the corner square, meets fast's wall; one that ends 0.5 mm short of the inner face meets
// neither. (Bullet's rays see a box from outside.)
TEST(Fidelity, FastWallsGrowUpAndOutKeepingTheirInnerFaceAndCloseTheCorners) {
  const std::vector<desc::Override> one_robot = {{"robots.count", "1"},
                                                 {"robots.poses", "[[0.8, 0.5, 0.0]]"},
                                                 {"pucks.count", "1"},
                                                 {"pucks.poses", "[[0.3, 0.5]]"}};
  auto with = [&](const char* fidelity) {
    auto sets = one_robot;
    sets.push_back({"physics.fidelity", fidelity});
    return World(zt::test::publishedLine(sets));
  };
  const World full = with("full"), fast = with("fast");
  const auto hits = [](const World& w, const Vec3& a, const Vec3& b) {
    const auto near = w.physics().bodiesNear(a.cwiseMin(b), a.cwiseMax(b), std::nullopt);
    return w.physics().rayHitsAny(near, a, b);
  };
  const Vec3 over_top_in(0.8, 0.05, 0.06), over_top_out(0.8, -0.05, 0.06);
  EXPECT_FALSE(hits(full, over_top_in, over_top_out));
  EXPECT_TRUE(hits(fast, over_top_in, over_top_out));
  const Vec3 outside(0.8, -0.15, 0.01), behind(0.8, -0.05, 0.01);
  EXPECT_FALSE(hits(full, outside, behind));
  EXPECT_TRUE(hits(fast, outside, behind));
  const Vec3 inside(0.8, 0.05, 0.01), short_of_face(0.8, 0.0005, 0.01);
  EXPECT_FALSE(hits(full, inside, short_of_face));
  EXPECT_FALSE(hits(fast, inside, short_of_face));
  // The corner beyond the screen's south-west corner, outside both URDF walls, is inside fast's.
  const Vec3 below_corner(-0.05, -0.15, 0.01), in_corner(-0.05, -0.06, 0.01);
  EXPECT_FALSE(hits(full, below_corner, in_corner));
  EXPECT_TRUE(hits(fast, below_corner, in_corner));
}

// A robot at full speed strikes a puck (about 1 m/s): with physics.fast.restitution_threshold
// above every approach speed the run is the same as one without restitution, and with Bullet's
// 0.2 m/s it is not (the impact bounces). Fast's default, 0.5 m/s, is in docs/fidelity.md.
TEST(Fidelity, FastBouncesOnlyAboveItsRestitutionThreshold) {
  auto hashWith = [](std::vector<desc::Override> sets) {
    std::vector<desc::Override> all =
        test::oneRobotOverrides("[1.35, 0.464, 0.0]", 400, 400, "[[1.62, 0.464]]", 1, 1.0);
    all.push_back({"physics.fidelity", "fast"});
    all.insert(all.end(), sets.begin(), sets.end());
    World w(zt::test::publishedLine(all));
    runFor(w, 1.0);
    return w.stateHash();
  };
  const auto no_bounce = hashWith({{"physics.restitution", "0"}});
  EXPECT_EQ(hashWith({{"physics.fast.restitution_threshold", "100"}}), no_bounce);
  EXPECT_NE(hashWith({{"physics.fast.restitution_threshold", "0.2"}}), no_bounce);
}

// physics.fast.plain_pucks goes from the world file to the physics: at fast the paper's trial
// moves otherwise with it (the pucks are other rigid bodies, docs/fidelity.md), at full the key
// changes nothing.
TEST(Fidelity, FastPlainPucksReachTheTrialAndFullIgnoresThem) {
  auto hashAfterOneSecond = [](const char* fidelity, const char* plain) {
    World w(zt::test::publishedLine({{"trial.duration", "1"},
                                     {"physics.fidelity", fidelity},
                                     {"physics.fast.rate", "200"},
                                     {"physics.fast.plain_pucks", plain}}));
    runFor(w, 1.0);
    return w.stateHash();
  };
  EXPECT_NE(hashAfterOneSecond("fast", "true"), hashAfterOneSecond("fast", "false"));
  EXPECT_EQ(hashAfterOneSecond("full", "true"), hashAfterOneSecond("full", "false"));
}

// physics.fast.gliding_pucks goes from the world file to the physics: at fast the trial moves
// otherwise with it, at full the key changes nothing.
TEST(Fidelity, FastGlidingPucksReachTheTrialAndFullIgnoresThem) {
  auto run = [](const char* fidelity, const char* gliding) {
    auto w =
        std::make_unique<World>(zt::test::publishedLine({{"trial.duration", "1"},
                                                         {"physics.fidelity", fidelity},
                                                         {"physics.fast.gliding_pucks", gliding}}));
    runFor(*w, 1.0);
    return w;
  };
  EXPECT_NE(run("fast", "true")->stateHash(), run("fast", "false")->stateHash());
  EXPECT_EQ(run("full", "true")->stateHash(), run("full", "false")->stateHash());
}

class BothFidelities : public ::testing::TestWithParam<const char*> {
 protected:
  desc::WorldDescription world(const std::string& file, std::vector<desc::Override> sets = {}) {
    sets.push_back({"physics.fidelity", GetParam()});
    return desc::loadWorld(file, sets);
  }
};

// worlds/calibration/straight.yaml: 200 of 400 on both tracks.
TEST_P(BothFidelities, CalibrationStraightRunsAtTheBeltSpeed) {
  World w(world("worlds/calibration/straight.yaml"));
  const test::Interval i = measureInterval(w, 1.0, 1.0);
  const Pose2 a = i.start, b = i.end;
  EXPECT_NEAR(b.x - a.x, beltSpeedFor(200), 0.02 * beltSpeedFor(200));
  EXPECT_NEAR(b.y, 0.464, 0.003);
  EXPECT_NEAR(b.yaw, 0.0, 0.01);
}

// worlds/calibration/spin.yaml: -200 / 200, the yaw rate the calibrated track width predicts.
TEST_P(BothFidelities, CalibrationSpinTurnsAtThePredictedRate) {
  World w(world("worlds/calibration/spin.yaml"));
  const test::Interval spin = measureInterval(w, 1.0, 0.5);
  const Pose2 b = spin.end;
  const double predicted = predictedYawRate(w, spin);  // rad/s
  EXPECT_NEAR(wrap(b.yaw - spin.start.yaw) / 0.5, predicted, 0.04 * predicted);
  EXPECT_NEAR(b.x, 0.8245, 0.03);
  EXPECT_NEAR(b.y, 0.464, 0.03);
}

// worlds/calibration/scripted_square.yaml: four sides of 1.5 s at 200 with 0.5 s spins of
// -150 / 150 between them, among four pucks, about 1.6 m of track travel. Each fidelity must end
// within 10 cm and 0.15 rad of the full model's pose. The robot pushes two of the pucks, which
// makes the end sensitive to float-level changes: fast with the URDF's walls and fast with its
// grown walls (nowhere near the robot; they only reorder Bullet's pairs) end 3.9 cm apart, 5.1
// and 8.3 cm from full's (docs/fidelity.md). The rejected 50 Hz or planar settings end over half
// a metre off.
TEST_P(BothFidelities, CalibrationScriptedSquareEndsWhereFullEnds) {
  World w(world("worlds/calibration/scripted_square.yaml"));
  runFor(w, 8.0);
  World ref(desc::loadWorld("worlds/calibration/scripted_square.yaml"));
  runFor(ref, 8.0);
  const Pose2 p = w.robot(0).pose, q = ref.robot(0).pose;
  EXPECT_NEAR(p.x, q.x, 0.10);
  EXPECT_NEAR(p.y, q.y, 0.10);
  EXPECT_NEAR(wrap(p.yaw - q.yaw), 0.0, 0.15);
  // It did drive a loop: back near its start, not stuck.
  EXPECT_GT(w.robot(0).encoder_left, 1000);
  EXPECT_TRUE(w.health().escaped_pucks.empty());
}

// A puck pinned between a full-speed robot and the wall neither sinks through the screen nor
// tunnels out, at either fidelity.
TEST_P(BothFidelities, SqueezedPuckDoesNotSinkOrTunnel) {
  World w(
      world("worlds/line.yaml", test::withPublishedProfile(test::oneRobotOverrides(
                                    "[1.35, 0.464, 0.0]", 400, 400, "[[1.62, 0.464]]", 1, 5.0))));
  runFor(w, 5.0);
  const Vec3 p = w.puckPosition(0);
  EXPECT_LT(p.x(), w.description().arena.width);
  EXPECT_GT(p.z(), -0.0005);
  EXPECT_LT(w.health().max_puck_screen_penetration, 0.006);
  EXPECT_TRUE(w.health().escaped_pucks.empty());
  EXPECT_EQ(w.health().nan_count, 0);
  EXPECT_EQ(w.health().rejected_contacts, 0);
}

INSTANTIATE_TEST_SUITE_P(Fidelity, BothFidelities, ::testing::Values("full", "fast"),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace zt::sim
