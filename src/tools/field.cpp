#include "tools/field.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/arena_image.hpp"

namespace zt::tools {
namespace {

using desc::ShapePoint;
using desc::ShapePrimitive;
using desc::ShapeType;

double distanceToSegment(const ShapePoint& a, const ShapePoint& b, double x, double y) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((x - a.x) * dx + (y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (a.x + t * dx), y - (a.y + t * dy));
}

// Even-odd rule, so a self-intersecting outline still has a well-defined inside.
bool insidePolygon(const std::vector<ShapePoint>& poly, double x, double y) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const ShapePoint& a = poly[i];
    const ShapePoint& b = poly[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

double distanceToOutline(const std::vector<ShapePoint>& pts, bool closed, double x, double y) {
  double d = std::hypot(x - pts[0].x, y - pts[0].y);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    d = std::min(d, distanceToSegment(pts[i], pts[i + 1], x, y));
  }
  if (closed) d = std::min(d, distanceToSegment(pts.back(), pts.front(), x, y));
  return d;
}

}  // namespace

double distanceToPrimitive(const ShapePrimitive& p, double x, double y) {
  switch (p.type) {
    case ShapeType::Segment:
      return std::max(0.0, distanceToSegment(p.points[0], p.points[1], x, y) - 0.5 * p.width);
    case ShapeType::Polyline:
      return std::max(0.0, distanceToOutline(p.points, false, x, y) - 0.5 * p.width);
    case ShapeType::Polygon:
      return insidePolygon(p.points, x, y) ? 0.0 : distanceToOutline(p.points, true, x, y);
    case ShapeType::Circle: {
      const double r = std::hypot(x - p.points[0].x, y - p.points[0].y);
      return std::max(0.0, std::abs(r - p.radius) - 0.5 * p.width);
    }
  }
  return 0.0;
}

double distanceToGoal(const desc::ShapeDescription& shape, double x, double y) {
  double d = HUGE_VAL;
  for (const ShapePrimitive& p : shape.primitives) d = std::min(d, distanceToPrimitive(p, x, y));
  return d;
}

double fieldValue(double d, double d_max, double exponent) {
  if (d <= 0.0) return 0.0;
  return 1.0 - std::pow(std::min(d / d_max, 1.0), exponent);
}

std::uint8_t fieldGrey(double d, double d_max, double exponent) {
  if (d <= 0.0) return 0;
  const double f = fieldValue(d, d_max, exponent);
  return static_cast<std::uint8_t>(std::clamp(std::lround(255.0 * f), 1L, 255L));
}

std::uint8_t greyForReading(double f, const GreyResponse& response) {
  // Nearest by bisection over the increasing table, searched from grey 1: 0 marks the goal only.
  const auto first = response.begin() + 1;
  const auto it = std::lower_bound(first, response.end(), f);
  if (it == response.end()) return 255;
  if (it == first) return 1;
  const auto below = it - 1;
  return static_cast<std::uint8_t>((f - *below <= *it - f ? below : it) - response.begin());
}

FieldImages generateField(const desc::ShapeDescription& shape, const GreyResponse* response) {
  const int w = shape.width_px;
  const int h = shape.height_px;
  std::vector<double> dist(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  FieldImages out;
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const ArenaPos p =
          pixelToArena(col + 0.5, row + 0.5, shape.arena_width, shape.arena_height, w, h);
      const double d = distanceToGoal(shape, p.x, p.y);
      dist[static_cast<std::size_t>(row) * w + col] = d;
      out.d_max = std::max(out.d_max, d);
    }
  }
  out.field = ImageRgba8::filled(w, h, Rgba8{0, 0, 0, 255});
  out.eval = ImageRgba8::filled(w, h, Rgba8{0, 0, 0, 255});
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const double d = dist[static_cast<std::size_t>(row) * w + col];
      // A goal covering every pixel centre has d_max = 0: all black, no gradient to follow.
      std::uint8_t g = 0;
      if (out.d_max > 0.0 && d > 0.0) {
        g = response != nullptr
                ? greyForReading(fieldValue(d, out.d_max, shape.exponent), *response)
                : fieldGrey(d, out.d_max, shape.exponent);
      }
      const std::uint8_t e = d <= 0.0 ? 0 : 255;
      out.goal_pixels += d <= 0.0 ? 1 : 0;
      out.field.set(col, row, Rgba8{g, g, g, 255});
      out.eval.set(col, row, Rgba8{e, e, e, 255});
    }
  }
  return out;
}

}  // namespace zt::tools
