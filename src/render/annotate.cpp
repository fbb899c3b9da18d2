#include "render/annotate.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace zt::render {
namespace {

// 3 x 5 digits, one row per entry, bit 2 = left column.
constexpr std::array<std::array<unsigned, 5>, 10> kDigits{{
    {7, 5, 5, 5, 7},
    {2, 6, 2, 2, 7},
    {7, 1, 7, 4, 7},
    {7, 1, 7, 1, 7},
    {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7},
    {7, 4, 7, 5, 7},
    {7, 1, 2, 2, 2},
    {7, 5, 7, 5, 7},
    {7, 5, 7, 1, 7},
}};

void plot(ImageRgba8& img, int x, int y, Rgba8 c) {
  if (img.contains(x, y)) img.set(x, y, c);
}

void drawDigit(ImageRgba8& img, int digit, int x0, int y0, Rgba8 c) {
  const auto& rows = kDigits[static_cast<std::size_t>(std::clamp(digit, 0, 9))];
  for (int r = 0; r < 5; ++r)
    for (int col = 0; col < 3; ++col)
      if (rows[static_cast<std::size_t>(r)] & (4u >> col)) plot(img, x0 + col, y0 + r, c);
}

}  // namespace

Rgba8 signatureColour(const vision::Signature& sig) {
  const double u = 0.5 * (sig.u_min + sig.u_max), v = 0.5 * (sig.v_min + sig.v_max);
  // With S = R + G + B: G = S (1 - u - v) / 3, R = G + u S, B = G + v S.
  const double g = (1.0 - u - v) / 3.0, r = g + u, b = g + v;
  const double top = std::max({r, g, b});
  if (top <= 0.0 || std::min({r, g, b}) < -1e-9) return Rgba8{255, 255, 255, 255};
  auto chan = [&](double x) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(x / top, 0.0, 1.0) * 255.0));
  };
  return Rgba8{chan(r), chan(g), chan(b), 255};
}

void drawBlocks(ImageRgba8& img, const std::vector<vision::Block>& blocks,
                const std::vector<vision::Signature>& signatures) {
  for (const vision::Block& b : blocks) {
    Rgba8 c{255, 255, 255, 255};
    for (const vision::Signature& s : signatures)
      if (s.id == b.signature) c = signatureColour(s);
    const int left = b.x - b.width / 2, top = b.y - b.height / 2;
    const int right = left + b.width, bottom = top + b.height;
    for (int x = left; x <= right; ++x) {
      plot(img, x, top, c);
      plot(img, x, bottom, c);
    }
    for (int y = top; y <= bottom; ++y) {
      plot(img, left, y, c);
      plot(img, right, y, c);
    }
    const int label_y = top >= 7 ? top - 6 : bottom + 2;  // above the box, else below it
    drawDigit(img, b.signature, left, label_y, c);
  }
}

}  // namespace zt::render
