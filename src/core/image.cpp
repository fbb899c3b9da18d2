#include "core/image.hpp"

namespace zt {

ImageRgba8 ImageRgba8::filled(int width, int height, Rgba8 colour) {
  assert(width >= 0 && height >= 0);
  ImageRgba8 img;
  img.width = width;
  img.height = height;
  img.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i + 0] = colour.r;
    img.rgba[i + 1] = colour.g;
    img.rgba[i + 2] = colour.b;
    img.rgba[i + 3] = colour.a;
  }
  return img;
}

bool ImageRgba8::valid() const {
  return width >= 0 && height >= 0 &&
         rgba.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
}

}  // namespace zt
