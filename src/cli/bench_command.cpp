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
  double duration = 20.0;  // s simulated per scene
};

int runBench(const BenchArgs& a) {
  const std::vector<exp::BenchCase> cases{{4, 40}, {16, 40}, {4, 200}};
  std::cout << "Real-time factor, one thread, " << a.duration
            << " s simulated per scene, robots wandering (" << a.world << ")\n\n";
  const auto rows = exp::runBenchmark(a.world, cases, a.duration);
  exp::printBenchTable(std::cout, rows);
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
  return {cmd, [args] { return runBench(*args); }};
}

}  // namespace zt::cli
