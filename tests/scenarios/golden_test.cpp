// Golden results: the default trial (worlds/line.yaml as shipped), the same with the published
// profile, and a few runs of the example report (docs/example-report/) end where
// tests/data/golden/results.json says, bit for bit. A change of behaviour, a compiler or a library
// version that moves them fails here; a deliberate change reruns scripts/regenerate-golden.sh and
// the new values show in review.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "description/experiment_description.hpp"
#include "description/profile.hpp"
#include "description/world_loader.hpp"
#include "experiment/files.hpp"
#include "experiment/runner.hpp"
#include "experiment/trial.hpp"
#include "support/published_line.hpp"

namespace zt::exp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kGolden = fs::path(ZT_TEST_DATA) / "golden" / "results.json";

// The default trial's summary values pinned besides its state hash: the final counts.
const char* const kCounts[] = {"pucks_in_goal", "pucks_wholly_in_goal", "escaped_pucks",
                               "stuck_events",  "recovery_episodes",    "steps"};
// Example-report runs: short ones of three studies (1 robot, 4 robots with the paper's masks and
// with a cross centre), 3-5 s each, and one 240 s run of study 4 (1 robot, about 10 s), whose
// report README.md quotes (tests/docs/test_doc_figures.py).
const std::pair<const char*, const char*> kReportRuns[] = {{"robots", "c000-t01"},
                                                           {"masks", "c0000-t00"},
                                                           {"masks-cross", "c000-t01"},
                                                           {"hardware", "c000-t00"}};

// ZT_GOLDEN_WRITE=1 (scripts/regenerate-golden.sh): write what was measured instead of comparing.
bool regenerating() {
  const char* v = std::getenv("ZT_GOLDEN_WRITE");
  return v && std::string(v) == "1";
}

json readGolden() {
  std::ifstream in(kGolden);
  return in ? json::parse(in) : json::object();
}

void writeGolden(const std::string& key, const json& value) {
  json all = readGolden();
  all[key] = value;
  writeFileAtomically(kGolden, all.dump(2) + "\n");
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("zt_golden_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d;
}

json summaryOf(const desc::WorldDescription& world, const std::string& name) {
  const fs::path out = scratch(name);
  const TrialResult r = runTrial(world, out);
  EXPECT_TRUE(r.ok) << r.error;
  std::ifstream in(out / "summary.json");
  json s = json::parse(in);
  fs::remove_all(out);
  return s;
}

// The state_hash column of one run in an example report's runs.csv.
std::string reportHash(const std::string& study, const std::string& id) {
  std::istringstream in(
      readTextFile(fs::path(ZT_SOURCE_ROOT) / "docs" / "example-report" / study / "runs.csv"));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = splitCsvLine(line);
  const auto col = std::find(header.begin(), header.end(), "state_hash") - header.begin();
  while (std::getline(in, line)) {
    const std::vector<std::string> f = splitCsvLine(line);
    if (!f.empty() && f[0] == id && static_cast<std::size_t>(col) < f.size()) return f[col];
  }
  return "";
}

// A trial's state hash and final counts against results.json's entry `key` (or written there).
void expectPinned(const desc::WorldDescription& world, const std::string& key) {
  const json s = summaryOf(world, key);
  json measured{{"state_hash", s["state_hash"]}};
  for (const char* k : kCounts) measured[k] = s[k];
  if (regenerating()) return writeGolden(key, measured);
  const json pinned = readGolden().value(key, json());
  ASSERT_TRUE(pinned.is_object()) << kGolden << ": run scripts/regenerate-golden.sh";
  for (const auto& [k, v] : pinned.items()) EXPECT_EQ(measured[k], v) << k;
}

// The default trial, the README's quick start: worlds/line.yaml names the calibrated profile.
TEST(Golden, TheDefaultTrialEndsAtItsPinnedStateHashAndCounts) {
  expectPinned(desc::loadWorld("worlds/line.yaml"), "default_trial");
}

// The same trial with the published profile: the twin's documented defaults.
TEST(Golden, ThePublishedProfileTrialEndsAtItsPinnedStateHashAndCounts) {
  expectPinned(zt::test::publishedLine(), "published_trial");
}

TEST(Golden, ExampleReportRunsEndAtTheStateHashesTheReportShows) {
  json measured = json::object();
  for (const auto& [study, id] : kReportRuns) {
    const desc::ExperimentDescription e =
        desc::loadExperiment(fs::path("worlds/experiments") / (std::string(study) + ".yaml"));
    const std::vector<RunSpec> runs = plannedRuns(e);
    const auto r =
        std::find_if(runs.begin(), runs.end(), [&](const RunSpec& x) { return x.id == id; });
    ASSERT_NE(r, runs.end()) << study << " " << id;
    const json s = summaryOf(desc::loadWorld(e.world, r->overrides), std::string(study) + id);
    measured[std::string(study) + "/" + id] = s["state_hash"];
    // The report itself must show the same hash: it is what the docs claim.
    if (!regenerating()) {
      EXPECT_EQ(s["state_hash"], reportHash(study, id)) << study << " " << id;
    }
  }
  if (regenerating()) return writeGolden("example_report_runs", measured);
  const json pinned = readGolden().value("example_report_runs", json());
  ASSERT_TRUE(pinned.is_object()) << kGolden << ": run scripts/regenerate-golden.sh";
  EXPECT_EQ(measured, pinned);
}

}  // namespace
}  // namespace zt::exp
