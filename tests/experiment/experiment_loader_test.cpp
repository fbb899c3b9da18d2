// Experiment files: what loads, and the one-line errors for what does not.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "description/experiment_description.hpp"
#include "test_experiment.hpp"

namespace zt::desc {
namespace {

using exp::test::scratch;
using exp::test::writeFile;

// `profile` (if any) is written beside it as p.yaml.
ExperimentDescription loadText(const std::string& text, const std::string& profile = "") {
  const auto dir = scratch("loader");
  writeFile(dir / "tiny_world.yaml", exp::test::kTinyWorld);
  if (!profile.empty()) writeFile(dir / "p.yaml", profile);
  return loadExperiment(writeFile(dir / "e.yaml", text));
}

void expectError(const std::string& text, const std::string& field) {
  try {
    loadText(text);
    ADD_FAILURE() << "no error for " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_TRUE(e.file().ends_with("e.yaml")) << e.what();
  }
}

TEST(ExperimentLoader, ReadsGridSetTrialsSeedAndDurationInFileOrder) {
  const ExperimentDescription e = loadText(
      "world: tiny_world.yaml\nset: {trial.record_rate: 0}\ngrid:\n  robots.count: [1, 2]\n  "
      "pucks.count: [4]\n"
      "trials: 3\nseed: 11\nduration: 2.5\nplots: [proportion_in_goal]\nreport: robots\n");
  ASSERT_EQ(e.grid.size(), 2u);
  EXPECT_EQ(e.grid[0].key, "robots.count");
  EXPECT_EQ(e.grid[0].values, (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(e.grid[1].key, "pucks.count");
  ASSERT_EQ(e.fixed.size(), 1u);
  EXPECT_EQ(e.fixed[0].key, "trial.record_rate");
  EXPECT_EQ(e.trials, 3);
  EXPECT_EQ(e.seed, 11u);
  EXPECT_DOUBLE_EQ(*e.duration, 2.5);
  EXPECT_EQ(e.name, "e");
  EXPECT_EQ(e.report, "robots");
  EXPECT_TRUE(e.world.filename() == "tiny_world.yaml");
}

TEST(ExperimentLoader, AProfileGoesBeforeSetIntoEveryRun) {
  const ExperimentDescription e =
      loadText("world: tiny_world.yaml\nprofile: p.yaml\nset: {trial.record_rate: 0}\n",
               "robots: {count: 2}\ntrial.record_rate: 5\n");
  EXPECT_TRUE(e.profile.filename() == "p.yaml");
  ASSERT_EQ(e.profile_keys.size(), 2u);
  EXPECT_EQ(e.profile_keys[0].key, "robots.count");
  EXPECT_EQ(e.profile_keys[0].source, e.profile.string());
  ASSERT_EQ(e.fixed.size(), 1u);
}

TEST(ExperimentLoader, ABadProfileKeyNamesTheProfile) {
  try {
    loadText("world: tiny_world.yaml\nprofile: p.yaml\n", "robots.cuont: 2\n");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_TRUE(e.file().ends_with("p.yaml")) << e.what();
    EXPECT_EQ(e.field(), "robots.cuont") << e.what();
  }
}

TEST(ExperimentLoader, UnknownGridKeyNamesTheFileAndField) {
  expectError("world: tiny_world.yaml\ngrid: {robots.cuont: [1, 2]}\n", "grid.robots.cuont");
}

TEST(ExperimentLoader, EmptyValueListIsAnError) {
  expectError("world: tiny_world.yaml\ngrid: {robots.count: []}\n", "grid.robots.count");
}

TEST(ExperimentLoader, AValueTheWorldRejectsNamesItsIndex) {
  expectError("world: tiny_world.yaml\ngrid: {robots.count: [1, -3]}\n", "grid.robots.count[1]");
}

TEST(ExperimentLoader, ReadsACrossCentreInGridOrder) {
  const ExperimentDescription e = loadText(
      "world: tiny_world.yaml\ngrid:\n  robots.count: [1, 2]\n  pucks.count: [3, 4, 5]\n"
      "cross: {pucks.count: 4, robots.count: 1}\n");
  ASSERT_EQ(e.cross.size(), 2u);
  EXPECT_EQ(e.cross[0].key, "robots.count");
  EXPECT_EQ(e.cross[0].value, "1");
  EXPECT_EQ(e.cross[1].value, "4");
}

TEST(ExperimentLoader, ACrossOffTheGridIsAnError) {
  const std::string grid =
      "world: tiny_world.yaml\ngrid: {robots.count: [1, 2], pucks.count: [3]}\n";
  expectError(grid + "cross: {robots.count: 5, pucks.count: 3}\n", "cross.robots.count");
  expectError(grid + "cross: {robots.count: 1}\n", "cross.pucks.count");
  expectError(grid + "cross: {robots.count: 1, pucks.count: 3, trial.seed: 2}\n",
              "cross.trial.seed");
  expectError("world: tiny_world.yaml\ncross: {robots.count: 1}\n", "cross");
}

TEST(ExperimentLoader, MissingWorldAndBadTrialsAreErrors) {
  expectError("world: nowhere.yaml\n", "world");
  expectError("world: tiny_world.yaml\ntrials: 0\n", "trials");
  expectError("world: tiny_world.yaml\ntrails: 3\n", "trails");
}

}  // namespace
}  // namespace zt::desc
