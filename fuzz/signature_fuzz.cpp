// Pixy signature files (worlds/pixy/signatures.json): input = the file.
#include "description/signature_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = zt::fuzz::writeInput(
      "signatures.json", std::string_view(reinterpret_cast<const char*>(data), size));
  zt::fuzz::expectContract([&] { zt::desc::loadSignatures(file); });
  return 0;
}
