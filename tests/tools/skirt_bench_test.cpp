// The skirt bench on a few seeded trials: it must tell a wedge from a round skirt, a skirt that
// lets pucks under from one that does not, and give the same rows on any thread count.
#include "tools/skirt_bench.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace zt::tools {
namespace {

namespace fs = std::filesystem;

fs::path skirtFile(const std::string& name) {
  return fs::path(ZT_SOURCE_ROOT) / "worlds/skirt/skirts" / (name + ".yaml");
}

SkirtBenchRun bench(const std::vector<std::string>& skirts, const std::string& scenario, int trials,
                    int jobs = 2) {
  SkirtBenchOptions o;
  o.trials = trials;
  o.jobs = jobs;
  o.scenario_dir = fs::path(ZT_SOURCE_ROOT) / "worlds/skirt";
  o.scenarios = {scenario};
  std::vector<fs::path> files;
  for (const std::string& s : skirts) files.push_back(skirtFile(s));
  return runSkirtBench(files, o);
}

int successes(const SkirtBenchRun& run, const std::string& skirt) {
  int n = 0;
  for (const SkirtTrialResult& r : run.rows) n += (r.skirt == skirt && r.success) ? 1 : 0;
  return n;
}

double meanWallDistance(const SkirtBenchRun& run, const std::string& skirt) {
  double sum = 0.0;
  int n = 0;
  for (const SkirtTrialResult& r : run.rows) {
    if (r.skirt != skirt || r.escaped > 0 || r.wall_distance < 0) continue;
    sum += r.wall_distance;
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

// worlds/skirt/README.md documents 0 of 20 (seed 1) at the 0.03 m criterion: one drive-in, turn
// and back-out pass lifts a flush corner puck only a couple of millimetres off the wall (1.8 mm
// mean of 20), but it does lift it, where the round skirt leaves it where it was (0.1 mm).
TEST(SkirtBench, DefaultSkirtFreesACornerPuckInTheDocumentedShare) {
  const SkirtBenchRun run = bench({"default", "nowedge"}, "corner", 6);
  EXPECT_EQ(successes(run, "default"), 0);
  EXPECT_EQ(successes(run, "nowedge"), 0);
  const double flush = 0.0159;  // m, the puck's centre against a wall
  EXPECT_GT(meanWallDistance(run, "default") - flush, 0.001);
  EXPECT_LT(meanWallDistance(run, "nowedge") - flush, 0.0005);
  for (const SkirtTrialResult& r : run.rows) {
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.lost, 0);
  }
}

TEST(SkirtBench, DefaultWedgeFreesWallPucksTheRoundSkirtCannot) {
  const SkirtBenchRun run = bench({"default", "nowedge"}, "wall", 6);
  EXPECT_GE(successes(run, "default"), 2);  // 6 of 20 (30 %) in worlds/skirt/README.md
  EXPECT_EQ(successes(run, "nowedge"), 0);
  for (const SkirtTrialResult& r : run.rows) {
    if (r.success) {
      EXPECT_GT(r.time_to_extract, 0.0);
      EXPECT_LT(r.time_to_extract, r.sim_time);
      EXPECT_GE(r.wall_distance, kExtractWallDistance);
    }
  }
}

TEST(SkirtBench, ClearanceAboveThePuckLosesItUnderTheSkirt) {
  const SkirtBenchRun run = bench({"default", "highclearance"}, "clearance", 4);
  EXPECT_EQ(successes(run, "default"), 4);
  EXPECT_EQ(successes(run, "highclearance"), 0);
  for (const SkirtTrialResult& r : run.rows) {
    if (r.skirt == "highclearance") {
      EXPECT_EQ(r.passed_under, 1) << r.trial;  // the robot drove over it
    } else {
      EXPECT_EQ(r.passed_under, 0);
    }
  }
}

TEST(SkirtBench, RowsDoNotDependOnTheThreadCount) {
  const SkirtBenchRun one = bench({"default", "apex90"}, "wedge", 3, 1);
  const SkirtBenchRun two = bench({"default", "apex90"}, "wedge", 3, 2);
  const fs::path a = fs::temp_directory_path() / ("zt_sb_a_" + std::to_string(::getpid()));
  const fs::path b = fs::temp_directory_path() / ("zt_sb_b_" + std::to_string(::getpid()));
  writeSkirtBench(one, a);
  writeSkirtBench(two, b);
  std::ifstream fa(a / "bench.csv"), fb(b / "bench.csv");
  const std::string ta((std::istreambuf_iterator<char>(fa)), {}),
      tb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_EQ(ta, tb);
  EXPECT_EQ(std::count(ta.begin(), ta.end(), '\n'), 1 + 6);
  EXPECT_TRUE(fs::exists(a / "bench.md"));
  EXPECT_FALSE(fs::exists(a / "bench.csv.part"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(SkirtBench, RendersATypicalSuccessAndFailurePerCell) {
  const SkirtBenchRun run = bench({"default"}, "wall", 3);
  const fs::path dir = fs::temp_directory_path() / ("zt_sb_r_" + std::to_string(::getpid()));
  writeSkirtBench(run, dir, 300);
  int successes_seen = 0;
  for (const SkirtTrialResult& r : run.rows) successes_seen += r.success ? 1 : 0;
  EXPECT_EQ(fs::exists(dir / "renders/wall_default_success.png"), successes_seen > 0);
  EXPECT_EQ(fs::exists(dir / "renders/wall_default_failure.png"), successes_seen < 3);
  std::ifstream md(dir / "bench.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("](renders/wall_default_"), std::string::npos);
  fs::remove_all(dir);
}

struct Exit {
  int code;
  std::string err;
};

Exit zumotwin(const std::string& args) {
  const fs::path err_file =
      fs::temp_directory_path() / ("zt_skirt_err_" + std::to_string(::getpid()));
  const int status = std::system(
      (std::string(ZUMOTWIN_EXE) + " " + args + " >/dev/null 2>" + err_file.string()).c_str());
  std::ifstream in(err_file);
  std::string err((std::istreambuf_iterator<char>(in)), {});
  fs::remove(err_file);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, err};
}

// --set reaches every scenario world after the bench's own overrides (fast's rate, say), and
// bench.md says it was given.
TEST(SkirtBench, SetOverridesEveryScenarioWorld) {
  SkirtBenchOptions o;
  o.trials = 1;
  o.scenario_dir = fs::path(ZT_SOURCE_ROOT) / "worlds/skirt";
  o.scenarios = {"wall", "pinned"};
  o.fidelity = "fast";
  o.sets = {desc::parseOverride("physics.fast.rate=150")};
  const SkirtBenchRun run = runSkirtBench({skirtFile("default")}, o);
  ASSERT_EQ(run.worlds.size(), 2u);
  for (const desc::WorldDescription& w : run.worlds) EXPECT_DOUBLE_EQ(w.physics.rate, 150.0);
  o.sets.clear();
  for (const desc::WorldDescription& w : runSkirtBench({skirtFile("default")}, o).worlds)
    EXPECT_DOUBLE_EQ(w.physics.rate, desc::FastPhysicsDef{}.rate);  // fast's own rate
  const fs::path dir = fs::temp_directory_path() / ("zt_sb_set_" + std::to_string(::getpid()));
  writeSkirtBench(run, dir, 0);
  std::ifstream md(dir / "bench.md");
  const std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("physics.fidelity fast, --set physics.fast.rate=150,"), std::string::npos)
      << text.substr(0, 300);
  fs::remove_all(dir);
}

TEST(SkirtCli, BadSkirtParametersExitWithCode2AndOneLine) {
  const fs::path dir = fs::temp_directory_path() / ("zt_skirt_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::vector<std::pair<std::string, std::string>> cases{
      {"radius: -0.05\n", "radius"},
      {"apex_distance: 0.06\n", "apex_distance"},
      {"clearance: 0.04\n", "clearance"}};
  for (const auto& [text, field] : cases) {
    const fs::path f = dir / (field + ".yaml");
    std::ofstream(f) << text;
    for (const std::string& cmd :
         {"skirt " + f.string() + " --out " + (dir / "out").string(),
          "skirt-bench " + f.string() + " --trials 1 --out " + (dir / "out").string()}) {
      const Exit e = zumotwin(cmd);
      EXPECT_EQ(e.code, 2) << cmd << "\n" << e.err;
      EXPECT_EQ(e.err.rfind("zumotwin: " + f.string() + ": " + field + ": ", 0), 0u) << e.err;
      EXPECT_EQ(std::count(e.err.begin(), e.err.end(), '\n'), 1) << e.err;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "bench.csv"));
  fs::remove_all(dir);
}

TEST(SkirtCli, SkirtCommandWritesMeshesAndALoadableUrdf) {
  const fs::path dir = fs::temp_directory_path() / ("zt_skirt_cmd_" + std::to_string(::getpid()));
  const Exit e = zumotwin("skirt " + skirtFile("apex90").string() + " --out " + dir.string());
  EXPECT_EQ(e.code, 0) << e.err;
  for (const char* f :
       {"skirt.obj", "skirt_plate.obj", "skirt_collision_0.obj", "zumo32u4_apex90.urdf"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream obj(dir / "skirt.obj");
  std::string first;
  std::getline(obj, first);
  EXPECT_EQ(first.rfind("# Foam skirt band", 0), 0u) << first;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace zt::tools
