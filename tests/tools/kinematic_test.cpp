// The kinematic model (tools/kinematic.hpp): the world's controller on an ideal unicycle.
#include "tools/kinematic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "description/world_loader.hpp"
#include "support/published_line.hpp"

namespace zt::tools {
namespace {

std::vector<KinematicResult> fromEveryDefaultStart(const desc::WorldDescription& w,
                                                   const KinematicOptions& o) {
  std::vector<KinematicResult> out;
  const auto starts = defaultKinematicStarts(w);
  for (std::size_t k = 0; k < starts.size(); ++k)
    out.push_back(runKinematic(w, starts[k], static_cast<int>(k), o));
  return out;
}

// One second of a constant setSpeeds command from `start`, no lag, every tick scored.
KinematicResult oneSecondOf(const std::string& controller, const Pose2& start) {
  KinematicOptions o;
  o.lag = 0.0;
  o.duration = 1.0;
  o.settle = 0.0;
  return runKinematic(zt::test::publishedLine({{"robots.controller", controller}}), start, 0, o);
}

// setSpeeds 200 on both tracks: belts at 200 / 400 * 0.65 m/s = 0.325 m/s, no turn, no lag.
TEST(Kinematic, EqualTrackCommandsDriveStraightAtTheBeltSpeed) {
  const KinematicResult r = oneSecondOf("{type: constant, left: 200, right: 200}", {0.3, 0.2, 0.0});
  EXPECT_NEAR(r.end.x, 0.3 + 0.325, 1e-9);
  EXPECT_NEAR(r.end.y, 0.2, 1e-12);
  EXPECT_NEAR(r.end.yaw, 0.0, 1e-12);
}

// Opposite commands: omega = 2 * 0.1625 m/s * 0.77 / 0.085 m = 2.944 rad/s, in place.
TEST(Kinematic, OppositeTrackCommandsSpinInPlaceAtTheCalibratedRate) {
  const KinematicResult r =
      oneSecondOf("{type: constant, left: -100, right: 100}", {0.8, 0.4, 0.0});
  EXPECT_NEAR(r.end.yaw, 2.0 * 0.1625 * 0.77 / 0.085, 1e-9);
  EXPECT_NEAR(r.end.x, 0.8, 1e-12);
  EXPECT_NEAR(r.end.y, 0.4, 1e-12);
}

// The authors' 2D simulator (sensor triangle, "C == 0 turns left", 0.125 rad per step = 6.25 rad/s)
// orbits the line clockwise and off the black band from every start: the configuration their
// simulations ran.
TEST(Kinematic, SimulatorTriangleWithTheSimulatorRuleOrbitsTheLineClockwiseOffTheBand) {
  const desc::WorldDescription w = zt::test::publishedLine(
      {{"robots.controller.simulator_goal_rule", "true"}, {"robots.controller.omega_max", "6.25"}});
  KinematicOptions o;
  o.geometry = SensorGeometry::Simulator;
  o.duration = 60.0;
  for (const KinematicResult& r : fromEveryDefaultStart(w, o)) {
    EXPECT_GT(r.clockwise_speed, 0.1) << "start " << r.start.x << ", " << r.start.y;
    EXPECT_LT(r.on_black, 0.05) << "start " << r.start.x << ", " << r.start.y;
    EXPECT_GT(r.near_goal, 0.99) << "start " << r.start.x << ", " << r.start.y;
  }
}

// With the robot's co-linear sensors the same rule still orbits clockwise, but the robot's centre
// rides on the band: C, 4.5 cm ahead, tracks the band's edge.
TEST(Kinematic, RobotSensorsWithTheSimulatorRuleRideOnTheBand) {
  const desc::WorldDescription w = zt::test::publishedLine(
      {{"robots.controller.simulator_goal_rule", "true"}, {"robots.controller.omega_max", "6.25"}});
  KinematicOptions o;
  o.duration = 60.0;
  const KinematicResult r = runKinematic(w, defaultKinematicStarts(w)[0], 0, o);
  EXPECT_GT(r.clockwise_speed, 0.05);
  EXPECT_GT(r.on_black, 0.9);
}

// The criterion the OC2 defaults were chosen by (control/params.hpp, docs/oc2-diagnosis.md §7):
// the shipped line field, line 17 on the current right sensor and omega_max 3 rad/s orbit
// clockwise and off the band from every start with a 4 mm sensor footprint; with the 2D
// simulator's 6.25 rad/s some starts follow the band counter-clockwise.
TEST(Kinematic, DefaultOc2OrbitsTheLineClockwiseOffTheBandWithAMillimetreFootprint) {
  const desc::WorldDescription w = zt::test::publishedLine();
  KinematicOptions o;
  o.footprint_radius = 0.004;
  o.duration = 60.0;
  for (const KinematicResult& r : fromEveryDefaultStart(w, o)) {
    EXPECT_GT(r.clockwise_speed, 0.1) << "start " << r.start.x << ", " << r.start.y;
    EXPECT_LT(r.on_black, 0.05) << "start " << r.start.x << ", " << r.start.y;
  }
  const desc::WorldDescription fast =
      zt::test::publishedLine({{"robots.controller.omega_max", "6.25"}});
  double slowest = 1.0;
  for (const KinematicResult& r : fromEveryDefaultStart(fast, o))
    slowest = std::min(slowest, r.clockwise_speed);
  EXPECT_LT(slowest, -0.05);
}

// The ideal tracks never slip, so the encoders report the travel asked of them and a recovery
// that reads the encoders finds no stall: the orbit is the one without it.
TEST(Kinematic, AnEncoderStallTestSeesTheIdealTracksTurnAndLeavesTheOrbit) {
  KinematicOptions o;
  o.footprint_radius = 0.004;
  o.duration = 60.0;
  const auto plain = fromEveryDefaultStart(zt::test::publishedLine(), o);
  const auto gated = fromEveryDefaultStart(
      zt::test::publishedLine({{"robots.controller.recovery_stall_fraction", "0.45"}}), o);
  for (std::size_t k = 0; k < plain.size(); ++k) {
    EXPECT_GT(gated[k].clockwise_speed, 0.1) << "start " << k;
    EXPECT_NEAR(gated[k].clockwise_speed, plain[k].clockwise_speed, 0.02) << "start " << k;
  }
}

TEST(Kinematic, SameWorldAndStartGiveTheSamePath) {
  const desc::WorldDescription w = zt::test::publishedLine();
  KinematicOptions o;
  o.duration = 10.0;
  const KinematicResult a = runKinematic(w, {0.4, 0.3, 1.0}, 2, o);
  const KinematicResult b = runKinematic(w, {0.4, 0.3, 1.0}, 2, o);
  EXPECT_EQ(a.end.x, b.end.x);
  EXPECT_EQ(a.end.y, b.end.y);
  EXPECT_EQ(a.end.yaw, b.end.yaw);
}

}  // namespace
}  // namespace zt::tools
