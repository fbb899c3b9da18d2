#pragma once
// Scalar fields for Orbital Construction 2.0 from a goal region (description/shape_loader.hpp):
// pure geometry, no file or library beyond core/ and the plain ShapeDescription.
//
//   d(p)   = distance in m from p to the goal region (the union of the primitives), 0 inside it
//   d_max  = the largest d over the image's pixel centres
//   field  = 0 (black) where d = 0; elsewhere f = 1 - d / d_max, stored as max(1, round(255 f)):
//            brightest at the goal's edge, falling off with distance, so that OC2's align rule
//            (uphill kept ~22.5 deg to the robot's right, peer-2d-simulator.md §8) makes robots
//            orbit clockwise and its goal rule ("R indicates black") turns them off the zero
//            region. Grey 0 appears only in the goal: the farthest corner gets 1, not 0.
//   eval   = 0 (black) where d = 0 (the goal mask for scoring), 255 elsewhere
// Pixels are sampled at their centres, through core/arena_image.hpp. worlds/fields/README.md
// documents the construction and the choice of resolution.
#include <cstdint>

#include "core/image.hpp"
#include "description/shape_loader.hpp"

namespace zt::field {

// m; 0 inside the goal region.
double distanceToGoal(const desc::ShapeDescription& shape, double x, double y);
double distanceToPrimitive(const desc::ShapePrimitive& p, double x, double y);

// The 8-bit field value of a point at distance d (m) from the goal, d_max (m) > 0.
std::uint8_t fieldGrey(double d, double d_max);

struct FieldImages {
  ImageRgba8 field;     // grey (R = G = B), what the TV shows
  ImageRgba8 eval;      // 0 in the goal, 255 elsewhere
  double d_max = 0.0;   // m
  int goal_pixels = 0;  // pixels whose centre lies in the goal region
};

FieldImages generateField(const desc::ShapeDescription& shape);

}  // namespace zt::field
