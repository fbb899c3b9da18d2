// The skirt loader and the geometry `zumotwin skirt` builds from what it accepts: input = a
// SKIRT.yaml. A skirt the loader accepts must build (skirt::problems is checked by the loader).
#include "description/skirt_loader.hpp"
#include "fuzz_support.hpp"
#include "skirt/skirt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = zt::fuzz::writeInput(
      "skirt.yaml", std::string_view(reinterpret_cast<const char*>(data), size));
  zt::fuzz::expectContract([&] {
    const zt::skirt::SkirtDef def = zt::desc::loadSkirtFile(file);
    const zt::skirt::SkirtGeometry g = zt::skirt::buildSkirt(def);
    zt::skirt::bandMesh(g);
    zt::skirt::plateMesh(g);
  });
  return 0;
}
