// PNG -> ImageRgba8 through libpng's simplified API (png_image), which converts every colour type
// and bit depth to 8-bit RGBA. An 8-bit grey or RGB value is copied unchanged (no gamma
// conversion).
#include "description/detail/png_file.hpp"

#include <png.h>

#include <cstring>

#include "core/error.hpp"
#include "description/detail/key_table.hpp"

namespace zt::desc::detail {

ImageRgba8 readPng(const std::filesystem::path& file, const std::string& key) {
  const auto fail = [&](const std::string& why) -> InputError {
    return InputError(file.string(), key, "a readable PNG image (" + oneLine(why) + ")");
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw fail("no such file");
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, file.string().c_str()) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw fail("libpng: " + why);
  }
  png.format = PNG_FORMAT_RGBA;
  ImageRgba8 img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.rgba.resize(PNG_IMAGE_SIZE(png));
  // Row stride 0: rows packed, the first row of the buffer is the top row of the image.
  if (png_image_finish_read(&png, nullptr, img.rgba.data(), 0, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw fail("libpng: " + why);
  }
  if (img.width <= 0 || img.height <= 0 || !img.valid()) throw fail("an empty image");
  return img;
}

}  // namespace zt::desc::detail
