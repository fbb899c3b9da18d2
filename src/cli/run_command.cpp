// `zumotwin run WORLD.yaml`: one trial to a folder of results.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "description/key_registry.hpp"
#include "description/world_loader.hpp"
#include "experiment/trial.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string world;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
  std::string out;
};

int runTrialCommand(const RunArgs& a) {
  std::vector<desc::Override> overrides;
  for (const std::string& s : a.sets) overrides.push_back(desc::parseOverride(s));
  if (a.seed) overrides.push_back({"trial.seed", std::to_string(*a.seed)});
  const desc::WorldDescription world = desc::loadWorld(a.world, overrides);
  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(a.world).stem() : fs::path(a.out);
  const exp::TrialResult r = exp::runTrial(world, out);
  std::fprintf(stderr, "zumotwin: %s: %.1f s simulated in %.2f s (%.1fx real time) -> %s\n",
               a.world.c_str(), r.sim_time, r.wall_time,
               r.wall_time > 0 ? r.sim_time / r.wall_time : 0.0, out.string().c_str());
  if (!r.ok) {
    std::fprintf(stderr, "zumotwin: %s: trial failed: %s\n", a.world.c_str(), r.error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run one trial of a world file");
  cmd->add_option("world", args->world, "World file (worlds/*.yaml)")->required();
  cmd->add_option("--seed", args->seed, "Trial seed (overrides trial.seed)");
  cmd->add_option("--set", args->sets, "KEY=VALUE override, VALUE parsed as YAML (repeatable)");
  cmd->add_option("--out", args->out, "Output folder (default out/<world name>)");
  return {cmd, [args] { return runTrialCommand(*args); }};
}

}  // namespace zt::cli
