#pragma once
// `zumotwin skirt-bench`: the situations where a skirt must free pucks (issue 6), run for one or
// more skirts over many seeded trials with a randomised approach.
//
// Each scenario is a small world file worlds/skirt/<name>.yaml (runnable on its own with `zumotwin
// run`: it holds the nominal layout and manoeuvre) plus a row of skirtScenarios(): its pass
// criterion and how the approach is randomised. Per trial, robot 0's start is rotated about the
// target by U(-angle_spread, angle_spread), shifted sideways by U(-offset_spread, offset_spread)
// and given an approach speed U{speed_min..speed_max}, all from deriveSeed(seed, trial, robot,
// "approach"); the manoeuvre is then scripted (scripted controller) for that approach:
//   drive in  at the approach speed until the skirt front should reach the target, plus push_time
//   turn      in place by turn_angle (0: no turn) toward the side the pucks lie on after the
//             drive-in (found by running the trial up to the turn first)
//   back out  reverse at the approach speed for back_out seconds, then stop and settle
// Trials run in parallel (std::thread); results do not depend on the thread count.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "description/world_description.hpp"
#include "description/world_loader.hpp"

namespace zt::tools {

enum class SkirtCriterion {
  Extract,  // every puck ends >= kExtractWallDistance from every wall, none under a skirt or
            // escaped
  Free,     // every puck ends clear of every skirt by >= kFreeGap, none under a skirt
  NotLost,  // no puck centre is ever inside a skirt outline (sampled at control ticks)
  NoLock,   // no robot is stuck (see kStuckWindow) while commanded
};
const char* criterionText(SkirtCriterion c);

// m, puck centre from every wall: a flush 4x4 brick's centre is at 0.016 m, so its edge is then
// >= 14 mm (about three foam boards) off the wall, clearly no longer against it. The paper's
// placement margin (items >= 5 cm from the boundary, §IV-B) is stricter; bench.md reports the mean
// final distance, so both readings are possible.
inline constexpr double kExtractWallDistance = 0.03;
inline constexpr double kFreeGap = 0.01;         // m, between a puck's edge and every skirt outline
inline constexpr double kStuckWindow = 1.0;      // s without moving while commanded = stuck
inline constexpr double kStuckDistance = 0.005;  // m, "moving": more than this ...
inline constexpr double kStuckTurn = 0.05;       // rad, ... or more than this turn in the window
inline constexpr double kSettleTime = 0.5;       // s, stopped before the end state is judged
// Nominal speed model for scripting (the robot's own calibration, control/params.hpp): belt speed
// at setSpeeds 400 and the skid-steer yaw share.
inline constexpr double kFullSpeed = 0.65;  // m/s, docs/hardware.md §3, §15
inline constexpr int kTurnSpeed = 150;      // setSpeeds, per track during the in-place turn

struct SkirtScenario {
  std::string name;  // "corner": world file worlds/skirt/corner.yaml
  SkirtCriterion criterion = SkirtCriterion::Extract;
  std::string what;            // one line for the report
  double angle_spread = 0.0;   // rad
  double offset_spread = 0.0;  // m
  int speed_min = 150;         // setSpeeds
  int speed_max = 250;         // setSpeeds
  bool both_drive = false;     // robot 1 drives at robot 0 too (its own random approach)
  bool other_idle = false;     // robot 1 stands still (motors off)
  double push_time = 0.3;      // s, drive-in time beyond the nominal first contact
  double push_distance = 0.0;  // m, extra drive-in distance at the approach speed
  double turn_angle = 0.0;     // rad
  double back_out = 0.6;       // s
};
const std::vector<SkirtScenario>& skirtScenarios();

struct SkirtTrialResult {
  std::string skirt;
  std::string scenario;
  int trial = 0;
  bool ok = true;  // false: the physics went non-finite (counted as a failure)
  bool success = false;
  int pucks = 0;
  int pucks_extracted = 0;       // Extract: pucks >= kExtractWallDistance from walls at the end
  double time_to_extract = -1;   // s, from the start until the criterion held for good; -1 = never
  double wall_distance = 0.0;    // m, nearest puck centre to a wall at the end (0: no pucks)
  int lost = 0;                  // pucks whose centre ends inside a skirt outline
  int passed_under = 0;          // pucks whose centre was inside a skirt outline at some tick
  int escaped = 0;               // pucks that left the screen (over or through a wall)
  bool stuck = false;            // some robot did not move for kStuckWindow while commanded
  double approach_angle = 0.0;   // rad, rotation of the approach about the target
  double approach_offset = 0.0;  // m
  int approach_speed = 0;        // setSpeeds
  double sim_time = 0.0;         // s
};

// The world one trial runs: the driving robots at their randomised approach starts with their
// manoeuvre scripts (robots.controller_per_robot), trial.index = trial, no trace, trial.duration to
// the end of the settle time. Build a sim::World from it to replay (or render) the trial.
struct SkirtTrialSetup {
  desc::WorldDescription world;
  double approach_angle = 0.0;   // rad
  double approach_offset = 0.0;  // m
  int approach_speed = 0;        // setSpeeds
};
SkirtTrialSetup skirtTrialWorld(const desc::WorldDescription& world, const SkirtScenario& scenario,
                                int trial);

// One trial. `world` is the scenario's world loaded with the skirt under test (robots.skirt set);
// trial.seed is the experiment seed.
SkirtTrialResult runSkirtTrial(const desc::WorldDescription& world, const SkirtScenario& scenario,
                               int trial);

struct SkirtBenchOptions {
  int trials = 20;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::filesystem::path scenario_dir = "worlds/skirt";
  std::vector<std::string> scenarios;  // names to run; empty = all
  std::string fidelity = "full";       // physics.fidelity of every scenario world
  std::vector<desc::Override> sets;    // --set: applied to every scenario world after the above
};

struct SkirtBenchRun {
  std::vector<std::string> skirts;  // skirt names, in the order given
  std::vector<std::string> skirt_files;
  std::vector<SkirtTrialResult> rows;  // skirt-major, then scenario, then trial
  // The scenario worlds with each skirt (skirt-major, then scenario) and the scenarios run, to
  // rebuild any trial (skirtTrialWorld) for renders.
  std::vector<desc::WorldDescription> worlds;
  std::vector<const SkirtScenario*> scenarios;
  double wall_time = 0.0;  // s
  int jobs = 1;
  int trials = 0;
  std::uint64_t seed = 1;
  std::string fidelity = "full";
  std::vector<desc::Override> sets;
};

// Throws InputError for a bad skirt or scenario file.
SkirtBenchRun runSkirtBench(const std::vector<std::filesystem::path>& skirt_files,
                            const SkirtBenchOptions& options);

// DIR/bench.csv (one row per trial, identical for any thread count) and DIR/bench.md (skirt x
// scenario tables), each written as .part and renamed. With render_width > 0 also
// DIR/renders/<scenario>_<skirt>_{success,failure}.png: the overhead view (render/) of the first
// successful and the first failed trial of every cell, start and end side by side, cropped to
// where the bodies were, render_width px for the whole arena (linked from bench.md).
void writeSkirtBench(const SkirtBenchRun& run, const std::filesystem::path& out_dir,
                     int render_width = 0);

}  // namespace zt::tools
