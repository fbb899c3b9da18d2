// `zumotwin experiment EXP.yaml` (a sweep of trials in parallel child processes, resumable and
// shardable) and `zumotwin aggregate DIR` (runs.csv, aggregate.csv and plots from a folder, e.g.
// after the shards of a cluster job finished).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "description/experiment_description.hpp"
#include "description/profile.hpp"
#include "experiment/runner.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct ExperimentArgs {
  std::string file;
  std::string out;
  int jobs = 0;
  int trials = 0;
  bool resume = false;
  std::string shard = "0/1";
  bool quiet = false;
  bool no_plots = false;
  bool allow_outside_range = false;
  std::string profile;  // replaces the file's profile: ("" = keep it)
};

// scripts/plot_experiment.py next to the binary's source tree, or in the source root it was built
// from.
fs::path plotScript() {
  const fs::path rel = fs::path("scripts") / "plot_experiment.py";
  if (fs::exists(rel)) return fs::absolute(rel);
  return sourceRoot() / rel;
}

int runExperimentCommand(const ExperimentArgs& a) {
  const exp::Shard shard = exp::parseShard(a.shard);
  if (a.jobs < 0)
    throw InputError("--jobs", std::to_string(a.jobs),
                     "a number of processes >= 1 (0 = all cores)");
  desc::ExperimentDescription e = desc::loadExperiment(a.file);
  if (!a.profile.empty()) {  // one study file, run with several profiles (published, calibrated)
    e.profile = fs::absolute(a.profile);
    e.profile_keys = desc::loadProfile(e.profile);
  }
  if (!a.allow_outside_range) checkProfileRanges(e.profile_keys);
  exp::RunnerOptions o;
  o.out = a.out.empty() ? fs::path("out") / e.name : fs::path(a.out);
  o.jobs = a.jobs;
  o.trials = a.trials;
  o.resume = a.resume;
  o.shard = shard;
  o.progress = !a.quiet;
  if (!a.no_plots) o.plotter = plotScript();
  const exp::ExperimentResult r = exp::runExperiment(e, o);
  std::fprintf(stderr,
               "zumotwin: %s: %d runs in this shard: %d complete now, %d skipped (complete), %d "
               "failed -> %s\n",
               a.file.c_str(), r.planned, r.complete, r.skipped, r.failed, o.out.string().c_str());
  if (shard.count > 1) {
    std::fprintf(stderr, "zumotwin: shard %d/%d done; merge with `zumotwin aggregate %s`\n",
                 shard.index, shard.count, o.out.string().c_str());
  }
  return r.failed > 0 ? 1 : 0;
}

}  // namespace

Command addExperimentCommand(CLI::App& app) {
  auto args = std::make_shared<ExperimentArgs>();
  CLI::App* cmd =
      app.add_subcommand("experiment", "Run an experiment file: a grid of conditions x trials");
  cmd->add_option("experiment", args->file, "Experiment file (worlds/experiments/*.yaml)")
      ->required();
  cmd->add_option("--out", args->out, "Output folder (default out/<experiment name>)");
  cmd->add_option("-j,--jobs", args->jobs,
                  "Runs in parallel, one process each (default: all cores)");
  cmd->add_option("--trials", args->trials, "Trials per condition (replaces the file's trials)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", args->resume, "Keep complete runs in --out, redo the rest");
  cmd->add_option("--shard", args->shard,
                  "I/N: run only every N-th run from the I-th (cluster jobs)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar");
  cmd->add_flag("--allow-outside-range", args->allow_outside_range,
                "Let the experiment's profile set unknowns outside their register ranges");
  cmd->add_option("--profile", args->profile,
                  "Profile file every run gets before the file's set: (replaces its profile:)");
  cmd->add_flag("--no-plots", args->no_plots,
                "Write runs.csv and aggregate.csv but no plots (programs that run many small "
                "experiments)");
  return {cmd, [args] { return runExperimentCommand(*args); }};
}

Command addAggregateCommand(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "aggregate", "Write runs.csv, aggregate.csv and plots of an experiment folder");
  cmd->add_option("dir", *dir, "Experiment output folder")->required();
  return {cmd, [dir] {
            exp::aggregateExperiment(*dir, plotScript());
            return 0;
          }};
}

}  // namespace zt::cli
