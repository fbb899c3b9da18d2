// The experiment runner on tiny real trials (1 robot, 1 s) and on hand-written run folders.
#include "experiment/runner.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "experiment/files.hpp"
#include "test_experiment.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;
using test::scratch;
using test::slurp;
using test::tinyExperiment;
using test::writeFile;

RunnerOptions quiet(const fs::path& out, int jobs = 1) {
  RunnerOptions o;
  o.out = out;
  o.jobs = jobs;
  o.progress = false;
  return o;
}

// runs.csv without the columns that measure wall-clock time (they differ from run to run).
std::string runsCsvWithoutTimes(const fs::path& dir) {
  std::istringstream in(slurp(dir / "runs.csv"));
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsvLine(line);
    if (keep.empty()) {
      for (const std::string& name : f)
        keep.push_back(name != "run_wall_time_s" && name != "wall_time_s" &&
                       name != "real_time_factor");
    }
    for (std::size_t i = 0; i < f.size() && i < keep.size(); ++i)
      if (keep[i]) out += f[i] + ",";
    out += "\n";
  }
  return out;
}

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Runner, RunIdsAndSeedsAreStable) {
  EXPECT_EQ(runId(3, 7, 10, 30), "c003-t07");
  EXPECT_EQ(runId(12, 0, 4096, 3), "c0012-t00");
  EXPECT_EQ(runId(0, 123, 5, 200), "c000-t123");
  EXPECT_EQ(runSeed(1, 3, 7), deriveSeed(1, 3, 7, "trial"));
  EXPECT_EQ(runSeed(1, 3, 7),
            17277439462846230390ULL);  // golden: changing it changes every experiment's runs
  EXPECT_NE(runSeed(1, 3, 7), runSeed(1, 7, 3));
}

TEST(Runner, ConditionsAreTheCartesianProductWithTheFirstKeySlowest) {
  desc::ExperimentDescription e;
  e.grid = {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
  const std::vector<Condition> c = conditions(e);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].values[0].value + c[0].values[1].value, "1x");
  EXPECT_EQ(c[2].values[0].value + c[2].values[1].value, "1z");
  EXPECT_EQ(c[3].values[0].value + c[3].values[1].value, "2x");
  EXPECT_EQ(c[5].index, 5);
  e.trials = 2;
  const std::vector<RunSpec> runs = plannedRuns(e);
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[3].id, "c001-t01");
  EXPECT_EQ(runs[3].seed, runSeed(1, 1, 1));
}

TEST(Runner, ACrossSweepsEachKeyThroughTheCentreAndListsTheCentreOnce) {
  desc::ExperimentDescription e;
  e.grid = {{"a", {"1", "2", "3"}}, {"b", {"x", "y"}}};
  e.cross = {{"a", "2"}, {"b", "y"}};
  const std::vector<Condition> c = conditions(e);
  std::vector<std::string> got;
  for (const Condition& k : c) got.push_back(k.values[0].value + k.values[1].value);
  EXPECT_EQ(got, (std::vector<std::string>{"2y", "1y", "3y", "2x"}));  // 1 + (3-1) + (2-1)
  EXPECT_EQ(c[3].index, 3);
  EXPECT_EQ(c[3].values[1].key, "b");
}

TEST(Runner, BadShardsAreInputErrors) {
  for (const char* s : {"3/3", "0/0", "-1/2", "1", "a/b", "1/"})
    EXPECT_THROW(parseShard(s), InputError) << s;
  EXPECT_EQ(parseShard("2/3").index, 2);
  EXPECT_EQ(parseShard("2/3").count, 3);
}

TEST(Runner, TinyExperimentRunsEndToEndAndEachCommandReproducesItsRun) {
  const fs::path dir = scratch("e2e");
  const desc::ExperimentDescription e = desc::loadExperiment(tinyExperiment(dir, 2, 2.0));
  const ExperimentResult r = runExperiment(e, quiet(dir / "out", 2));
  EXPECT_EQ(r.planned, 4);
  EXPECT_EQ(r.complete, 4);
  EXPECT_EQ(r.failed, 0);
  const std::string runs = slurp(dir / "out" / "runs.csv");
  EXPECT_EQ(lineCount(runs), 5) << runs;
  EXPECT_EQ(runs.rfind("run_id,condition,pucks.count,trial,seed,status,error,run_wall_time_s,", 0),
            0u)
      << runs;
  EXPECT_TRUE(fs::exists(dir / "out" / "aggregate.csv"));
  const fs::path run = dir / "out" / "runs" / "c001-t01";
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(summary["seed"].get<std::uint64_t>(), runSeed(7, 1, 1));
  EXPECT_EQ(summary["pucks"].size(), 3u);
  EXPECT_NEAR(summary["sim_time_s"].get<double>(), 2.0, 1e-9);

  // The written command, with another --out, gives the same final state.
  std::string cmd = slurp(run / "command");
  cmd.resize(cmd.rfind(" --out "));
  cmd.replace(0, cmd.find(" run "), ZUMOTWIN_EXE);
  const fs::path again = dir / "again";
  ASSERT_EQ(std::system((cmd + " --out " + again.string() + " 2>/dev/null").c_str()), 0) << cmd;
  EXPECT_EQ(nlohmann::json::parse(slurp(again / "summary.json"))["state_hash"],
            summary["state_hash"]);
}

TEST(Runner, AnExperimentsProfileReachesEveryRunAndItsCommand) {
  const fs::path dir = scratch("profile");
  writeFile(dir / "two_robots.yaml", "robots.count: 2\n");
  const desc::ExperimentDescription e =
      desc::loadExperiment(tinyExperiment(dir, 1, 0.5, "profile: two_robots.yaml\n"));
  const ExperimentResult r = runExperiment(e, quiet(dir / "out", 1));
  EXPECT_EQ(r.complete, 2);
  const fs::path run = dir / "out" / "runs" / "c001-t00";
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(summary["robots"].size(), 2u);
  std::string cmd = slurp(run / "command");
  EXPECT_NE(cmd.find(" --profile "), std::string::npos) << cmd;
  cmd.resize(cmd.rfind(" --out "));
  cmd.replace(0, cmd.find(" run "), ZUMOTWIN_EXE);
  const fs::path again = dir / "again";
  ASSERT_EQ(std::system((cmd + " --out " + again.string() + " 2>/dev/null").c_str()), 0) << cmd;
  EXPECT_EQ(nlohmann::json::parse(slurp(again / "summary.json"))["state_hash"],
            summary["state_hash"]);
}

TEST(Runner, ACrossExperimentRunsItsConditionsAndDrawsEachArm) {
  const fs::path dir = scratch("cross");
  writeFile(dir / "tiny_world.yaml", test::kTinyWorld);
  const desc::ExperimentDescription e = desc::loadExperiment(
      writeFile(dir / "cross.yaml",
                "world: tiny_world.yaml\ngrid:\n  pucks.count: [2, 3, 4]\n  robots.count: [1, 2]\n"
                "cross: {pucks.count: 3, robots.count: 1}\nseed: 7\nduration: 1\n"
                "set: {arena.field: worlds/fields/line/field.png, arena.eval: "
                "worlds/fields/line/eval.png}\n"));
  RunnerOptions o = quiet(dir / "out", 2);
  o.plotter = fs::path(ZT_SOURCE_ROOT) / "scripts" / "plot_experiment.py";
  const ExperimentResult r = runExperiment(e, o);
  EXPECT_EQ(r.planned, 4);  // the centre (3, 1), then pucks 2 and 4, then robots 2
  EXPECT_EQ(r.complete, 4);
  const auto exp = nlohmann::json::parse(slurp(dir / "out" / "experiment.json"));
  EXPECT_EQ(exp["cross"]["pucks.count"], "3");
  EXPECT_EQ(exp["conditions"].dump(), R"([["3","1"],["2","1"],["4","1"],["3","2"]])");
  EXPECT_TRUE(fs::exists(dir / "out" / "plots" / "cross_proportion_in_goal.png"));
}

// A sweep's example folder ships experiment.json and runs.csv only (no run folders, no
// aggregate.csv); its heatmap must still be redrawn from the final values in runs.csv.
TEST(Runner, AHeatmapIsRedrawnFromRunsCsvWithoutTheAggregate) {
  const fs::path dir = scratch("heatmap");
  writeFile(dir / "experiment.json",
            R"({"name": "tiny", "keys": ["a", "b"], "conditions": [["0","0"],["0","1"],["1","0"],)"
            R"(["1","1"]], "heatmap": {"x": "a", "y": "b", "metric": "proportion_in_goal"}})");
  writeFile(dir / "runs.csv",
            "run_id,condition,a,b,trial,seed,status,error,run_wall_time_s,proportion_in_goal\n"
            "c000-t00,0,0,0,0,1,ok,,1.0,0.1\nc001-t00,1,0,1,0,2,ok,,1.0,0.2\n"
            "c002-t00,2,1,0,0,3,failed,killed,1.0,\nc003-t00,3,1,1,0,4,ok,,1.0,0.4\n");
  const fs::path script = fs::path(ZT_SOURCE_ROOT) / "scripts" / "plot_experiment.py";
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + dir.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_TRUE(fs::exists(dir / "plots" / "heatmap_proportion_in_goal.png"));
}

TEST(Runner, OneAndTwoJobsGiveIdenticalRunsAndAggregate) {
  const fs::path dir = scratch("jobs");
  const desc::ExperimentDescription e = desc::loadExperiment(tinyExperiment(dir));
  runExperiment(e, quiet(dir / "j1", 1));
  runExperiment(e, quiet(dir / "j2", 2));
  EXPECT_EQ(runsCsvWithoutTimes(dir / "j1"), runsCsvWithoutTimes(dir / "j2"));
  EXPECT_EQ(slurp(dir / "j1" / "aggregate.csv"), slurp(dir / "j2" / "aggregate.csv"));
  EXPECT_NE(runsCsvWithoutTimes(dir / "j1").find("state_hash"), std::string::npos);
}

TEST(Runner, ARunKilledMidwayIsRedoneByResumeAndNothingElseIs) {
  const fs::path dir = scratch("kill");
  const desc::ExperimentDescription e = desc::loadExperiment(tinyExperiment(dir));
  RunnerOptions o = quiet(dir / "out");
  o.on_start = [](const RunSpec& r, pid_t pid) {
    if (r.id == "c000-t01") ::kill(pid, SIGKILL);
  };
  const ExperimentResult first = runExperiment(e, o);
  EXPECT_EQ(first.complete, 3);
  EXPECT_EQ(first.failed, 1);
  EXPECT_FALSE(fs::exists(dir / "out" / "runs" / "c000-t01"));  // nothing that looks complete
  EXPECT_TRUE(fs::exists(dir / "out" / "runs" / "c000-t01.part"));
  EXPECT_NE(slurp(dir / "out" / "runs.csv").find("c000-t01,0,2,1,"), std::string::npos);
  EXPECT_NE(slurp(dir / "out" / "runs.csv").find("killed by signal 9"), std::string::npos);

  o.on_start = nullptr;
  o.resume = true;
  const ExperimentResult second = runExperiment(e, o);
  EXPECT_EQ(second.ran, std::vector<std::string>{"c000-t01"});
  EXPECT_EQ(second.skipped, 3);
  EXPECT_TRUE(fs::exists(dir / "out" / "runs" / "c000-t01" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "runs" / "c000-t01.part"));
  EXPECT_EQ(slurp(dir / "out" / "runs.csv").find("failed"), std::string::npos);
}

TEST(Runner, ThreeShardsTogetherEqualTheUnshardedRun) {
  const fs::path dir = scratch("shards");
  const desc::ExperimentDescription e = desc::loadExperiment(tinyExperiment(dir, 3));
  runExperiment(e, quiet(dir / "whole"));
  std::set<std::string> union_ids;
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    RunnerOptions o = quiet(dir / "sharded");
    o.shard = {i, 3};
    const ExperimentResult r = runExperiment(e, o);
    total += r.ran.size();
    union_ids.insert(r.ran.begin(), r.ran.end());
  }
  EXPECT_EQ(total, 6u);
  EXPECT_EQ(union_ids.size(), 6u);
  EXPECT_FALSE(fs::exists(dir / "sharded" / "runs.csv"));  // shards do not aggregate
  aggregateExperiment(dir / "sharded", {});
  EXPECT_EQ(runsCsvWithoutTimes(dir / "sharded"), runsCsvWithoutTimes(dir / "whole"));
}

TEST(Runner, AFolderOfAnotherExperimentIsRefusedAndLeftAlone) {
  const fs::path dir = scratch("other");
  const desc::ExperimentDescription e = desc::loadExperiment(tinyExperiment(dir, 1));
  runExperiment(e, quiet(dir / "out"));
  const std::string before = slurp(dir / "out" / "experiment.json");
  const desc::ExperimentDescription other = desc::loadExperiment(
      writeFile(dir / "other.yaml", "world: tiny_world.yaml\ntrials: 1\nseed: 8\n"));
  EXPECT_THROW(runExperiment(other, quiet(dir / "out")), InputError);
  EXPECT_THROW(runExperiment(e, quiet(dir / "out")), InputError);  // results there, no --resume
  EXPECT_EQ(slurp(dir / "out" / "experiment.json"), before);
}

// Synthetic run folders with hand-written metrics: the aggregate of a known sample.
TEST(Runner, AggregateAveragesMetricsOverRunsWithTheirInterval) {
  const fs::path dir = scratch("synthetic");
  writeFile(
      dir / "experiment.json",
      R"({"keys": ["robots.count"], "conditions": [["1"], ["2"]], "base_seed": 1, "trials": 5})");
  const double finals[] = {1, 2, 3, 4, 5};
  for (int t = 0; t < 5; ++t) {
    const fs::path run = dir / "runs" / runId(0, t, 2, 5);
    writeFile(run / "run.json", R"({"run_wall_time_s": 1.5, "status": "ok"})");
    writeFile(run / "summary.json",
              "{\"pucks_in_goal\": " + std::to_string(static_cast<int>(finals[t])) +
                  ", \"state_hash\": \"00ff\", \"robots\": []}");
    writeFile(run / "metrics.csv", "time,pucks_in_goal,proportion_in_goal\n0,0,0\n1," +
                                       std::to_string(finals[t]) + ",0.5\n");
  }
  writeFile(dir / "runs" / "c001-t00" / "run.json", R"({"run_wall_time_s": 1, "status": "ok"})");
  writeFile(dir / "runs" / "c001-t00" / "summary.json", R"({"pucks_in_goal": 9})");
  writeFile(dir / "runs" / "c001-t00" / "metrics.csv",
            "time,pucks_in_goal,proportion_in_goal\n1,9,0.9\n");
  writeFile(dir / "runs" / "c001-t01.part" / "run.json",
            R"({"status": "failed", "error": "exit code 4"})");
  writeFile(dir / "runs" / "c001-t02.part" / "command", "a run still going\n");
  aggregateExperiment(dir, {});

  const std::string agg = slurp(dir / "aggregate.csv");
  EXPECT_EQ(
      agg,
      "condition,robots.count,time,n,pucks_in_goal_mean,pucks_in_goal_ci_low,pucks_in_goal_ci_high,"
      "proportion_in_goal_mean,proportion_in_goal_ci_low,proportion_in_goal_ci_high\n"
      "0,1,0,5,0,0,0,0,0,0\n"
      "0,1,1,5,3,1.036756839,4.963243161,0.5,0.5,0.5\n"
      "1,2,1,1,9,,,0.9,,\n");
  const std::string runs = slurp(dir / "runs.csv");
  EXPECT_EQ(lineCount(runs), 8) << runs;  // header, 5 + 1 complete, 1 failed; the running one not
  EXPECT_NE(
      runs.find("c001-t01,1,2,1," + std::to_string(runSeed(1, 1, 1)) + ",failed,exit code 4,"),
      std::string::npos)
      << runs;
  EXPECT_NE(runs.find(",pucks_in_goal,state_hash\n"), std::string::npos) << runs;
}

}  // namespace
}  // namespace zt::exp

namespace zt::exp {
namespace {

int zumotwinExit(const std::string& args) {
  const int status =
      std::system((std::string(ZUMOTWIN_EXE) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ExperimentCommand, BadInputsExitTwoAndLeaveTheFolderAlone) {
  const fs::path dir = test::scratch("cli");
  const std::string exp = tinyExperiment(dir, 1).string();
  const std::string out = (dir / "out").string();
  for (const char* shard : {"3/3", "0/0", "-1/2"})
    EXPECT_EQ(zumotwinExit("experiment " + exp + " --out " + out + " -q --shard " + shard), 2)
        << shard;
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(zumotwinExit(
                "experiment " +
                writeFile(dir / "bad.yaml", "world: tiny_world.yaml\ngrid: {robots.cuont: [1]}\n")
                    .string() +
                " --out " + out + " -q"),
            2);
  EXPECT_EQ(zumotwinExit("experiment " + exp + " --out " + out + " -q -j 2"), 0);
  const std::string before = test::slurp(dir / "out" / "experiment.json");
  const std::string other =
      writeFile(dir / "other.yaml", "world: tiny_world.yaml\nseed: 9\n").string();
  EXPECT_EQ(zumotwinExit("experiment " + other + " --out " + out + " -q --resume"), 2);
  EXPECT_EQ(test::slurp(dir / "out" / "experiment.json"), before);
  EXPECT_EQ(zumotwinExit("aggregate " + (dir / "nothing").string()), 2);
}

}  // namespace
}  // namespace zt::exp
