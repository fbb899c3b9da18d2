#pragma once
// What each YAML file the project ships under worlds/ is, by where it lies and what it is called:
// the one rule that tests/description/shipped_files_test.cpp (each kind loads with its loader)
// and tests/sim/fidelity_test.cpp (every world steps at fast fidelity) both walk worlds/ with.
#include <filesystem>
#include <string>

namespace zt::test {

enum class ShippedYaml {
  World,
  Experiment,   // worlds/experiments/
  Shape,        // worlds/fields/<name>/shape.yaml, a field's shape
  Skirt,        // SKIRT.yaml files in worlds/**/skirts/
  Unknowns,     // worlds/calibration/unknowns.yaml, the register of unknowns
  Profile,      // worlds/profiles/ and a pseudo-reality's hidden truth.yaml, overlays of the
                // default trial
  PythonInput,  // the Python tools' inputs, which python/tests/ load: sensitivity files
                // (sensitivity-*.yaml), calibration files and the hardware's Table I
                // (table1.yaml and table1-*.yaml in worlds/calibration/, fit.yaml and table1.yaml
                // in worlds/calibration/pseudo/) and trial records (worlds/validation/)
};

inline ShippedYaml classifyShippedYaml(const std::filesystem::path& file) {
  const std::string parent = file.parent_path().filename().string();
  const std::string name = file.filename().string();
  if (parent == "experiments") return ShippedYaml::Experiment;
  if (parent == "pseudo") {  // worlds/calibration/pseudo/: a pseudo-reality check's files
    if (name == "truth.yaml") return ShippedYaml::Profile;
    if (name == "truth-table1.yaml") return ShippedYaml::Experiment;
    return ShippedYaml::PythonInput;
  }
  if (name == "shape.yaml") return ShippedYaml::Shape;
  if (parent == "skirts") return ShippedYaml::Skirt;
  if (name == "unknowns.yaml") return ShippedYaml::Unknowns;
  if (parent == "profiles") return ShippedYaml::Profile;
  if (name.starts_with("sensitivity-") || parent == "validation" ||
      (parent == "calibration" && name.starts_with("table1")))
    return ShippedYaml::PythonInput;
  return ShippedYaml::World;
}

}  // namespace zt::test
