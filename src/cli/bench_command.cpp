// `zumotwin bench`: the physics real-time-factor table against a bare Bullet loop.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "tools/bench.hpp"

namespace zt::cli {
namespace {

struct BenchArgs {
  WorldOptions world;              // its overrides apply after the bench's own
  double duration = 20.0;          // s simulated per scene
  double rendered_duration = 2.0;  // s simulated with the rendered camera (0 = skip)
  bool fidelity_only = false;      // only the full-against-fast table
};

void printFidelity(const BenchArgs& a, const std::vector<tools::BenchCase>& cases,
                   const std::vector<desc::Override>& extra) {
  std::cout << "physics.fidelity full against fast, one thread, " << a.duration
            << " s simulated per scene, same seed, a simulated second each in turn ("
            << a.world.world << ")\n\n";
  tools::printFidelityBenchTable(
      std::cout, tools::runFidelityBenchmark(a.world.world, cases, a.duration, extra));
}

int runBench(const BenchArgs& a) {
  const std::vector<desc::Override> extra = worldOverrides(a.world);
  const std::string& world = a.world.world;
  const std::vector<tools::BenchCase> cases{{4, 40}, {16, 40}, {4, 200}};
  if (a.fidelity_only) {
    printFidelity(a, cases, extra);
    return 0;
  }
  std::cout << "Real-time factor, one thread, " << a.duration
            << " s simulated per scene, robots wandering (" << world << ")\n";
  if (!a.world.profile.empty()) std::cout << "  --profile " << a.world.profile << "\n";
  for (const std::string& s : a.world.sets) std::cout << "  --set " << s << "\n";
  if (a.world.seed) std::cout << "  --seed " << *a.world.seed << "\n";
  std::cout << "\n";
  const auto rows = tools::runBenchmark(world, cases, a.duration, extra);
  tools::printBenchTable(std::cout, rows);
  std::cout << "\nPixy camera, 4 robots / 40 pucks at 50 Hz, the world's own controller (" << world
            << ")\n\n";
  std::vector<tools::CameraBenchRow> cams{
      tools::runCameraBenchmark(world, false, a.duration, extra)};
  if (a.rendered_duration > 0)
    cams.push_back(tools::runCameraBenchmark(world, true, a.rendered_duration, extra));
  tools::printCameraBenchTable(std::cout, cams);
  std::cout << "\n";
  printFidelity(a, cases, extra);
  return 0;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Real-time factor vs a bare Bullet loop");
  args->world.world = "worlds/line.yaml";
  addWorldOptions(cmd, args->world, WorldArg::kFlag);
  cmd->add_option("--duration", args->duration, "Simulated seconds per scene")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--rendered-duration", args->rendered_duration,
                  "Simulated seconds with the rendered camera (0 = skip)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--fidelity-only", args->fidelity_only,
                "Only the physics.fidelity full-against-fast table");
  return {cmd, [args] { return runBench(*args); }};
}

}  // namespace zt::cli
