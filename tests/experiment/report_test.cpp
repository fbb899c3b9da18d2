// report.md from synthetic study folders with known numbers: the table rows and the verdicts.
#include "experiment/report.hpp"

#include <gtest/gtest.h>

#include <optional>

#include "experiment/runner.hpp"
#include "test_experiment.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;
using test::scratch;
using test::slurp;
using test::writeFile;

// A folder of `report` with one grid key; run (c, t) ends with pucks_in_goal = finals[c][t] and a
// proportion curve rising linearly to finals[c][t] / 40 at `rise` s (per condition), flat to 240 s.
void syntheticStudy(const fs::path& dir, const std::string& report, const std::string& key,
                    const std::vector<int>& values, const std::vector<std::vector<int>>& finals,
                    const std::vector<double>& rise) {
  std::string conds = "[";
  for (std::size_t c = 0; c < values.size(); ++c)
    conds += (c ? ", [\"" : "[\"") + std::to_string(values[c]) + "\"]";
  writeFile(dir / "experiment.json", R"({"name": ")" + report + R"(", "report": ")" + report +
                                         R"(", "keys": [")" + key + R"("], "conditions": )" +
                                         conds + R"(], "base_seed": 1})");
  for (std::size_t c = 0; c < values.size(); ++c) {
    for (std::size_t t = 0; t < finals[c].size(); ++t) {
      const fs::path run = dir / "runs" / runId(static_cast<int>(c), static_cast<int>(t), 10, 10);
      const int f = finals[c][t];
      writeFile(run / "run.json", R"({"run_wall_time_s": 1, "status": "ok"})");
      writeFile(run / "summary.json", "{\"pucks_in_goal\": " + std::to_string(f) +
                                          ", \"proportion_in_goal\": " + std::to_string(f / 40.0) +
                                          ", \"stuck_events\": 2}");
      std::string m = "time,proportion_in_goal\n";
      for (int s = 0; s <= 240; s += 10)
        m += std::to_string(s) + "," + std::to_string(std::min(1.0, s / rise[c]) * f / 40.0) + "\n";
      writeFile(run / "metrics.csv", m);
    }
  }
  aggregateExperiment(dir, {});
}

// A mask study of `cells` (puck mask, align mask), run (c, t) ending at finals[c][t]; a cross
// through `cross` when given.
void maskStudy(const fs::path& dir, const std::vector<std::pair<int, int>>& cells,
               const std::vector<std::vector<double>>& finals,
               std::optional<std::pair<int, int>> cross) {
  std::string conds = "[";
  for (std::size_t c = 0; c < cells.size(); ++c) {
    conds += (c ? ", [\"" : "[\"") + std::to_string(cells[c].first) + "\", \"" +
             std::to_string(cells[c].second) + "\"]";
    for (std::size_t t = 0; t < finals[c].size(); ++t) {
      const fs::path run = dir / "runs" / runId(static_cast<int>(c), static_cast<int>(t), 99, 9);
      writeFile(run / "run.json", R"({"run_wall_time_s": 1, "status": "ok"})");
      writeFile(run / "summary.json",
                "{\"proportion_in_goal\": " + std::to_string(finals[c][t]) + "}");
    }
  }
  const std::string cross_json =
      cross
          ? R"("cross": {"robots.controller.puck_mask": ")" + std::to_string(cross->first) +
                R"(", "robots.controller.align_mask": ")" + std::to_string(cross->second) + "\"}, "
          : "";
  writeFile(dir / "experiment.json",
            R"({"name": ")" + dir.filename().string() + R"(", "report": "masks", "keys":
                ["robots.controller.puck_mask", "robots.controller.align_mask"], )" +
                cross_json + R"("conditions": )" + conds + "], \"base_seed\": 1}");
  aggregateExperiment(dir, {});
}

TEST(Report, TableIAndClaimsFromKnownNumbers) {
  const fs::path dir = scratch("report");
  syntheticStudy(dir / "hardware", "hardware", "robots.count", {1, 2, 3, 4},
                 {{39, 36, 31, 38}, {40, 40, 40, 40}, {30, 31, 29, 30}, {10, 12, 11, 9}},
                 {200, 100, 100, 100});
  // 1 robot: high but slow; 2 and 4 faster; 8 better than 4, so "8-16 worse" does not hold.
  syntheticStudy(dir / "robots", "robots", "robots.count", {1, 2, 4, 8, 16},
                 {{38, 38}, {38, 38}, {36, 36}, {37, 37}, {20, 20}}, {200, 80, 60, 60, 60});
  writeReport({dir / "hardware", dir / "robots"}, dir / "report.md");
  const std::string r = slurp(dir / "report.md");
  // 1 robot: paper 39, 36, 31 (mean 35.3); twin 39, 36, 31, 38 -> mean 36.0, interval
  // contains 35.3.
  EXPECT_NE(r.find("| 1 | 39, 36, 31 | 35.3 | 39, 36, 31 | 36.0 | ["), std::string::npos) << r;
  EXPECT_NE(r.find("| 31-39 | 4 | 2.0 | yes |"), std::string::npos) << r;
  // 4 robots: paper 6, 40, 39 (mean 28.3) far above the twin's 9..12.
  EXPECT_NE(r.find("| 4 | 6, 40, 39 | 28.3 | 10, 12, 11 | 10.5 |"), std::string::npos) << r;
  EXPECT_NE(r.find("| 9-12 | 4 | 2.0 | **no: the twin disagrees** |"), std::string::npos) << r;
  EXPECT_NE(r.find("- 1 robot slow but high (final within 90 % of the best count's, and 2 or 4 "
                   "robots reach the "
                   "level sooner): **holds**"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("- 2-4 robots faster (both reach the level before 1 robot): **holds**"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("- 8-16 robots worse from interference (both final means below 4 robots' 95 "
                   "% interval): **does not hold**"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("### L shape and puck-sensing range\n\nNot measured"), std::string::npos) << r;
}

TEST(Report, ARandomisedTableIStudyIsComparedWithThePointStudy) {
  const fs::path dir = scratch("report-randomised");
  syntheticStudy(dir / "point", "hardware", "robots.count", {1}, {{30, 32, 34, 36}}, {100});
  syntheticStudy(dir / "randomised", "hardware", "robots.count", {1}, {{20, 30, 40, 36}}, {100});
  std::string exp = slurp(dir / "randomised" / "experiment.json");
  exp.insert(1, R"("randomize": "all", )");
  writeFile(dir / "randomised" / "experiment.json", exp);
  writeReport({dir / "point", dir / "randomised"}, dir / "report.md");
  const std::string r = slurp(dir / "report.md");
  EXPECT_NE(r.find("| Robots | paper trials | 1: point, defaults mean [95 %] | 5-95 % | paper "
                   "inside | 2: randomised (all), defaults mean [95 %] |"),
            std::string::npos)
      << r;
  // Point: 5-95 % of 30, 32, 34, 36 is 30.3-35.7, which holds the paper's 31 alone; randomised:
  // 21.5-39.4 holds 39, 36 and 31; its mean 31.5 is 1.5 below the point's 33.0.
  EXPECT_NE(r.find("| 1 | 39, 36, 31 | 33.0 ["), std::string::npos) << r;
  EXPECT_NE(r.find("] | 30-36 | 1 of 3 | 31.5 ["), std::string::npos) << r;
  EXPECT_NE(r.find("] | 22-39 | 3 of 3 | -1.5 ["), std::string::npos) << r;
  EXPECT_NE(r.find("| 2 | 40, 36, 40 | not run | | | not run | | | |"), std::string::npos) << r;
}

TEST(Report, OneTableIStudyHasNoSideBySideTable) {
  const fs::path dir = scratch("report-one-hardware");
  syntheticStudy(dir / "point", "hardware", "robots.count", {1}, {{30, 32, 34, 36}}, {100});
  writeReport({dir / "point"}, dir / "report.md");
  EXPECT_EQ(slurp(dir / "report.md").find("side by side"), std::string::npos);
}

}  // namespace
}  // namespace zt::exp

namespace zt::exp {
namespace {

// "Worse" means below 4 robots' 95 % interval, not merely below its mean: 8 robots at 29.5 of 40
// sit below the 4 robots' mean (31.0) but inside its interval, so the claim does not hold; at
// 11 of 40 they are far below it, and it holds.
TEST(Report, EightToSixteenWorseNeedsMeansBelowTheFourRobotInterval) {
  for (const bool far_below : {false, true}) {
    const fs::path dir = scratch(far_below ? "report-worse" : "report-noise");
    const std::vector<int> eight = far_below ? std::vector<int>{10, 12} : std::vector<int>{29, 30};
    syntheticStudy(dir / "robots", "robots", "robots.count", {1, 2, 4, 8, 16},
                   {{38, 38}, {36, 36}, {20, 36, 28, 40}, eight, {8, 8}}, {200, 80, 60, 60, 60});
    writeReport({dir / "robots"}, dir / "report.md");
    const std::string r = slurp(dir / "report.md");
    const std::string claim =
        "- 8-16 robots worse from interference (both final means below 4 robots' 95 % "
        "interval): ";
    EXPECT_NE(r.find(claim + (far_below ? "**holds**" : "**does not hold**")), std::string::npos)
        << r;
    EXPECT_NE(r.find("| 4 | 0.78 | ["), std::string::npos) << r;
  }
}

TEST(Report, RecoveryAfterRepositioningAndTheMaskRank) {
  const fs::path dir = scratch("report2");
  // Perturbation: 0.8 before 50 s, 0.2 right after, back to 0.78 at the end.
  const fs::path p = dir / "perturbation";
  writeFile(p / "experiment.json",
            R"({"name": "perturbation", "report": "perturbation", "keys": [], "conditions": [[]],
                "base_seed": 1, "set": {"trial.reposition_pucks_at": "50"}})");
  for (int t = 0; t < 2; ++t) {
    const fs::path run = p / "runs" / runId(0, t, 1, 2);
    writeFile(run / "run.json", R"({"run_wall_time_s": 1, "status": "ok"})");
    writeFile(run / "summary.json", "{}");
    writeFile(run / "metrics.csv",
              "time,proportion_in_goal\n0,0\n49,0.8\n50,0.2\n51,0.2\n100,0.5\n150,0.78\n");
  }
  aggregateExperiment(p, {});
  // Masks: 3 x 3 cells of puck_mask {12, 13, 14} x align_mask {17, 18, 19}; (13, 18) second best.
  const fs::path m = dir / "masks";
  std::vector<std::pair<int, int>> cells;
  std::vector<std::vector<double>> finals;
  for (int pm : {12, 13, 14}) {
    for (int am : {17, 18, 19}) {
      const double v = pm == 14 && am == 19   ? 0.9
                       : pm == 13 && am == 18 ? 0.8
                                              : 0.1 * static_cast<double>(cells.size());
      cells.push_back({pm, am});
      finals.push_back({v});
    }
  }
  maskStudy(m, cells, finals, std::nullopt);
  writeReport({p, m}, dir / "report.md");
  const std::string r = slurp(dir / "report.md");
  EXPECT_NE(
      r.find(
          "just before the repositioning at 50 s: 0.80; lowest in the 2 s after: 0.20; at the end "
          "(150 s): 0.78."),
      std::string::npos)
      << r;
  EXPECT_NE(r.find("then ends at >= 90 % of its level before): **holds**"), std::string::npos) << r;
  EXPECT_NE(r.find("cells finished 9 of 9, 1 trial each. (13, 18): rank 2 of 9 at 0.80; 1 higher, "
                   "0 tied."),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("Best cells (PUCK_MASK, ALIGN_MASK): (14, 19) 0.90 (n 1), (13, 18) 0.80 (n 1), "
                   "(14, 18) 0.70 (n 1),"),
            std::string::npos)
      << r;
  // Puck mask 12 averages 0.1, 13 0.53, 14 0.73 over the three align masks.
  EXPECT_NE(r.find("Averaged over every ALIGN_MASK, PUCK_MASK 13 ranks 2 of 3 (0.53; best 14 at "
                   "0.73); averaged over every PUCK_MASK, ALIGN_MASK 18 ranks "),
            std::string::npos)
      << r;
  // Bit value 4 (R >= L >= C) is set in puck masks 12, 13 and 14, 1 only in 13, 2 only in 14.
  EXPECT_NE(r.find("| 1 | R >= C >= L | 0.53 | 0.42 |"), std::string::npos) << r;
  EXPECT_NE(r.find("| 4 | R >= L >= C | 0.46 | - |"), std::string::npos) << r;
  // top 5 % of 9 cells = the best one only
  EXPECT_NE(r.find("(rank within the top 5 % of cells): **does not hold**"), std::string::npos)
      << r;
  EXPECT_EQ(r.find("The cells are the cross"), std::string::npos) << r;
}

TEST(Report, ACrossOfMasksRanksThePapersPairAlongEachArm) {
  const fs::path m = scratch("report_cross") / "masks";
  // The cross through (13, 18) of puck_mask {12, 13, 14} x align_mask {17, 18, 19}.
  maskStudy(m, {{13, 18}, {12, 18}, {14, 18}, {13, 17}, {13, 19}},
            {{0.5}, {0.7}, {0.2}, {0.3}, {0.4}}, std::pair{13, 18});
  writeReport({m}, m / "report.md");
  const std::string r = slurp(m / "report.md");
  EXPECT_NE(r.find("(13, 18): rank 2 of 5 at 0.50; 1 higher, 0 tied."), std::string::npos) << r;
  // Along the arms: of the puck masks at align 18 only 13 (0.5) has bit value 1, not 12 (0.7)
  // or 14 (0.2); of the align masks at puck 13, 17 (0.3) and 19 (0.4) have it, 18 (0.5) not.
  EXPECT_NE(r.find("(each mask along its own arm)"), std::string::npos) << r;
  EXPECT_EQ(r.find("Averaged over every"), std::string::npos) << "a cross has no full rows";
  EXPECT_NE(r.find("| 1 | R >= C >= L | 0.50 | 0.45 | 0.35 | 0.50 |"), std::string::npos) << r;
  EXPECT_NE(r.find("PUCK_MASK 13 ranks 2 of 3 puck masks at ALIGN_MASK 18; ALIGN_MASK 18 ranks 1 "
                   "of 3 align masks at PUCK_MASK 13."),
            std::string::npos)
      << r;
}

// A cross through (13, 5): (13, 18) sits on its align arm (puck mask 13), not on its puck arm
// (align mask 5), and the order bits are taken along the arms through (13, 5).
TEST(Report, ACrossThroughAnotherPairRanksThePapersPairOnTheArmThatHoldsIt) {
  const fs::path m = scratch("report_cross_other") / "masks";
  maskStudy(m, {{13, 5}, {12, 5}, {14, 5}, {13, 18}, {13, 19}}, {{0.3}, {0.6}, {0.1}, {0.5}, {0.7}},
            std::pair{13, 5});
  writeReport({m}, m / "report.md");
  const std::string r = slurp(m / "report.md");
  EXPECT_NE(r.find("The cells are the cross through (13, 5) (`cross:`), not the whole grid: "
                   "(13, 18) is not among the puck masks at ALIGN_MASK 5; ALIGN_MASK 18 ranks 2 "
                   "of 3 align masks at PUCK_MASK 13."),
            std::string::npos)
      << r;
  // Bit value 1 along the puck arm (align 5): 13 (0.3) with it, 12 (0.6) and 14 (0.1) without;
  // along the align arm (puck 13): 5 (0.3) and 19 (0.7) with it, 18 (0.5) without.
  EXPECT_NE(r.find("| 1 | R >= C >= L | 0.30 | 0.35 | 0.50 | 0.50 |"), std::string::npos) << r;
}

}  // namespace
}  // namespace zt::exp

namespace zt::exp {
namespace {

// Final proportions come in steps of 1/40, so cells tie; the paper's pair takes the best rank of
// its tie whatever order the cells are listed in, and every mask folder given is reported.
TEST(Report, TiedMaskCellsShareTheBestRankOfTheirTie) {
  const fs::path dir = scratch("report_ties");
  maskStudy(dir / "masks-a", {{12, 18}, {13, 18}, {14, 18}, {13, 17}},
            {{0.5, 0.5}, {0.5}, {0.7, 0.9}, {0.5}}, std::nullopt);
  maskStudy(dir / "masks-b", {{13, 18}, {12, 18}}, {{0.1}, {0.2}}, std::nullopt);
  writeReport({dir / "masks-a", dir / "masks-b"}, dir / "report.md");
  const std::string r = slurp(dir / "report.md");
  EXPECT_NE(r.find("(masks-a): cells finished 4 of 4, 1-2 trials each. (13, 18): rank 2 of 4 at "
                   "0.50; 1 higher, 2 tied."),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("(masks-b): cells finished 2 of 2, 1 trial each. (13, 18): rank 2 of 2"),
            std::string::npos)
      << r;
  // (12, 18): 0.5 and 0.5; (14, 18): 0.7 and 0.9, 0.02 of squares over 2 degrees of freedom.
  EXPECT_NE(r.find("pooled standard deviation of 0.10 (2 cells with 2 or more trials)"),
            std::string::npos)
      << r;
  EXPECT_EQ(r.find("pooled standard deviation", r.find("(masks-b)")), std::string::npos)
      << "one trial per cell: no scatter to pool";
}

TEST(Report, EmbedsFinalStateRendersWithTheirRunsCondition) {
  const fs::path dir = scratch("report3");
  syntheticStudy(dir / "lshape", "lshape", "camera.puck_range", {1, 2, 3},
                 {{10, 12}, {8, 9}, {2, 3}}, {100, 100, 100});
  const std::string run = runId(1, 0, 3, 2);
  writeFile(dir / "lshape" / "renders" / run / "overhead_240.png", "png bytes");
  writeFile(dir / "lshape" / "renders" / ".c002-t00.part" / "overhead_240.png", "unfinished");
  writeReport({dir / "lshape"}, dir / "report.md");
  const std::string r = slurp(dir / "report.md");
  EXPECT_NE(r.find("Final states: see below."), std::string::npos) << r;
  EXPECT_NE(r.find("## Final states"), std::string::npos) << r;
  EXPECT_NE(r.find("![" + run + "](lshape/renders/" + run + "/overhead_240.png)"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("*lshape, run " + run + ", camera.puck_range = 2, overhead_240*"),
            std::string::npos)
      << r;
  EXPECT_EQ(r.find(".part"), std::string::npos) << r;  // an interrupted render is not shown
}

TEST(Report, WithoutRendersItSaysHowToMakeThem) {
  const fs::path dir = scratch("report4");
  syntheticStudy(dir / "lshape", "lshape", "camera.puck_range", {1, 2, 3}, {{10}, {8}, {2}},
                 {100, 100, 100});
  writeReport({dir / "lshape"}, dir / "report.md");
  const std::string r = slurp(dir / "report.md");
  EXPECT_NE(r.find("scripts/render-final.sh"), std::string::npos) << r;
  EXPECT_EQ(r.find("## Final states"), std::string::npos) << r;
  EXPECT_NE(r.find("Interior malformed at the longest range: not judged"), std::string::npos) << r;
}

// An L study at puck ranges 0.138, 0.173 and 0.726 m whose run (c, t) ends with an interior
// share of interior[c][t], a stroke coverage of 0.3 and half its pucks in the goal.
fs::path lshapeStudy(const fs::path& dir, const std::vector<std::vector<double>>& interior) {
  writeFile(dir / "experiment.json",
            R"({"name": "lshape", "report": "lshape", "keys": ["camera.puck_range"],
                "conditions": [["0.138"], ["0.173"], ["0.726"]], "base_seed": 1})");
  for (std::size_t c = 0; c < interior.size(); ++c) {
    for (std::size_t t = 0; t < interior[c].size(); ++t) {
      const fs::path run = dir / "runs" / runId(static_cast<int>(c), static_cast<int>(t), 3, 3);
      writeFile(run / "run.json", R"({"run_wall_time_s": 1, "status": "ok"})");
      writeFile(run / "summary.json",
                "{\"proportion_in_goal\": 0.5, \"l_stroke_coverage\": 0.3, "
                "\"l_interior_share\": " +
                    std::to_string(interior[c][t]) + "}");
    }
  }
  aggregateExperiment(dir, {});
  return dir;
}

std::string reportOf(const fs::path& study) {
  writeReport({study}, study / "report.md");
  return slurp(study / "report.md");
}

TEST(Report, TheInteriorIsMalformedWhenTheLongestRangesMeanShareLiesAboveTheMiddlesInterval) {
  // 0.173 m: 0.05 [-0.07, 0.17] (t = 4.30 at 2 degrees of freedom, sd 0.05); 0.726 m: 0.55.
  const std::string r = reportOf(
      lshapeStudy(scratch("report5"), {{0.0, 0.0, 0.0}, {0.05, 0.1, 0.0}, {0.5, 0.6, 0.55}}));
  EXPECT_NE(r.find("| puck range (m) | interior share, mean | 95 % interval | stroke coverage, "
                   "mean | 95 % interval | n |"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("| 0.726 | 0.55 | [0.43, 0.67] | 0.30 | [0.30, 0.30] | 3 |"), std::string::npos)
      << r;
  EXPECT_NE(r.find("above the middle range's interval): **holds** (0.726 m: 0.55, 0.173 m: 0.05 "
                   "[-0.07, 0.17])."),
            std::string::npos)
      << r;
}

TEST(Report, TheInteriorIsNotMalformedWhenTheLongestRangesMeanLiesInsideTheMiddlesInterval) {
  // 0.726 m's mean 0.12 is above 0.173 m's mean 0.05 but inside its interval [-0.07, 0.17].
  const std::string r = reportOf(
      lshapeStudy(scratch("report6"), {{0.0, 0.0, 0.0}, {0.05, 0.1, 0.0}, {0.1, 0.15, 0.1}}));
  EXPECT_NE(r.find("interval): **does not hold** (0.726 m: 0.12, 0.173 m: 0.05"), std::string::npos)
      << r;
  EXPECT_EQ(r.find("not judged"), std::string::npos) << r;
}

TEST(Report, AStudyWithoutTheInteriorColumnIsNotJudgedAndSaysToReRunIt) {
  const fs::path dir = scratch("report7");
  syntheticStudy(dir / "lshape", "lshape", "camera.puck_range", {1, 2, 3}, {{10}, {8}, {2}},
                 {100, 100, 100});
  const std::string r = reportOf(dir / "lshape");
  EXPECT_NE(r.find("- Interior malformed at the longest range: not judged (runs.csv has no "
                   "l_interior_share"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("re-run the study to get it: zumotwin experiment"), std::string::npos) << r;
  EXPECT_EQ(r.find("interior share, mean"), std::string::npos) << "no table without the column";
  EXPECT_EQ(r.find("interior.md"), std::string::npos) << r;
}

}  // namespace
}  // namespace zt::exp
