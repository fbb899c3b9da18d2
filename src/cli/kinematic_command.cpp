// `zumotwin kinematic WORLD.yaml`: the world's controller on an ideal unicycle over its field, no
// physics (tools/kinematic.hpp): the orbit sense and where the robot rides, per start.
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "core/error.hpp"
#include "tools/kinematic.hpp"

namespace zt::cli {
namespace {

struct KinematicArgs {
  WorldOptions world;
  std::vector<std::string> starts;  // "x,y,yaw"
  std::string geometry = "robot";
  double footprint = 0.0;  // m
  double lag = -1.0;       // s, < 0 = robots.motor.time_constant
  double duration = 120.0;
  double settle = 20.0;
};

Pose2 parseStart(const std::string& s) {
  Pose2 p;
  char c1 = 0, c2 = 0;
  std::istringstream in(s);
  if (!(in >> p.x >> c1 >> p.y >> c2 >> p.yaw) || c1 != ',' || c2 != ',' || !in.eof())
    throw InputError("--start", "--start", "x,y,yaw in m, m, rad, got '" + s + "'");
  return p;
}

int runKinematicCommand(const KinematicArgs& a) {
  const desc::WorldDescription world = loadWorld(a.world);
  const std::string& file = a.world.world;
  if (world.arena.field_image.width == 0)
    throw InputError(file, "arena.field", "a field image (the kinematic model reads it)");
  if (world.arena.eval_image.width == 0)
    throw InputError(file, "arena.eval", "a goal mask (the orbit is measured about it)");
  if (a.geometry != "robot" && a.geometry != "simulator")
    throw InputError("--geometry", "--geometry", "robot or simulator, got " + a.geometry);
  if (!(a.settle < a.duration)) throw InputError("--settle", "--settle", "less than --duration");
  tools::KinematicOptions o;
  o.geometry =
      a.geometry == "robot" ? tools::SensorGeometry::Robot : tools::SensorGeometry::Simulator;
  o.footprint_radius = a.footprint;
  o.lag = a.lag;
  o.duration = a.duration;
  o.settle = a.settle;
  std::vector<Pose2> starts;
  for (const std::string& s : a.starts) starts.push_back(parseStart(s));
  if (starts.empty()) starts = tools::defaultKinematicStarts(world);
  std::vector<tools::KinematicResult> results;  // every start first: bad input prints nothing
  for (std::size_t k = 0; k < starts.size(); ++k)
    results.push_back(tools::runKinematic(world, starts[k], static_cast<int>(k), o));

  std::printf(
      "kinematic %s: geometry %s, footprint %.4f m, lag %s, %.0f s per start (first %.0f s "
      "not scored)\n",
      file.c_str(), a.geometry.c_str(), a.footprint,
      a.lag < 0 ? "robots.motor.time_constant" : (std::to_string(a.lag) + " s").c_str(), a.duration,
      a.settle);
  std::printf("%-26s %-26s %12s %9s %9s\n", "start [x, y, yaw]", "end [x, y, yaw]", "cw m/s",
              "on black", "near goal");
  for (const tools::KinematicResult& r : results) {
    char s0[64], s1[64];
    std::snprintf(s0, sizeof s0, "[%.3f, %.3f, %.2f]", r.start.x, r.start.y, r.start.yaw);
    std::snprintf(s1, sizeof s1, "[%.3f, %.3f, %.2f]", r.end.x, r.end.y,
                  std::remainder(r.end.yaw, 2.0 * M_PI));
    std::printf("%-26s %-26s %+12.3f %9.2f %9.2f\n", s0, s1, r.clockwise_speed, r.on_black,
                r.near_goal);
  }
  return 0;
}

}  // namespace

Command addKinematicCommand(CLI::App& app) {
  auto args = std::make_shared<KinematicArgs>();
  CLI::App* cmd = app.add_subcommand(
      "kinematic", "The world's controller on an ideal unicycle over its field (no physics)");
  addWorldOptions(cmd, args->world);
  cmd->add_option("--start", args->starts, "x,y,yaw start (m, m, rad; repeatable)");
  cmd->add_option("--geometry", args->geometry,
                  "robot (the URDF's phototransistors, L/R queued) or simulator (the 2D "
                  "simulator's triangle)")
      ->capture_default_str();
  cmd->add_option("--footprint", args->footprint, "m, disc radius each field sample averages over")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--lag", args->lag, "s, first-order lag of v and omega (< 0: the motor's)")
      ->capture_default_str();
  cmd->add_option("--duration", args->duration, "Simulated seconds per start")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--settle", args->settle, "Seconds at the start not scored")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return {cmd, [args] { return runKinematicCommand(*args); }};
}

}  // namespace zt::cli
