#pragma once
// The bodies as the geometric Pixy (pixy.hpp) draws and occludes them, computed once per world in
// a body's own frame: the support-point outline of its visuals (what is drawn), the Pixy and post
// that may hide the marker's top (caps: exact triangles), and columns bounding the robot's low
// body and upper parts (a cheap first test before exact rays). General ray and hull geometry is
// core/geometry.hpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/pose.hpp"
#include "description/body_description.hpp"

namespace zt::sensors {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();  // m, an unbounded ray

// An object's drawable outline in its body frame: support points and the box around its mesh.
struct Outline {
  std::vector<Vec3> points;  // m, body frame
  Vec3 lo = Vec3::Zero();    // m, box of every visual vertex, body frame
  Vec3 hi = Vec3::Zero();
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double radius() const { return 0.5 * (hi - lo).norm(); }
  bool empty() const { return points.empty(); }
};

// Outline of the body's visuals on `link` ("" = every visual): their extreme vertices in 54
// directions (a Fibonacci sphere of 48 plus the 6 axes), which outline a mesh's silhouette to
// within a few percent of its size from any viewpoint.
Outline outlineOf(const desc::BodyDescription& body, const std::string& link);

// Corners of a box bounding a collision shape (a hull's own points), in the body frame.
std::vector<Vec3> shapeCorners(const desc::CollisionShape& s);

// A sphere around every collision shape of the body, body frame.
Sphere collisionBound(const desc::BodyDescription& body);

// The triangles of one visual, in the body frame, with the box around them (a ray that misses
// the box cannot hit one of them).
struct Cap {
  std::vector<std::array<Vec3, 3>> triangles;
  Vec3 lo = Vec3::Zero();  // m
  Vec3 hi = Vec3::Zero();  // m
};

// The robot's opaque visuals (not the marker) reaching above the marker's bottom (m, body frame):
// on the Zumo the Pixy and its post, which hide the marker's top seen from the front. Visual
// meshes, not collision boxes, so that the hidden part matches the renderer's.
std::vector<Cap> capsOf(const desc::BodyDescription& body, double marker_bottom);

// Whether the ray (o, d) passes through the box [lo, hi], padded by 1 um so that a triangle on
// its face is never missed by rounding, at a distance in [0, limit].
inline bool rayMeetsBox(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi,
                        double limit) {
  const Vec3 pad = Vec3::Constant(1e-6);  // m
  return rayBoxEntry(o, d, lo - pad, hi + pad, limit).has_value();
}

// A vertical cylinder in a body frame, z from 0 to top: a cheap bound of some of its parts.
struct Column {
  double x = 0.0;       // m, axis
  double y = 0.0;       // m
  double radius = 0.0;  // m
  double top = 0.0;     // m
  // Whether the segment a-b (body frame), fattened by `margin` (m), passes through the column.
  bool crossedBy(const Vec3& a, const Vec3& b, double margin) const {
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double ox = a.x() - x, oy = a.y() - y;
    const double r = radius + margin;
    const double qa = dx * dx + dy * dy, qb = 2 * (ox * dx + oy * dy),
                 qc = ox * ox + oy * oy - r * r;
    double s0 = 0.0, s1 = 1.0;
    if (qa < 1e-18) {
      if (qc > 0) return false;
    } else {
      const double disc = qb * qb - 4 * qa * qc;
      if (disc < 0) return false;
      const double root = std::sqrt(disc);
      s0 = std::max(0.0, (-qb - root) / (2 * qa));
      s1 = std::min(1.0, (-qb + root) / (2 * qa));
      if (s0 > s1) return false;
    }
    const double z0 = a.z() + s0 * (b.z() - a.z()), z1 = a.z() + s1 * (b.z() - a.z());
    return std::min(z0, z1) <= top + margin;
  }
};

// Of columns [xa, xb) of an image row (xa >= 0), the one nearest the span's centre (xa + xb) / 2
// whose value is `value`, the left one of two as near; -1 when none is. The left half is read
// from the centre outward, then the right half only as far as it could still be strictly nearer:
// never more reads than a scan of the span, and few in a filled row.
inline int nearestColumnWith(const std::uint16_t* row, int xa, int xb, std::uint16_t value) {
  if (xa >= xb) return -1;
  const int twice_centre = xa + xb;
  const int centre_left = (twice_centre - 1) / 2;  // the centre's column, or the left of the two
  int left = centre_left;
  while (left >= xa && row[left] != value) --left;
  // Column twice_centre - 1 - left mirrors `left` about the centre: as near, so the left one wins.
  const int right_end = left >= xa ? std::min(xb, twice_centre - 1 - left) : xb;
  for (int right = centre_left + 1; right < right_end; ++right) {
    if (row[right] == value) return right;
  }
  return left >= xa ? left : -1;
}

// Two columns around a robot's collision shapes: those wholly below `split` (m: skirt, chassis,
// tracks) and the rest (marker, post, Pixy).
std::vector<Column> columnsOf(const desc::BodyDescription& body, double split);

// Entry distance of the ray (o, unit d) into the upright cylinder inscribed in the box [lo, hi]
// (the marker collar); nullopt when it misses.
std::optional<double> collarEntry(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi);

}  // namespace zt::sensors
