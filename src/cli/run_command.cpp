// `zumotwin run WORLD.yaml`: one trial to a folder of results.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "experiment/files.hpp"
#include "experiment/trial.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  WorldOptions world;
  std::string out;
};

// --randomize's draws as a profile of world keys (randomized.yaml), so the trial can be repeated
// without --randomize.
void writeDraws(const std::vector<desc::Override>& overrides, const fs::path& out) {
  std::string text;
  for (const desc::Override& o : overrides)
    if (o.source == "--randomize") text += o.key + ": " + o.value + "\n";
  if (text.empty()) return;
  fs::create_directories(out);
  exp::writeFileAtomically(out / "randomized.yaml",
                           "# zumotwin run --randomize: the unknowns drawn for this trial\n" + text);
}

int runTrialCommand(const RunArgs& a) {
  const std::vector<desc::Override> overrides = worldOverrides(a.world);
  const desc::WorldDescription world = desc::loadWorld(a.world.world, overrides);
  const std::string& file = a.world.world;
  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(file).stem() : fs::path(a.out);
  writeDraws(overrides, out);
  const exp::TrialResult r = exp::runTrial(world, out);
  std::fprintf(stderr, "zumotwin: %s: %.1f s simulated in %.2f s (%.1fx real time) -> %s\n",
               file.c_str(), r.sim_time, r.wall_time,
               r.wall_time > 0 ? r.sim_time / r.wall_time : 0.0, out.string().c_str());
  if (!r.ok) {
    std::fprintf(stderr, "zumotwin: %s: trial failed: %s\n", file.c_str(), r.error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run one trial of a world file");
  addWorldOptions(cmd, args->world);
  cmd->add_option("--out", args->out, "Output folder (default out/<world name>)");
  return {cmd, [args] { return runTrialCommand(*args); }};
}

}  // namespace zt::cli
