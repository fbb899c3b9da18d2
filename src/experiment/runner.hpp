#pragma once
// The experiment runner: an ExperimentDescription becomes conditions (the cartesian product of its
// grid, first key slowest; or, with `cross:`, one-at-a-time sweeps through a centre), each
// condition `trials` runs, each run one `zumotwin run` in a child process so a crash stays
// contained. Layout of the output folder DIR:
//   DIR/experiment.json       what was run (hash of the experiment and base world, grid, seeds)
//   DIR/runs/<id>.part/       a run in progress, killed or failed (error.txt says why)
//   DIR/runs/<id>/            a complete run: summary.json, metrics.csv, command, run.json
//   DIR/runs.csv, DIR/aggregate.csv, DIR/plots/*.png   written by aggregateExperiment()
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "description/experiment_description.hpp"

namespace zt::exp {

struct Condition {
  int index = 0;
  std::vector<desc::Override> values;  // one per grid key, in grid order
};

struct RunSpec {
  std::string id;  // "c003-t07": condition and trial, zero-padded so ids sort in run order
  int condition = 0;
  int trial = 0;
  std::uint64_t seed = 0;                 // trial.seed of the run
  std::vector<desc::Override> overrides;  // profile:, set:, duration, grid, trial.seed, trial.index
};

std::vector<Condition> conditions(const desc::ExperimentDescription& e);
std::string runId(int condition, int trial, int condition_count, int trial_count);
// deriveSeed(base seed, condition, trial, "trial").
std::uint64_t runSeed(std::uint64_t base_seed, int condition, int trial);
// Every run in id order; `trials` replaces the file's trial count when > 0.
std::vector<RunSpec> plannedRuns(const desc::ExperimentDescription& e, int trials = 0);
// The `zumotwin run` command line that reproduces a run, shell-quoted.
std::string runCommand(const desc::ExperimentDescription& e, const RunSpec& run,
                       const std::filesystem::path& run_dir);

struct Shard {
  int index = 0;  // I of "I/N"
  int count = 1;  // N
};
// "I/N" with 0 <= I < N; anything else is InputError("--shard", text, ...).
Shard parseShard(const std::string& text);

// FNV-1a of the experiment file and the base world file: one experiment per output folder.
std::uint64_t experimentHash(const desc::ExperimentDescription& e);

struct RunnerOptions {
  std::filesystem::path out;
  int jobs = 0;    // parallel child processes; 0 = hardware cores
  int trials = 0;  // > 0 replaces the experiment's trials per condition
  bool resume = false;
  Shard shard;
  bool progress = true;           // progress bar on stderr
  std::filesystem::path plotter;  // scripts/plot_experiment.py; empty = no plots
  // Called in the parent right after a run's child starts (tests kill it to simulate a crash).
  std::function<void(const RunSpec&, pid_t)> on_start;
};

struct ExperimentResult {
  int planned = 0;   // runs in this shard
  int skipped = 0;   // already complete (resume)
  int complete = 0;  // finished now
  int failed = 0;
  std::vector<std::string> ran;  // ids started now, in start order
};

// Throws InputError(DIR, ...) when DIR holds another experiment, or results of this one without
// --resume; nothing is overwritten then. Aggregates and plots at the end unless sharded.
ExperimentResult runExperiment(const desc::ExperimentDescription& e, const RunnerOptions& options);

// runs.csv and aggregate.csv from whatever complete and failed runs DIR holds, then plots when a
// plotter is given. Throws InputError when DIR is not an experiment folder.
void aggregateExperiment(const std::filesystem::path& dir, const std::filesystem::path& plotter);

}  // namespace zt::exp
