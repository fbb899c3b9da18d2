#pragma once
// Test-side helper: writes tiny PNG files through libpng's simplified API (grey or RGBA, 8-bit),
// and a per-process temporary directory to put them in.
#include <png.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace zt::testing {

inline std::filesystem::path tempDir() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("zt_sensors_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// grey(col, row) in 0..255 with row 0 the top row; written as an 8-bit grey PNG when `grey_file`,
// else as RGBA with R = G = B. Returns the path.
inline std::filesystem::path writePng(const std::string& name, int width, int height,
                                      const std::function<int(int, int)>& grey,
                                      bool grey_file = false) {
  const std::filesystem::path file = tempDir() / name;
  const int channels = grey_file ? 1 : 4;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(width * height * channels));
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const auto g = static_cast<std::uint8_t>(grey(c, r));
      for (int k = 0; k < channels; ++k) {
        px[static_cast<std::size_t>((r * width + c) * channels + k)] = k == 3 ? 255 : g;
      }
    }
  }
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(width);
  img.height = static_cast<png_uint_32>(height);
  img.format = grey_file ? PNG_FORMAT_GRAY : PNG_FORMAT_RGBA;
  png_image_write_to_file(&img, file.string().c_str(), 0, px.data(), 0, nullptr);
  return file;
}

}  // namespace zt::testing
