#include "sim/goal_metric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/arena_image.hpp"

namespace zt::sim {
namespace {

// Shared length below this counts as no overlap (m): pixel-edge contact is not "touching".
constexpr double kOverlapEps = 1e-12;

struct Interval {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

bool overlaps(const Interval& a, const Interval& b) {
  return std::min(a.hi, b.hi) - std::max(a.lo, b.lo) > kOverlapEps;
}

// Separating-axis test between a convex polygon and an axis-aligned rectangle: the rectangle's
// two axes, then the polygon's edge normals.
bool polygonOverlapsRect(const Polygon& poly, double x0, double y0, double x1, double y1) {
  Interval px, py;
  for (const auto& p : poly) {
    px.add(p.x());
    py.add(p.y());
  }
  if (!overlaps(px, Interval{x0, x1}) || !overlaps(py, Interval{y0, y1})) return false;
  const Eigen::Vector2d corners[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d edge = poly[(i + 1) % poly.size()] - poly[i];
    const Eigen::Vector2d axis(-edge.y(), edge.x());
    const double len = axis.norm();
    if (!(len > 0.0)) continue;
    Interval a, b;
    for (const auto& p : poly) a.add(p.dot(axis) / len);
    for (const auto& c : corners) b.add(c.dot(axis) / len);
    if (!overlaps(a, b)) return false;
  }
  return true;
}

}  // namespace

bool isGoalPixel(const ImageRgba8& mask, int x, int y) {
  return mask.contains(x, y) && mask.at(x, y).r < 128;
}

MaskOverlap footprintOnMask(const Polygon& footprint, const ImageRgba8& mask, double arena_w,
                            double arena_h) {
  if (footprint.empty() || mask.width <= 0 || mask.height <= 0) return MaskOverlap::None;
  Interval xs, ys;
  for (const auto& p : footprint) {
    xs.add(p.x());
    ys.add(p.y());
  }
  // Arena y grows upwards, rows downwards: the top-left pixel corner is (min x, max y).
  const PixelPos lo = arenaToPixel(xs.lo, ys.hi, arena_w, arena_h, mask.width, mask.height);
  const PixelPos hi = arenaToPixel(xs.hi, ys.lo, arena_w, arena_h, mask.width, mask.height);
  const int c0 = static_cast<int>(std::floor(lo.x));
  const int c1 = static_cast<int>(std::ceil(hi.x));
  const int r0 = static_cast<int>(std::floor(lo.y));
  const int r1 = static_cast<int>(std::ceil(hi.y));
  bool any_goal = false;
  bool all_goal = true;
  for (int row = r0; row < r1 && !(any_goal && !all_goal); ++row) {
    for (int col = c0; col < c1; ++col) {
      const bool goal = isGoalPixel(mask, col, row);  // off the image: not goal
      // The overlap test is the cost; skip it where its answer cannot change either flag.
      if (goal ? any_goal : !all_goal) continue;
      const ArenaPos a = pixelToArena(col, row + 1, arena_w, arena_h, mask.width, mask.height);
      const ArenaPos b = pixelToArena(col + 1, row, arena_w, arena_h, mask.width, mask.height);
      if (!polygonOverlapsRect(footprint, a.x, a.y, b.x, b.y)) continue;
      any_goal = any_goal || goal;
      all_goal = all_goal && goal;
    }
  }
  if (!any_goal) return MaskOverlap::None;
  return all_goal ? MaskOverlap::Whole : MaskOverlap::Partial;
}

GoalCount countOnGoal(const std::vector<Polygon>& footprints, const ImageRgba8& mask,
                      double arena_w, double arena_h) {
  GoalCount c;
  c.pucks = static_cast<int>(footprints.size());
  for (const Polygon& f : footprints) {
    const MaskOverlap o = footprintOnMask(f, mask, arena_w, arena_h);
    c.touching += o != MaskOverlap::None ? 1 : 0;
    c.wholly += o == MaskOverlap::Whole ? 1 : 0;
  }
  return c;
}

}  // namespace zt::sim
