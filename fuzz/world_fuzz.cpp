// The world loader with --set overrides: input = override lines `KEY=VALUE`, the line "---8<---",
// then the world file (no marker: a world file alone). URDFs, fields, skirts and signature files
// the world names are loaded as `zumotwin run` would.
#include <string>
#include <vector>

#include "description/world_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  const auto parts = zt::fuzz::splitAtMarker(in);  // not a structured binding: lambdas capture it
  const std::string_view header = parts.first, body = parts.second;
  const auto file = zt::fuzz::writeInput("world.yaml", body);
  zt::fuzz::expectContract([&] {
    std::vector<zt::desc::Override> overrides;
    std::size_t begin = 0;
    while (begin < header.size()) {
      std::size_t end = header.find('\n', begin);
      if (end == std::string_view::npos) end = header.size();
      overrides.push_back(zt::desc::parseOverride(std::string(header.substr(begin, end - begin))));
      begin = end + 1;
    }
    zt::desc::loadWorld(file, overrides);
  });
  return 0;
}
