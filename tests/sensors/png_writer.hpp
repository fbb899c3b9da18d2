#pragma once
// Test-side helper: writes tiny PNG files through description/'s writer (libpng stays in
// description/), grey or colour, 8-bit, and a per-process temporary directory to put them in.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/image.hpp"
#include "description/image_file.hpp"

namespace zt::testing {

inline std::filesystem::path tempDir() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("zt_sensors_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// grey(col, row) in 0..255 with row 0 the top row; written as an 8-bit grey PNG when `grey_file`,
// else as colour with R = G = B. Returns the path.
inline std::filesystem::path writePng(const std::string& name, int width, int height,
                                      const std::function<int(int, int)>& grey,
                                      bool grey_file = false) {
  const std::filesystem::path file = tempDir() / name;
  ImageRgba8 img = ImageRgba8::filled(width, height, Rgba8{});
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const auto g = static_cast<std::uint8_t>(grey(c, r));
      img.set(c, r, Rgba8{g, g, g, 255});
    }
  }
  if (grey_file) {
    desc::writeGreyPngFile(file, img);
  } else {
    desc::writePngFile(file, img);  // opaque: stored as RGB
  }
  return file;
}

}  // namespace zt::testing
