#pragma once
// `zumotwin bench`: real-time factor (simulated s per wall s, one thread) of whole trials with
// robots driving (wander), beside a bare Bullet loop over the same bodies that replays the same
// belt speeds step by step (phys::Mode::Bare: no materials, health, traction, sensors, controllers
// or motors). The ratio full/bare is the cost of our layer.
#include <filesystem>
#include <ostream>
#include <vector>

namespace zt::exp {

struct BenchCase {
  int robots = 4;
  int pucks = 40;
};

struct BenchRow {
  BenchCase scene;
  double sim_seconds = 0.0;
  double full_rtf = 0.0;  // simulated s per wall s
  double bare_rtf = 0.0;
  double overhead = 0.0;  // full wall time / bare wall time
  double us_per_step = 0.0;
};

std::vector<BenchRow> runBenchmark(const std::filesystem::path& world_file,
                                   const std::vector<BenchCase>& cases, double sim_seconds);
void printBenchTable(std::ostream& out, const std::vector<BenchRow>& rows);

}  // namespace zt::exp
