// PNG -> ImageRgba8 through libpng's simplified API (png_image), which converts every colour type
// and bit depth to 8-bit RGBA. An 8-bit grey or RGB value is copied unchanged (no gamma
// conversion).
#include "description/detail/png_file.hpp"

#include <png.h>

#include <cstring>
#include <stdexcept>
#include <variant>
#include <vector>

#include "core/error.hpp"
#include "description/detail/file_cache.hpp"
#include "description/detail/key_table.hpp"
#include "description/image_file.hpp"

namespace zt::desc::detail {

namespace {

ImageRgba8 decodePng(const std::filesystem::path& file, const std::string& key) {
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

}  // namespace

ImageRgba8 readPng(const std::filesystem::path& file, const std::string& key) {
  // A decoded field is 8 MB at 1920 x 1080: keep a few (a world names at most two).
  static FileCache<ImageRgba8, std::monostate> cache(4);
  return cache.get(file, {}, [&](const std::filesystem::path& p) { return decodePng(p, key); });
}

namespace {

void writeWithFormat(const std::filesystem::path& file, const ImageRgba8& image,
                     png_uint_32 format) {
  if (!image.valid() || image.width <= 0 || image.height <= 0)
    throw std::runtime_error(file.string() + ": refusing to write an empty image");
  std::vector<std::uint8_t> packed;
  const int channels = PNG_IMAGE_SAMPLE_CHANNELS(format);
  packed.reserve(static_cast<std::size_t>(image.width) * image.height * channels);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    for (int c = 0; c < channels; ++c) packed.push_back(image.rgba[i + c]);
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = format;
  const std::filesystem::path part = file.string() + ".part";
  if (png_image_write_to_file(&png, part.string().c_str(), 0, packed.data(), 0, nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error(file.string() + ": cannot write PNG: " + why);
  }
  std::filesystem::rename(part, file);
}

bool opaqueImage(const ImageRgba8& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 255) return false;
  return true;
}

}  // namespace

}  // namespace zt::desc::detail

namespace zt::desc {

ImageRgba8 readPngFile(const std::filesystem::path& file, const std::string& key) {
  return detail::readPng(file, key);
}

void writePngFile(const std::filesystem::path& file, const ImageRgba8& image) {
  detail::writeWithFormat(file, image,
                          detail::opaqueImage(image) ? PNG_FORMAT_RGB : PNG_FORMAT_RGBA);
}

void writeGreyPngFile(const std::filesystem::path& file, const ImageRgba8& image) {
  detail::writeWithFormat(file, image, PNG_FORMAT_GRAY);
}

}  // namespace zt::desc
