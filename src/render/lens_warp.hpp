#pragma once
// The GL-free half of the camera: which pinhole image the GPU renders for a lens, and how its
// pixels are resampled into the lens image. Pure functions, testable without a GL context.
// Pixel coordinates are as core/image.hpp (row 0 = top, pixel (i, j) covers [i, i + 1) x [j, j +
// 1)).
#include <cstdint>
#include <vector>

#include "core/image.hpp"
#include "core/lens.hpp"

namespace zt::render {

// A rectilinear camera in the pixy_optical convention (z forward, x right, y down): a direction
// (x, y, z) with z > 0 lands at u = fx * x / z + cx, v = fy * y / z + cy.
struct PinholeIntrinsics {
  int width = 0;    // px
  int height = 0;   // px
  double fx = 0.0;  // px per unit x / z
  double fy = 0.0;  // px per unit y / z
  double cx = 0.0;  // px
  double cy = 0.0;  // px
};

// Largest angle off the optical axis an equidistant lens may see for the single-pinhole warp
// (rad, 75 deg): beyond that the pinhole image grows as 1 / cos^2 and most of it is wasted (the
// 110 deg default lens sees 64.9 deg in its corners).
inline constexpr double kMaxWarpFieldAngle = kMaxRenderedFieldAngle;

// The pinhole image the GPU renders for `lens`, `density` pinhole pixels per lens pixel at the
// image centre. Pinhole lenses: the lens itself, scaled by density. Equidistant lenses: the
// smallest centred pinhole image that holds every ray of the lens image, plus a one-pixel border
// for the bilinear lookup. Throws std::invalid_argument when the lens sees more than
// kMaxWarpFieldAngle off axis.
PinholeIntrinsics pinholeFor(const Lens& lens, double density);

// Per lens pixel (at `sub` x the lens resolution): which pinhole pixels it reads and with what
// bilinear weights (integers, 8-bit fractions, so the resampling is exact and repeatable).
struct WarpTable {
  int width = 0;                    // px, lens width x sub
  int height = 0;                   // px
  std::vector<std::int32_t> index;  // offset of the top-left source pixel, in pixels
  std::vector<std::uint8_t> wx;     // weight of the right column, /256
  std::vector<std::uint8_t> wy;     // weight of the lower row, /256
};

// Built from Lens::unproject of each (sub-)pixel centre. `pinhole` must come from pinholeFor.
WarpTable warpTable(const Lens& lens, int sub, const PinholeIntrinsics& pinhole);

// Bilinear resampling of a top-row-first RGBA pinhole image through the table.
ImageRgba8 warpBilinear(const std::vector<std::uint8_t>& pinhole_rgba,
                        const PinholeIntrinsics& pinhole, const WarpTable& table);

// Nearest-pixel resampling (labels): the source pixel holding each lens pixel centre. Table
// built with sub = 1.
std::vector<std::uint32_t> warpNearest(const std::vector<std::uint32_t>& pinhole_ids,
                                       const PinholeIntrinsics& pinhole, const WarpTable& table);

// Mean of each factor x factor square (rounded to nearest); width and height must be multiples.
ImageRgba8 averageDown(const ImageRgba8& img, int factor);

}  // namespace zt::render
