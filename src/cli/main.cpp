// zumotwin: the command line. Exit codes: 0 success, 2 bad input (one line naming the file, the
// field and what was expected), 1 internal error or a failed trial.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "description/key_registry.hpp"
#include "description/world_loader.hpp"
#include "experiment/bench.hpp"
#include "experiment/trial.hpp"

namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string world;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
  std::string out;
};

struct BenchArgs {
  std::string world = "worlds/line.yaml";
  double duration = 20.0;  // s simulated per scene
};

int runCommand(const RunArgs& a) {
  std::vector<zt::desc::Override> overrides;
  for (const std::string& s : a.sets) overrides.push_back(zt::desc::parseOverride(s));
  if (a.seed) overrides.push_back({"trial.seed", std::to_string(*a.seed)});
  const zt::desc::WorldDescription world = zt::desc::loadWorld(a.world, overrides);
  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(a.world).stem() : fs::path(a.out);
  const zt::exp::TrialResult r = zt::exp::runTrial(world, out);
  std::fprintf(stderr, "zumotwin: %s: %.1f s simulated in %.2f s (%.1fx real time) -> %s\n",
               a.world.c_str(), r.sim_time, r.wall_time,
               r.wall_time > 0 ? r.sim_time / r.wall_time : 0.0, out.string().c_str());
  if (!r.ok) {
    std::fprintf(stderr, "zumotwin: %s: trial failed: %s\n", a.world.c_str(), r.error.c_str());
    return 1;
  }
  return 0;
}

int listCommand() {
  std::printf("%-38s %-7s %-8s %-26s %s\n", "key", "type", "unit", "default", "meaning");
  for (const auto& k : zt::desc::worldKeys()) {
    std::printf("%-38s %-7s %-8s %-26s %s\n", k.key.c_str(), k.type.c_str(), k.unit.c_str(),
                k.default_value.c_str(), k.meaning.c_str());
  }
  return 0;
}

int benchCommand(const BenchArgs& a) {
  const std::vector<zt::exp::BenchCase> cases{{4, 40}, {16, 40}, {4, 200}};
  std::cout << "Real-time factor, one thread, " << a.duration
            << " s simulated per scene, robots wandering (" << a.world << ")\n\n";
  const auto rows = zt::exp::runBenchmark(a.world, cases, a.duration);
  zt::exp::printBenchTable(std::cout, rows);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"zumotwin: a 3-D rigid-body digital twin of a Zumo 32U4 swarm on a TV"};
  app.require_subcommand(1);

  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run one trial of a world file");
  run_cmd->add_option("world", run.world, "World file (worlds/*.yaml)")->required();
  run_cmd->add_option("--seed", run.seed, "Trial seed (overrides trial.seed)");
  run_cmd->add_option("--set", run.sets, "KEY=VALUE override, VALUE parsed as YAML (repeatable)");
  run_cmd->add_option("--out", run.out, "Output folder (default out/<world name>)");

  app.add_subcommand("list", "Print every world key with its unit, default and meaning");

  BenchArgs bench;
  CLI::App* bench_cmd = app.add_subcommand("bench", "Real-time factor vs a bare Bullet loop");
  bench_cmd->add_option("--world", bench.world, "Base world file")->capture_default_str();
  bench_cmd->add_option("--duration", bench.duration, "Simulated seconds per scene")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "zumotwin: command line: %s: see `zumotwin --help`\n", e.what());
    return 2;
  }

  try {
    if (*run_cmd) return runCommand(run);
    if (app.got_subcommand("list")) return listCommand();
    if (*bench_cmd) return benchCommand(bench);
  } catch (const zt::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "zumotwin: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}
