// The PNG reader (fields, arena images): input = the file.
#include "description/image_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = zt::fuzz::writeInput(
      "image.png", std::string_view(reinterpret_cast<const char*>(data), size));
  zt::fuzz::expectContract([&] { zt::desc::readPngFile(file, "field.image"); });
  return 0;
}
