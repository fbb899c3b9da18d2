#include "vision/signature.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace zt::vision {

Chroma chromaOf(Rgba8 p) {
  const float c = static_cast<float>(brightnessOf(p));
  return Chroma{static_cast<float>(int{p.r} - int{p.g}) / c,
                static_cast<float>(int{p.b} - int{p.g}) / c};
}

int brightnessThreshold(float fraction) {
  // float arithmetic and truncation as in setMinBrightness(): 765 * 0.1f = 76.50000x -> 76.
  const int t = static_cast<int>(3.0f * 255.0f * fraction);
  return std::max(t, 1);  // the firmware forces 1 so that a black pixel never divides by zero
}

ChromaBox runtimeBox(const Signature& sig) {
  const float u_mean = (sig.u_min + sig.u_max) / 2.0f;
  const float v_mean = (sig.v_min + sig.v_max) / 2.0f;
  return ChromaBox{
      u_mean + (sig.u_min - u_mean) * sig.range, u_mean + (sig.u_max - u_mean) * sig.range,
      v_mean + (sig.v_min - v_mean) * sig.range, v_mean + (sig.v_max - v_mean) * sig.range};
}

namespace {

Rect clipped(Rect r, int width, int height) {
  const int x0 = std::clamp(r.x, 0, width);
  const int y0 = std::clamp(r.y, 0, height);
  const int x1 = std::clamp(r.x + std::max(r.width, 0), 0, width);
  const int y1 = std::clamp(r.y + std::max(r.height, 0), 0, height);
  return Rect{x0, y0, x1 - x0, y1 - y0};
}

// Smallest rank k (1-based) at which the share of pixels strictly beyond the k-th value,
// (n - k) / n, no longer exceeds the tolerance: where the firmware's binary search stops.
std::size_t boundRank(std::size_t n, float tolerance) {
  std::size_t k = 1;
  while (k<n&& static_cast<float>(n - k) / static_cast<float>(n)> tolerance) ++k;
  return k;
}

}  // namespace

Signature teachSignature(const ImageRgba8& img, Rect region, int id, const TeachParams& params) {
  if (id < 1 || id > kNumSignatures) {
    throw std::invalid_argument("teachSignature: signature id " + std::to_string(id) +
                                " is outside 1..7");
  }
  const Rect r = clipped(region, img.width, img.height);
  const int min_c = brightnessThreshold(params.min_brightness);
  std::vector<float> us;
  std::vector<float> vs;
  for (int y = r.y; y < r.y + r.height; ++y) {
    for (int x = r.x; x < r.x + r.width; ++x) {
      const Rgba8 p = img.at(x, y);
      if (brightnessOf(p) < min_c) continue;
      const Chroma c = chromaOf(p);
      us.push_back(c.u);
      vs.push_back(c.v);
    }
  }
  if (us.empty()) {
    throw std::invalid_argument(
        "teachSignature: no pixel of the region is brighter than the "
        "teaching threshold");
  }
  std::sort(us.begin(), us.end());
  std::sort(vs.begin(), vs.end());
  const std::size_t n = us.size();
  const std::size_t k = boundRank(n, params.tolerance);
  Signature sig;
  sig.id = id;
  sig.u_min = us[k - 1];
  sig.u_max = us[n - k];
  sig.v_min = vs[k - 1];
  sig.v_max = vs[n - k];
  return sig;
}

}  // namespace zt::vision
