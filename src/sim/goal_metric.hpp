#pragma once
// The paper's score, "pucks within or touching the goal region" (§IV-B), on the arena.eval mask:
// a puck touches the goal when any part of its footprint (the convex hull of its collision shapes
// seen from above, at its current x, y, yaw) overlaps a goal pixel, and is wholly in the goal when
// every pixel its footprint overlaps is a goal pixel. Goal pixels have red < 128; the mask is
// stretched over the screen like the field (core/arena_image.hpp). Overlap means a shared area:
// a footprint edge lying exactly on a pixel edge does not touch that pixel.
#include <vector>

#include "core/image.hpp"
#include "sim/placement.hpp"

namespace zt::sim {

enum class MaskOverlap { None, Partial, Whole };

struct GoalCount {
  int pucks = 0;
  int touching = 0;  // pucks within or touching the goal region (whole ones included)
  int wholly = 0;    // pucks whose footprint lies wholly on goal pixels
  double proportion() const { return pucks > 0 ? static_cast<double>(touching) / pucks : 0.0; }
};

bool isGoalPixel(const ImageRgba8& mask, int x, int y);

// `footprint` in arena metres (placed()); arena_w, arena_h in m.
MaskOverlap footprintOnMask(const Polygon& footprint, const ImageRgba8& mask, double arena_w,
                            double arena_h);

GoalCount countOnGoal(const std::vector<Polygon>& footprints, const ImageRgba8& mask,
                      double arena_w, double arena_h);

}  // namespace zt::sim
