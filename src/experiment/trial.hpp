#pragma once
// One trial from a loaded world to files on disk:
//   DIR/trace.csv     poses of every robot and puck at trial.record_rate, written as the run goes
//   DIR/metrics.csv   pucks on the arena.eval goal at trial.metric_rate (only with arena.eval)
//   DIR/summary.json  final state, goal metric, the L's form (lshape.hpp), stuck counts, health
//                     figures, timing (last)
// Every file is written under a ".part" name and renamed when complete, so a killed run never
// leaves a folder that looks finished.
#include <cstdint>
#include <filesystem>
#include <string>

#include "description/world_description.hpp"

namespace zt::exp {

struct TrialResult {
  bool ok = true;
  std::string error;       // why the trial failed (NaN), empty when ok
  double sim_time = 0.0;   // s
  double wall_time = 0.0;  // s
  std::uint64_t state_hash = 0;
};

TrialResult runTrial(const desc::WorldDescription& world, const std::filesystem::path& out_dir);

}  // namespace zt::exp
