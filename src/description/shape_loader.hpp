#pragma once
// SHAPE.yaml (yaml-cpp) -> ShapeDescription: the goal region of a scalar field as a union of
// primitives in arena metres, plus the image resolution and the arena size it is drawn over.
//   tv: urdf/lg_75uk6190.urdf   # optional; the arena size is its "screen" link's box
//   size: [1.649, 0.928]        # optional, m; overrides tv
//   resolution: 960             # optional, px across the arena width (height keeps the aspect)
//   exponent: 2                 # optional, f = 1 - (d / d_max)^exponent outside the goal
//   shapes:
//     - {type: segment, from: [x, y], to: [x, y], width: w}   # points within w/2 of the segment
//     - {type: polyline, points: [[x, y], ...], width: w}     # the union of its segments
//     - {type: polygon, points: [[x, y], ...]}                # filled (even-odd rule)
//     - {type: circle, center: [x, y], radius: r, width: w}   # a ring: | |p - c| - r | <= w/2
// Bad input is an InputError(file, "shapes[i].key", expected).
#include <filesystem>
#include <string>
#include <vector>

namespace zt::desc {

enum class ShapeType { Segment, Polyline, Polygon, Circle };

struct ShapePoint {
  double x = 0.0;  // m, arena frame (core/arena_image.hpp)
  double y = 0.0;  // m
};

struct ShapePrimitive {
  ShapeType type = ShapeType::Segment;
  std::vector<ShapePoint>
      points;           // segment: from, to; polyline: >= 2; polygon: >= 3; circle: centre
  double width = 0.0;   // m, full width of a stroke (segment, polyline, circle); polygon: 0
  double radius = 0.0;  // m, circle only: radius of the ring's centre line
};

struct ShapeDescription {
  std::string file;             // SHAPE.yaml, for messages
  double arena_width = 1.649;   // m, from the TV URDF's screen link unless `size` is given
  double arena_height = 0.928;  // m
  int width_px = 960;           // image columns: the authors' 2D simulator's 960 x 540 (4K / 4)
  int height_px = 540;          // rows, round(width_px * arena_height / arena_width)
  // f = 1 - (d / d_max)^exponent outside the goal (tools/field.hpp): 2 keeps a gradient at the
  // goal band, which OC2 needs to track it, and with omega_max 3 rad/s it orbits clockwise
  // (worlds/fields/README.md, docs/oc2-diagnosis.md §7)
  double exponent = 2.0;
  std::vector<ShapePrimitive> primitives;  // the goal region is their union; at least one
};

inline constexpr int kShapeMaxWidthPx = 8192;  // px, a bound that keeps a mistyped value from
                                               // allocating gigabytes (the TV itself has 3840)

// `width_px_override` > 0 replaces the file's resolution (the command's --width flag).
ShapeDescription loadShape(const std::filesystem::path& file, int width_px_override = 0);

}  // namespace zt::desc
