// Every URDF in urdf/ and every world in worlds/ (and skirt file in worlds/**/skirts/) that the
// project ships must load. Passes vacuously
// while those folders are empty.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "description/experiment_description.hpp"
#include "description/key_registry.hpp"
#include "description/profile.hpp"
#include "description/shape_loader.hpp"
#include "description/skirt_loader.hpp"
#include "description/unknowns.hpp"
#include "description/urdf_loader.hpp"
#include "description/world_loader.hpp"
#include "support/shipped_yaml.hpp"

namespace zt::desc {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesWithExtension(const fs::path& dir, const std::string& ext,
                                         bool recursive) {
  std::vector<fs::path> out;
  if (!fs::is_directory(dir)) return out;
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
    }
  } else {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedFiles, EveryShippedUrdfAndWorldLoads) {
  const fs::path root(ZT_SOURCE_ROOT);
  for (const fs::path& urdf : filesWithExtension(root / "urdf", ".urdf", false)) {
    const std::string name = urdf.filename().string();
    BodyRole role;
    if (name.starts_with("zumo")) {
      role = BodyRole::Robot;
    } else if (name.starts_with("lego")) {
      role = BodyRole::Puck;
    } else if (name.starts_with("lg_")) {
      role = BodyRole::Arena;
    } else {
      ADD_FAILURE() << urdf
                    << ": no role for this file name (zumo* robot, lego* puck, lg_* arena); "
                    << "add a rule to tests/description/shipped_files_test.cpp";
      continue;
    }
    try {
      loadBody(urdf, role);
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  for (const fs::path& world : filesWithExtension(root / "worlds", ".yaml", true)) {
    try {
      switch (test::classifyShippedYaml(world)) {
        case test::ShippedYaml::World:
          loadWorld(world);
          break;
        case test::ShippedYaml::Experiment:  // those of worlds/experiments/: below
          if (world.parent_path().filename() != "experiments") loadExperiment(world);
          break;
        case test::ShippedYaml::Shape:
          loadShape(world);
          break;
        case test::ShippedYaml::Skirt:
          loadSkirtFile(world);
          break;
        case test::ShippedYaml::Unknowns:  // world keys only
          for (const Unknown& u : loadUnknowns(world)) {
            EXPECT_TRUE(std::any_of(worldKeys().begin(), worldKeys().end(),
                                    [&](const KeyInfo& k) { return k.key == u.key; }))
                << world << ": " << u.key;
          }
          break;
        case test::ShippedYaml::Profile:
          loadWorld(root / "worlds" / "line.yaml", loadProfile(world));
          break;
        case test::ShippedYaml::PythonInput:  // python/tests/ (test_sensitivity.py,
          break;                              // test_objective.py, test_validation_records.py)
      }
    } catch (const InputError& e) {
      ADD_FAILURE() << world << ": " << e.what();
    }
  }
}

TEST(ShippedFiles, EveryShippedExperimentLoads) {
  const fs::path root(ZT_SOURCE_ROOT);
  for (const fs::path& file : filesWithExtension(root / "worlds" / "experiments", ".yaml", false)) {
    try {
      loadExperiment(file);
    } catch (const InputError& e) {
      ADD_FAILURE() << file << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace zt::desc
