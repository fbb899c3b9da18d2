#pragma once
// Synthetic block-space images for the vision tests: a grey 320 x 200 frame (chroma 0, bright
// enough to be tested, inside no signature) with flat colour rectangles painted on it.
#include <ostream>

#include "core/image.hpp"
#include "vision/ccc.hpp"
#include "vision/signature.hpp"

namespace zt::vision {

// Readable blocks in GoogleTest failure messages.
inline void PrintTo(const Block& b, std::ostream* os) {
  *os << "{sig " << b.signature << ", x " << b.x << ", y " << b.y << ", w " << b.width << ", h "
      << b.height << "}";
}

}  // namespace zt::vision

namespace zt::vision::test {

inline constexpr Rgba8 kGrey{100, 100, 100, 255};
inline constexpr Rgba8 kRed{200, 40, 40, 255};    // u = 160 / 280 = 0.571, v = 0
inline constexpr Rgba8 kGreen{40, 200, 40, 255};  // u = v = -0.571

inline ImageRgba8 greyFrame(int width = 320, int height = 200) {
  return ImageRgba8::filled(width, height, kGrey);
}

// Paints columns x .. x + w - 1, rows y .. y + h - 1.
inline void paint(ImageRgba8& img, int x, int y, int w, int h, Rgba8 c) {
  for (int row = y; row < y + h; ++row) {
    for (int col = x; col < x + w; ++col) img.set(col, row, c);
  }
}

// Range 1 keeps the taught box as written; with range 3 (default) both boxes are wider still.
inline Signature redSignature(int id = 1) {
  return Signature{id, 0.50f, 0.65f, -0.05f, 0.05f};
}
inline Signature greenSignature(int id = 2) {
  return Signature{id, -0.65f, -0.50f, -0.65f, -0.50f};
}

}  // namespace zt::vision::test
