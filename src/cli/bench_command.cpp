// `zumotwin bench`: the physics real-time-factor table against a bare Bullet loop.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "experiment/bench.hpp"

namespace zt::cli {
namespace {

struct BenchArgs {
  std::string world = "worlds/line.yaml";
  double duration = 20.0;          // s simulated per scene
  double rendered_duration = 2.0;  // s simulated with the rendered camera (0 = skip)
  std::vector<std::string> sets;   // KEY=VALUE world overrides, applied after the bench's own
  bool fidelity_only = false;      // only the full-against-fast table
};

void printFidelity(const BenchArgs& a, const std::vector<exp::BenchCase>& cases,
                   const std::vector<desc::Override>& extra) {
  std::cout << "physics.fidelity full against fast, one thread, " << a.duration
            << " s simulated per scene, same seed, a simulated second each in turn (" << a.world
            << ")\n\n";
  exp::printFidelityBenchTable(std::cout,
                               exp::runFidelityBenchmark(a.world, cases, a.duration, extra));
}

int runBench(const BenchArgs& a) {
  std::vector<desc::Override> extra;
  for (const std::string& s : a.sets) extra.push_back(desc::parseOverride(s));
  const std::vector<exp::BenchCase> cases{{4, 40}, {16, 40}, {4, 200}};
  if (a.fidelity_only) {
    printFidelity(a, cases, extra);
    return 0;
  }
  std::cout << "Real-time factor, one thread, " << a.duration
            << " s simulated per scene, robots wandering (" << a.world << ")\n";
  for (const std::string& s : a.sets) std::cout << "  --set " << s << "\n";
  std::cout << "\n";
  const auto rows = exp::runBenchmark(a.world, cases, a.duration, extra);
  exp::printBenchTable(std::cout, rows);
  std::cout << "\nPixy camera, 4 robots / 40 pucks at 50 Hz, the world's own controller ("
            << a.world << ")\n\n";
  std::vector<exp::CameraBenchRow> cams{exp::runCameraBenchmark(a.world, false, a.duration, extra)};
  if (a.rendered_duration > 0)
    cams.push_back(exp::runCameraBenchmark(a.world, true, a.rendered_duration, extra));
  exp::printCameraBenchTable(std::cout, cams);
  std::cout << "\n";
  printFidelity(a, cases, extra);
  return 0;
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Real-time factor vs a bare Bullet loop");
  cmd->add_option("--world", args->world, "Base world file")->capture_default_str();
  cmd->add_option("--duration", args->duration, "Simulated seconds per scene")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--rendered-duration", args->rendered_duration,
                  "Simulated seconds with the rendered camera (0 = skip)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--set", args->sets,
                  "KEY=VALUE world override after the bench's own, VALUE parsed as YAML "
                  "(repeatable), e.g. physics.solver_iterations=20");
  cmd->add_flag("--fidelity-only", args->fidelity_only,
                "Only the physics.fidelity full-against-fast table");
  return {cmd, [args] { return runBench(*args); }};
}

}  // namespace zt::cli
