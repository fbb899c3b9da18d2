#pragma once
// `zumotwin bench`: real-time factor (simulated s per wall s, one thread) of whole trials with
// robots driving (wander), beside a bare Bullet loop over the same bodies that replays the same
// belt speeds step by step (phys::Mode::Bare: no materials, health, traction, sensors, controllers
// or motors). The ratio full/bare is the cost of our layer.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "description/world_loader.hpp"

namespace zt::tools {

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

// The Pixy's share: a trial of the world file's scene (4 robots, 40 pucks, the world's own
// controller: the paper's trial for worlds/line.yaml) with each camera mode. rtf is the whole
// trial's (physics, sensors, controllers); the camera cost per frame is the trial's own camera,
// timed where the robots call it.
struct CameraBenchRow {
  std::string mode;             // geometric or rendered
  double sim_seconds = 0.0;     // s
  double rtf = 0.0;             // simulated s per wall s, camera on
  double us_per_frame = 0.0;    // wall us per robot frame of the camera alone
  double rays_per_frame = 0.0;  // geometric: occlusion rays per frame
  double render_share = 0.0;    // rendered: frames actually rendered / frames asked
};

// `extra` overrides apply after the bench's own (scene size, duration), e.g. solver keys.
CameraBenchRow runCameraBenchmark(const std::filesystem::path& world_file, bool rendered,
                                  double sim_seconds,
                                  const std::vector<desc::Override>& extra = {});
void printCameraBenchTable(std::ostream& out, const std::vector<CameraBenchRow>& rows);

// Full against fast fidelity (physics.fidelity), the same scene and seed, taking turns a
// simulated second each so both see the same drift of the machine's speed.
struct FidelityBenchRow {
  std::string scene;         // e.g. "4 / 40 wander", "4 / 40 OC2 (geometric camera)"
  double sim_seconds = 0.0;  // s, per fidelity
  double full_rtf = 0.0;     // simulated s per wall s
  double fast_rtf = 0.0;
  double speedup = 0.0;  // full wall time / fast wall time
};

// The wander scenes of `cases`, then the world file's own trial (its controller, 4 robots / 40
// pucks, every sensor read as in the camera rows).
std::vector<FidelityBenchRow> runFidelityBenchmark(const std::filesystem::path& world_file,
                                                   const std::vector<BenchCase>& cases,
                                                   double sim_seconds,
                                                   const std::vector<desc::Override>& extra = {});
void printFidelityBenchTable(std::ostream& out, const std::vector<FidelityBenchRow>& rows);

std::vector<BenchRow> runBenchmark(const std::filesystem::path& world_file,
                                   const std::vector<BenchCase>& cases, double sim_seconds,
                                   const std::vector<desc::Override>& extra = {});
void printBenchTable(std::ostream& out, const std::vector<BenchRow>& rows);

}  // namespace zt::tools
