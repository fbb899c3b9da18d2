#include "sensors/robot_solid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace zt::sensors {
namespace {

constexpr double kPlaneEps = 1e-7;  // m, how far a point may lie outside a face and still count

// Kay-Kajiya: the ray's interval inside every half-space, entry clipped to [0, max_t].
std::optional<double> polytopeEntry(const std::vector<Plane>& planes, const Vec3& o, const Vec3& d,
                                    double max_t) {
  double t0 = 0.0, t1 = max_t;
  for (const Plane& p : planes) {
    const double denom = p.normal.dot(d);
    const double gap = p.offset - p.normal.dot(o);  // >= 0 when o is inside this face
    if (std::abs(denom) < 1e-15) {
      if (gap < 0) return std::nullopt;
      continue;
    }
    const double t = gap / denom;
    if (denom < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

std::optional<double> sphereEntry(double r, const Vec3& o, const Vec3& d, double max_t) {
  const double b = o.dot(d), c = o.squaredNorm() - r * r;
  if (c <= 0) return 0.0;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  if (t < 0 || t > max_t) return std::nullopt;
  return t;
}

bool samePlane(const Plane& a, const Plane& b) {
  return a.normal.dot(b.normal) > 1 - 1e-9 && std::abs(a.offset - b.offset) < 1e-7;
}

}  // namespace

std::optional<double> boxEntry(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi,
                               double max_t) {
  double t0 = 0.0, t1 = max_t;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::nullopt;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

std::optional<double> uprightCylinderEntry(const Vec3& o, const Vec3& d, double cx, double cy,
                                           double r, double z0, double z1, double max_t) {
  double t0 = 0.0, t1 = max_t;
  if (std::abs(d.z()) < 1e-15) {
    if (o.z() < z0 || o.z() > z1) return std::nullopt;
  } else {
    double a = (z0 - o.z()) / d.z(), b = (z1 - o.z()) / d.z();
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  const double ox = o.x() - cx, oy = o.y() - cy;
  const double qa = d.x() * d.x() + d.y() * d.y();
  const double qb = ox * d.x() + oy * d.y();
  const double qc = ox * ox + oy * oy - r * r;
  if (qa < 1e-18) {
    if (qc > 0) return std::nullopt;
  } else {
    const double disc = qb * qb - qa * qc;
    if (disc < 0) return std::nullopt;
    const double root = std::sqrt(disc);
    t0 = std::max(t0, (-qb - root) / qa);
    t1 = std::min(t1, (-qb + root) / qa);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

std::vector<Plane> hullPlanes(const std::vector<Vec3>& pts) {
  std::vector<Plane> out;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 normal = (pts[j] - pts[i]).cross(pts[k] - pts[i]);
        if (normal.norm() < 1e-12) continue;
        normal.normalize();
        const double offset = normal.dot(pts[i]);
        bool above = false, below = false;
        for (std::size_t q = 0; q < n && !(above && below); ++q) {
          const double s = normal.dot(pts[q]) - offset;
          above = above || s > kPlaneEps;
          below = below || s < -kPlaneEps;
        }
        if (above && below) continue;
        const Plane p = above ? Plane{-normal, -offset} : Plane{normal, offset};
        if (std::none_of(out.begin(), out.end(), [&](const Plane& q) { return samePlane(p, q); }))
          out.push_back(p);
      }
    }
  }
  return out;
}

RobotSolid::RobotSolid(const desc::BodyDescription& body) {
  for (const desc::CollisionShape& s : body.shapes) {
    Part p;
    p.kind = s.kind;
    p.body_to_shape = s.pose.inverse();
    p.bound_centre = s.pose.translation();
    switch (s.kind) {
      case desc::ShapeKind::Box:
        p.half = 0.5 * s.box_size;
        p.bound_radius = p.half.norm();
        break;
      case desc::ShapeKind::Sphere:
        p.radius = s.radius;
        p.bound_radius = s.radius;
        break;
      case desc::ShapeKind::Cylinder:
        p.radius = s.radius;
        p.half = Vec3(s.radius, s.radius, 0.5 * s.length);
        p.bound_radius = p.half.norm();
        break;
      case desc::ShapeKind::ConvexHull:
        p.planes = hullPlanes(s.hull_points);
        for (const Vec3& q : s.hull_points) p.bound_radius = std::max(p.bound_radius, q.norm());
        break;
    }
    if (p.kind == desc::ShapeKind::ConvexHull && p.planes.size() < 4) continue;  // flat: no solid
    parts_.push_back(std::move(p));
  }
}

std::optional<double> RobotSolid::partEntry(const Part& p, const Vec3& o, const Vec3& d,
                                            double max_t) {
  const Vec3 so = p.body_to_shape * o, sd = p.body_to_shape.linear() * d;
  switch (p.kind) {
    case desc::ShapeKind::Sphere:
      return sphereEntry(p.radius, so, sd, max_t);
    case desc::ShapeKind::Cylinder:
      return uprightCylinderEntry(so, sd, 0.0, 0.0, p.radius, -p.half.z(), p.half.z(), max_t);
    case desc::ShapeKind::Box:
      return boxEntry(so, sd, -p.half, p.half, max_t);
    case desc::ShapeKind::ConvexHull:
      break;
  }
  return polytopeEntry(p.planes, so, sd, max_t);
}

std::optional<double> RobotSolid::entry(const Vec3& o, const Vec3& d, double max_t) const {
  std::optional<double> best;
  for (const Part& p : parts_) {
    // The ray's closest approach to the part's bounding sphere rejects most parts at once.
    const Vec3 rel = p.bound_centre - o;
    const double along = std::clamp(rel.dot(d), 0.0, best.value_or(max_t));
    if ((rel - along * d).squaredNorm() > p.bound_radius * p.bound_radius) continue;
    if (const auto t = partEntry(p, o, d, best.value_or(max_t))) best = t;
  }
  return best;
}

}  // namespace zt::sensors
