// The physics issue's health target on its own world: 16 wandering robots and 100 pucks for 10
// minutes, 0 escaped, 0 NaN, no contact deeper than 2 mm in 99.9 % of the steps. The world ships
// with speculative contacts and 30 solver iterations (0.039 % of steps over 2 mm at its seed 7;
// 0.28 % with the physics defaults; README "Health"). About 2 minutes, so it has its own
// executable with the label `long`, which the sanitizer run leaves out (the 20 s crowded trial
// of trial_test.cpp runs the same code there).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "description/world_loader.hpp"
#include "experiment/trial.hpp"

namespace zt::exp {
namespace {

TEST(HealthTarget, CrowdedTrialMeetsThePenetrationTarget) {
  const auto out =
      std::filesystem::temp_directory_path() / ("zt_health_target_" + std::to_string(::getpid()));
  const auto world = desc::loadWorld("worlds/stress_16x100.yaml", {{"trial.record_rate", "0"}});
  const TrialResult r = runTrial(world, out);
  ASSERT_TRUE(r.ok) << r.error;
  const auto j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(j["escaped_pucks"], 0);
  EXPECT_EQ(j["nan_count"], 0);
  EXPECT_LE(j["steps_over_2mm_fraction"].get<double>(), 0.001);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace zt::exp
