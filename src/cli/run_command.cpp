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
#include "experiment/trial.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct RunArgs {
  WorldOptions world;
  std::string out;
};

int runTrialCommand(const RunArgs& a) {
  const desc::WorldDescription world = loadWorld(a.world);
  const std::string& file = a.world.world;
  const fs::path out = a.out.empty() ? fs::path("out") / fs::path(file).stem() : fs::path(a.out);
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
