#pragma once
// Pixy colour signatures (firmware 2.0.19, colorlut.cpp): a signature is an axis-aligned box in
// brightness-normalised chroma (u, v), taught from an image region and widened by `range` at run
// time. Reference: docs/hardware.md §9 steps 1-5.
#include "core/image.hpp"

namespace zt::vision {

inline constexpr int kNumSignatures = 7;  // CL_NUM_SIGNATURES: ids 1..7

// u = (R - G) / (R + G + B), v = (B - G) / (R + G + B); both dimensionless in [-1, 1].
// The firmware holds them in fixed point x 2^15 (CL_LUT_ENTRY_SCALE); we keep floats.
struct Chroma {
  float u = 0.0f;
  float v = 0.0f;
};
// Chroma of one pixel; R + G + B must be > 0 (callers test brightness first).
Chroma chromaOf(Rgba8 p);
// R + G + B of one pixel, 0..765: the firmware's brightness "c".
inline int brightnessOf(Rgba8 p) {
  return int{p.r} + int{p.g} + int{p.b};
}
// Integer threshold on R + G + B for a brightness fraction, as colorlut.cpp setMinBrightness()
// computes it: trunc(3 * 255 * fraction), at least 1. 0.1 -> 76, 0.05 -> 38.
int brightnessThreshold(float fraction);

struct Signature {
  int id = 1;          // 1..7; output order and lookup priority (lower id wins a shared pixel)
  float u_min = 0.0f;  // taught box, dimensionless chroma (see Chroma)
  float u_max = 0.0f;
  float v_min = 0.0f;
  float v_max = 0.0f;
  float range = 3.0f;  // widening factor, "Signature N range" parameter default 3.0 (0..11)
};

// The box detection tests against: each bound moved away from the box centre (the firmware's
// "mean" is the centre of the taught box) by `range`: bound' = mean + (bound - mean) * range.
struct ChromaBox {
  float u_min = 0.0f;
  float u_max = 0.0f;
  float v_min = 0.0f;
  float v_max = 0.0f;
  // Strictly inside, as the firmware's exact test on the M4 (blobs.cpp runlengthAnalysis).
  bool containsStrictly(Chroma c) const {
    return u_min < c.u && c.u < u_max && v_min < c.v && c.v < v_max;
  }
};
ChromaBox runtimeBox(const Signature& sig);

// A pixel rectangle: columns x .. x + width - 1, rows y .. y + height - 1 (row 0 = top).
struct Rect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

struct TeachParams {
  float tolerance = 0.80f;       // CL_DEFAULT_TOL: share of pixels inside each bound, on its side
  float min_brightness = 0.05f;  // CL_MIN_Y_F: darker pixels (R+G+B < 38) are not taught from
};

// Teaches signature `id` from `region` (clipped to the image), as ColorLUT::generateSignature()
// with a selected region does. The firmware binary-searches each bound until the share of
// pixels strictly beyond it on the inside crosses `tolerance`; it lands on an order statistic:
//   n   = number of region pixels with R + G + B >= brightnessThreshold(min_brightness)
//   k   = smallest rank (1-based) with (n - k) / n <= tolerance, in float as the firmware does
//   u_min = k-th smallest u, u_max = k-th largest u; likewise v.
// With the defaults k = ceil(0.2 n): the box runs from the 20th to the 80th percentile per axis,
// so 80 % of the pixels lie at or above u_min and 80 % at or below u_max. The firmware's search
// ends within one fixed-point unit (2^-15) of these values. range is left at 3.0.
// Throws std::invalid_argument when id is outside 1..7 or no region pixel is bright enough.
Signature teachSignature(const ImageRgba8& img, Rect region, int id,
                         const TeachParams& params = {});

}  // namespace zt::vision
