// Whole trials from world files, headless: determinism of the written trace and numerical health.
#include "experiment/trial.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "description/world_loader.hpp"
#include "experiment/lshape.hpp"
#include "support/published_line.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path outDir(const std::string& name) {
  return fs::temp_directory_path() / ("zt_trial_" + std::to_string(::getpid())) / name;
}

TEST(Trial, SameSeedGivesABitIdenticalTraceTwiceAndAfterAnotherTrial) {
  const auto world =
      zt::test::publishedLine({{"trial.duration", "6"}, {"trial.record_rate", "25"}});
  auto other = world;
  other.trial.seed = 1234;
  runTrial(world, outDir("a"));
  runTrial(other, outDir("other"));
  runTrial(world, outDir("b"));
  const std::string a = slurp(outDir("a") / "trace.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, slurp(outDir("b") / "trace.csv"));
  EXPECT_NE(a, slurp(outDir("other") / "trace.csv"));
}

TEST(Trial, MetricsCsvIsIdenticalForTheSameSeedAndSampledAtTheMetricRate) {
  const auto world = zt::test::publishedLine(
      {{"trial.duration", "4"}, {"trial.record_rate", "0"}, {"trial.metric_rate", "2"}});
  runTrial(world, outDir("metrics_a"));
  runTrial(world, outDir("metrics_b"));
  const std::string a = slurp(outDir("metrics_a") / "metrics.csv");
  EXPECT_EQ(a, slurp(outDir("metrics_b") / "metrics.csv"));
  std::istringstream lines(a);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "time,pucks_in_goal,pucks_wholly_in_goal,proportion_in_goal");
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 9);  // t = 0, 0.5, ..., 4 s
  const auto j = nlohmann::json::parse(std::ifstream(outDir("metrics_a") / "summary.json"));
  EXPECT_GE(j["pucks_in_goal"].get<int>(), j["pucks_wholly_in_goal"].get<int>());
  EXPECT_DOUBLE_EQ(j["proportion_in_goal"].get<double>(), j["pucks_in_goal"].get<int>() / 40.0);
}

TEST(Trial, SummaryGivesTheScreensActiveAreaOfTheWorld) {
  const auto world =
      zt::test::publishedLine({{"trial.duration", "0.004"}, {"trial.record_rate", "0"}});
  runTrial(world, outDir("arena_size"));
  const auto j = nlohmann::json::parse(std::ifstream(outDir("arena_size") / "summary.json"));
  EXPECT_DOUBLE_EQ(j["arena_width_m"].get<double>(), world.arena.width);
  EXPECT_DOUBLE_EQ(j["arena_height_m"].get<double>(), world.arena.height);
  EXPECT_GT(world.arena.width, world.arena.height);  // the 75-inch TV lies landscape
}

TEST(Trial, ControlLogHasOneRowPerRobotAndTickWithTheBranchTaken) {
  const auto world = zt::test::publishedLine(
      {{"trial.duration", "1"}, {"trial.record_rate", "0"}, {"trial.control_log", "true"}});
  runTrial(world, outDir("control"));
  std::istringstream lines(slurp(outDir("control") / "control.csv"));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line,
            "t,robot,left,centre,right,puck_left,robot_left,robot_right,branch,set_left,"
            "set_right");
  int rows = 0;
  int with_branch = 0;
  while (std::getline(lines, line)) {
    ++rows;
    if (line.find("veer") != std::string::npos || line.find("slow_forward") != std::string::npos)
      ++with_branch;
  }
  EXPECT_EQ(rows, 4 * 50);  // 4 robots x 50 ticks of 1 s at 50 Hz
  EXPECT_EQ(with_branch, rows) << "no recovery in the first second: every row is a veer";
  const auto off = zt::test::publishedLine({{"trial.duration", "0.1"}, {"trial.record_rate", "0"}});
  runTrial(off, outDir("control"));
  EXPECT_FALSE(fs::exists(outDir("control") / "control.csv"))
      << "off by default; a rerun clears it";
}

// A wandering robot reads no field sensor or camera, but its control log records what they would
// have read: the TV under it is lit, so its phototransistors read above zero.
TEST(Trial, TheControlLogRecordsSensorsTheControllerDoesNotRead) {
  const auto world = zt::test::publishedLine({{"robots.count", "1"},
                                              {"robots.controller", "{type: wander}"},
                                              {"trial.duration", "0.2"},
                                              {"trial.record_rate", "0"},
                                              {"trial.control_log", "true"}});
  runTrial(world, outDir("control_wander"));
  std::istringstream lines(slurp(outDir("control_wander") / "control.csv"));
  std::string line;
  std::getline(lines, line);
  int rows = 0, lit = 0;
  while (std::getline(lines, line)) {
    ++rows;
    std::istringstream cells(line);
    std::string t, robot, left, centre;
    std::getline(cells, t, ',');
    std::getline(cells, robot, ',');
    std::getline(cells, left, ',');
    std::getline(cells, centre, ',');
    if (std::stod(centre) > 0.0) ++lit;
  }
  EXPECT_EQ(rows, 10);  // 0.2 s at 50 Hz
  EXPECT_EQ(lit, rows);
}

TEST(Trial, WithoutAnEvalMaskThereIsNoMetricsCsv) {
  auto world = zt::test::publishedLine(
      {{"trial.duration", "1"}, {"trial.record_rate", "0"}, {"arena.eval", "\"\""}});
  runTrial(world, outDir("no_eval"));
  EXPECT_FALSE(fs::exists(outDir("no_eval") / "metrics.csv"));
  const auto j = nlohmann::json::parse(std::ifstream(outDir("no_eval") / "summary.json"));
  EXPECT_TRUE(j["pucks_in_goal"].is_null());
}

// The L field's shape file has one polyline: the summary measures the final pucks against it
// (experiment/lshape.hpp); the line field's shape is a segment, so there is nothing to measure.
TEST(Trial, SummaryMeasuresTheLsFormOnAnLFieldOnly) {
  const auto l = desc::loadWorld("worlds/lshape.yaml",
                                 {{"trial.duration", "0.004"}, {"trial.record_rate", "0"}});
  runTrial(l, outDir("lshape"));
  const auto j = nlohmann::json::parse(std::ifstream(outDir("lshape") / "summary.json"));
  std::vector<Vec2> pucks;
  for (const auto& p : j["pucks"]) pucks.push_back({p[0].get<double>(), p[1].get<double>()});
  const LShapeMeasures m = measureLShape(l.arena.field_shape, pucks);
  ASSERT_TRUE(m.interior_share && m.stroke_coverage);
  EXPECT_EQ(j["l_interior_share"].get<double>(), *m.interior_share);
  EXPECT_EQ(j["l_stroke_coverage"].get<double>(), *m.stroke_coverage);
  const auto line =
      zt::test::publishedLine({{"trial.duration", "0.004"}, {"trial.record_rate", "0"}});
  runTrial(line, outDir("line_form"));
  const auto k = nlohmann::json::parse(std::ifstream(outDir("line_form") / "summary.json"));
  EXPECT_TRUE(k["l_interior_share"].is_null());
  EXPECT_TRUE(k["l_stroke_coverage"].is_null());
}

TEST(Trial, CrowdedTrialStaysHealthy) {
  // A scaled-down stress world: 12 robots, 80 pucks, 20 s of wandering and pushing.
  const auto world = desc::loadWorld("worlds/stress_16x100.yaml", {{"robots.count", "12"},
                                                                   {"pucks.count", "80"},
                                                                   {"trial.duration", "20"},
                                                                   {"trial.record_rate", "0"}});
  const TrialResult r = runTrial(world, outDir("stress"));
  ASSERT_TRUE(r.ok) << r.error;
  const auto j = nlohmann::json::parse(std::ifstream(outDir("stress") / "summary.json"));
  EXPECT_EQ(j["nan_count"], 0);
  EXPECT_EQ(j["escaped_pucks"], 0);
  EXPECT_EQ(j["lifted_puck_fraction"], 0.0);  // the bricks stay in one layer
  EXPECT_EQ(j["pucks_lifted_at_end"], 0);
  // Bounds about twice what this trial measures (0.60 mm into the TV, 2.74 mm deepest contact):
  // no puck pressed into the TV, no body passing through another, and room for a compiler's drift.
  EXPECT_LT(j["max_puck_screen_penetration_m"].get<double>(), 0.0012);
  EXPECT_LT(j["max_penetration_m"].get<double>(), 0.005);
}

}  // namespace
}  // namespace zt::exp
