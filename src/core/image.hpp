#pragma once
// An 8-bit RGBA image as the renderer hands it over and the Pixy emulation (vision/) reads it.
// Row 0 is the TOP row of the image and x grows to the right, as in PNG files and in the Pixy's
// block coordinates (x 0..319 left to right, y 0..199 top to bottom). An OpenGL read-back has row 0
// at the bottom, so whoever fills an ImageRgba8 from GL flips it first.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace zt {

struct Rgba8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
};

struct ImageRgba8 {
  int width = 0;                   // px
  int height = 0;                  // px
  std::vector<std::uint8_t> rgba;  // row-major from the top row, 4 bytes per pixel: R, G, B, A

  // A width x height image with every pixel set to `colour`.
  static ImageRgba8 filled(int width, int height, Rgba8 colour);

  // True when the buffer holds exactly width * height pixels (and both sizes are >= 0).
  bool valid() const;
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }

  // Pixel access; (x, y) must lie inside the image (asserted).
  Rgba8 at(int x, int y) const {
    const std::uint8_t* p = &rgba[offset(x, y)];
    return Rgba8{p[0], p[1], p[2], p[3]};
  }
  void set(int x, int y, Rgba8 c) {
    std::uint8_t* p = &rgba[offset(x, y)];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
  }

 private:
  std::size_t offset(int x, int y) const {
    assert(contains(x, y));
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) *
           4;
  }
};

}  // namespace zt
