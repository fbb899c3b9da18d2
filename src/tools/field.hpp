#pragma once
// Scalar fields for Orbital Construction 2.0 from a goal region (description/shape_loader.hpp):
// pure geometry, no file or library beyond core/ and the plain ShapeDescription.
//
//   d(p)   = distance in m from p to the goal region (the union of the primitives), 0 inside it
//   d_max  = the largest d over the image's pixel centres
//   field  = 0 (black) where d = 0; elsewhere f = 1 - (d / d_max)^p (shape.exponent, default 2),
//            brightest at the goal's edge and falling off with distance. Stored either as the grey
//            whose calibrated phototransistor reading is f (a GreyResponse, what `zumotwin field`
//            does by default) or as round(255 f). Grey 0 appears only in the goal: elsewhere >= 1.
//            Why p = 3 and the reading mode: worlds/fields/README.md (measured orbits).
//   eval   = 0 (black) where d = 0 (the goal mask for scoring), 255 elsewhere
// Pixels are sampled at their centres, through core/arena_image.hpp. worlds/fields/README.md
// documents the construction and the choice of resolution.
#include <array>
#include <cstdint>

#include "core/image.hpp"
#include "description/shape_loader.hpp"

namespace zt::tools {

// m; 0 inside the goal region.
double distanceToGoal(const desc::ShapeDescription& shape, double x, double y);
double distanceToPrimitive(const desc::ShapePrimitive& p, double x, double y);

// f(d) = 1 - (d / d_max)^exponent outside the goal (d > 0), 0 inside; d, d_max in m.
double fieldValue(double d, double d_max, double exponent = 1.0);

// round(255 f) for d > 0, at least 1; 0 for d = 0.
std::uint8_t fieldGrey(double d, double d_max, double exponent = 1.0);

// What the robot reads (calibrated 0..1) over a uniform screen of each grey 0..255: increasing.
// With a response, the field stores for each pixel the grey whose reading is nearest to f
// (never 0 outside the goal), so the controller sees f itself, not f bent by the display's gamma
// and the RC time's 1/illuminance.
using GreyResponse = std::array<double, 256>;

// The grey (1..255) whose response is nearest to f.
std::uint8_t greyForReading(double f, const GreyResponse& response);

struct FieldImages {
  ImageRgba8 field;     // grey (R = G = B), what the TV shows
  ImageRgba8 eval;      // 0 in the goal, 255 elsewhere
  double d_max = 0.0;   // m
  int goal_pixels = 0;  // pixels whose centre lies in the goal region
};

// Without a response the grey is fieldGrey (grey proportional to f).
FieldImages generateField(const desc::ShapeDescription& shape,
                          const GreyResponse* response = nullptr);

}  // namespace zt::tools
