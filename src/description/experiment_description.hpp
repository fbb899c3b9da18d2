#pragma once
// An experiment file (worlds/experiments/*.yaml) as plain data: which world, which overrides vary
// (the grid), how many trials each condition gets, and what to plot. Read by experiment_loader.cpp;
// the runner (experiment/runner.hpp) turns it into runs.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "description/world_loader.hpp"

namespace zt::desc {

// One varied world key: a dotted key exactly as `zumotwin run --set` takes it, and its values as
// YAML text ("8", "0.173", "[1, 2]").
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

// A heatmap of one metric's final value over two grid keys (the paper's mask sweep).
struct HeatmapDef {
  std::string x;       // grid key on the x axis
  std::string y;       // grid key on the y axis
  std::string metric;  // metrics.csv column, e.g. proportion_in_goal
};

struct ExperimentDescription {
  std::string file;             // the experiment file, for error messages
  std::string name;             // default: the file's stem
  std::string report;           // which paper study it reproduces (robots, lshape, perturbation,
                                // hardware, masks) or "" for none; `zumotwin report` reads it
  std::filesystem::path world;  // base world, resolved relative to the experiment file
  // `profile:` (optional): a profile file (profile.hpp) every run gets before `set:`, resolved
  // relative to the experiment file; "" = none.
  std::filesystem::path profile;
  std::vector<Override> profile_keys;  // its keys, read once
  std::vector<Override> fixed;         // `set:` overrides every run gets, in file order
  std::vector<GridAxis> grid;          // in file order; conditions are their cartesian product
  // `cross:` (optional): one value per grid key, the centre of a one-at-a-time sweep. Conditions
  // are then the centre, and each grid key's other values with every other key at the centre,
  // in grid order: 1 + sum(n_k - 1) conditions instead of prod(n_k).
  std::vector<Override> cross;
  int trials = 1;                  // runs per condition
  std::uint64_t seed = 1;          // base seed: run seeds are derived from it, condition and trial
  std::optional<double> duration;  // s, overrides trial.duration when given
  std::vector<std::string> plots;  // metrics.csv columns drawn over time (default: all)
  std::optional<HeatmapDef> heatmap;
};

// Every grid key must be a world key (the table `zumotwin list` prints) and every value must load
// with the base world; errors are InputErrors naming the experiment file and the field
// (e.g. "grid.robots.count[2]").
ExperimentDescription loadExperiment(const std::filesystem::path& file);

}  // namespace zt::desc
