// `zumotwin run WORLD.yaml`: one trial to a folder of results.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "description/key_registry.hpp"
#include "description/unknowns.hpp"
#include "description/world_loader.hpp"
#include "experiment/files.hpp"
#include "experiment/trial.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string world;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
  std::string out;
  bool randomize = false;
  std::string randomize_names;  // comma-separated keys and groups; "" or "all" = every unknown
};

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, end - start);
    if (!name.empty() && name != "all") out.push_back(name);
    start = end + 1;
  }
  return out;
}

// --randomize: the register's unknowns drawn for this trial's (trial.seed, trial.index), less the
// keys --set names; they go before the --set overrides.
std::vector<desc::Override> drawnOverrides(const RunArgs& a,
                                           const std::vector<desc::Override>& sets) {
  std::vector<desc::Unknown> picked = desc::selectUnknowns(
      desc::loadUnknowns(desc::defaultUnknownsFile()), splitNames(a.randomize_names),
      "--randomize");
  std::erase_if(picked, [&](const desc::Unknown& u) {
    return std::any_of(sets.begin(), sets.end(), [&](const desc::Override& o) {
      return o.key == u.key || o.key == u.mirror;
    });
  });
  const desc::WorldDescription plain = desc::loadWorld(a.world, sets);
  return desc::randomizedOverrides(picked, plain.trial.seed, plain.trial.index);
}

int runTrialCommand(const RunArgs& a) {
  std::vector<desc::Override> overrides;
  for (const std::string& s : a.sets) overrides.push_back(desc::parseOverride(s));
  if (a.seed) overrides.push_back({"trial.seed", std::to_string(*a.seed)});
  std::vector<desc::Override> drawn;
  if (a.randomize) {
    drawn = drawnOverrides(a, overrides);
    overrides.insert(overrides.begin(), drawn.begin(), drawn.end());
  }
  const desc::WorldDescription world = desc::loadWorld(a.world, overrides);
  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(a.world).stem() : fs::path(a.out);
  if (a.randomize) {
    // The draws as a profile of world keys, so the trial can be repeated without --randomize.
    std::string text = "# zumotwin run --randomize: the unknowns drawn for this trial\n";
    for (const desc::Override& o : drawn) text += o.key + ": " + o.value + "\n";
    fs::create_directories(out);
    exp::writeFileAtomically(out / "randomized.yaml", text);
  }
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
  CLI::Option* randomize = cmd->add_option("--randomize", args->randomize_names,
                  "Draw the register's unknowns (worlds/calibration/unknowns.yaml) from their "
                  "ranges for this trial's seed and index: all of them, or the keys and groups "
                  "given (comma-separated); --set keys keep their values")
      ->expected(0, 1);
  return {cmd, [args, randomize] {
            args->randomize = randomize->count() > 0;
            return runTrialCommand(*args);
          }};
}

}  // namespace zt::cli
