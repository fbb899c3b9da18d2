// The shape loader (`zumotwin field SHAPE.yaml`): input = a shape file. The field is not drawn
// (8192 px wide images are valid and slow); the loader's bounds are what is fuzzed.
#include "description/shape_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = zt::fuzz::writeInput(
      "shape.yaml", std::string_view(reinterpret_cast<const char*>(data), size));
  zt::fuzz::expectContract([&] { zt::desc::loadShape(file); });
  return 0;
}
