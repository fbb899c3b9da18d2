// The experiment loader: input = an experiment file (its world: resolves from the source root,
// e.g. worlds/line.yaml). Every grid value is loaded with the base world, as the runner would.
#include "description/experiment_description.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = zt::fuzz::writeInput(
      "experiment.yaml", std::string_view(reinterpret_cast<const char*>(data), size));
  zt::fuzz::expectContract([&] { zt::desc::loadExperiment(file); });
  return 0;
}
