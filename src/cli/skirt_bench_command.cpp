// `zumotwin skirt-bench SKIRT.yaml [SKIRT2.yaml ...] --out DIR`: every skirt through every bench
// scenario (tools/skirt_bench.hpp), DIR/bench.csv + DIR/bench.md.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli/command.hpp"
#include "description/world_loader.hpp"
#include "tools/skirt_bench.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct SkirtBenchArgs {
  std::vector<std::string> skirts;
  std::string out;
  int trials = 20;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string scenario_dir = "worlds/skirt";
  std::vector<std::string> scenarios;
  int render_width = 1100;  // px for the whole arena (~1.5 mm/px); 0 = no renders
  std::string fidelity = "full";
  std::vector<std::string> sets;  // KEY=VALUE
};

int runSkirtBenchCommand(const SkirtBenchArgs& a) {
  tools::SkirtBenchOptions o;
  o.trials = a.trials;
  o.jobs = a.jobs;
  o.seed = a.seed;
  o.scenario_dir = a.scenario_dir;
  o.scenarios = a.scenarios;
  o.fidelity = a.fidelity;
  for (const std::string& s : a.sets) o.sets.push_back(desc::parseOverride(s));
  std::vector<fs::path> files(a.skirts.begin(), a.skirts.end());
  const tools::SkirtBenchRun run = tools::runSkirtBench(files, o);
  tools::writeSkirtBench(run, a.out, a.render_width);
  int failed = 0;
  for (const tools::SkirtTrialResult& r : run.rows) failed += r.ok ? 0 : 1;
  std::fprintf(stderr,
               "zumotwin: skirt-bench: %zu trials (%zu skirts) in %.1f s on %d thread(s) -> %s\n",
               run.rows.size(), run.skirts.size(), run.wall_time, run.jobs,
               (fs::path(a.out) / "bench.md").string().c_str());
  if (failed > 0)
    std::fprintf(stderr, "zumotwin: skirt-bench: %d trial(s) went non-finite\n", failed);
  return 0;
}

}  // namespace

Command addSkirtBenchCommand(CLI::App& app) {
  auto args = std::make_shared<SkirtBenchArgs>();
  CLI::App* cmd =
      app.add_subcommand("skirt-bench", "Skirt/wedge bench: extraction, lost pucks, stuck robots");
  cmd->add_option("skirts", args->skirts, "Skirt files (worlds/skirt/skirts/*.yaml)")->required();
  cmd->add_option("--out", args->out, "Output folder")->required();
  cmd->add_option("--trials", args->trials, "Seeded trials per skirt and scenario")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("-j,--jobs", args->jobs, "Threads (results do not depend on it)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Experiment seed")->capture_default_str();
  cmd->add_option("--scenario", args->scenarios, "Run only these scenarios (repeatable)");
  cmd->add_option("--render-width", args->render_width,
                  "Overhead renders of a typical success and failure per cell: px across the whole "
                  "arena; 0 = none")
      ->check(CLI::Range(0, 8000))
      ->capture_default_str();
  cmd->add_option("--scenario-dir", args->scenario_dir, "Folder of the scenario worlds")
      ->capture_default_str();
  cmd->add_option("--fidelity", args->fidelity,
                  "physics.fidelity of every scenario world (fast: docs/fidelity.md)")
      ->check(CLI::IsMember({"full", "fast"}))
      ->capture_default_str();
  cmd->add_option("--set", args->sets,
                  "KEY=VALUE override of every scenario world, after the bench's own (repeatable; "
                  "e.g. physics.fast.rate=200)");
  return {cmd, [args] { return runSkirtBenchCommand(*args); }};
}

}  // namespace zt::cli
