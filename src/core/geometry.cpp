#include "core/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace zt {
namespace {

constexpr double kPlaneEps = 1e-7;     // how far a point may lie outside a face and still count
constexpr double kParallel = 1e-15;    // |direction component| below which a ray is parallel
constexpr double kParallelSq = 1e-18;  // the same for a squared length

bool samePlane(const Plane& a, const Plane& b) {
  return a.normal.dot(b.normal) > 1 - 1e-9 && std::abs(a.offset - b.offset) < 1e-7;
}

// The plane through points i, j, k when every point lies on one side of it, facing away from
// them; nullopt for a degenerate triple or one the points straddle.
std::optional<Plane> supportingPlane(const std::vector<Vec3>& pts, std::size_t i, std::size_t j,
                                     std::size_t k) {
  Vec3 normal = (pts[j] - pts[i]).cross(pts[k] - pts[i]);
  if (normal.norm() < 1e-12) return std::nullopt;
  normal.normalize();
  const double offset = normal.dot(pts[i]);
  bool above = false, below = false;
  for (std::size_t q = 0; q < pts.size() && !(above && below); ++q) {
    const double s = normal.dot(pts[q]) - offset;
    above = above || s > kPlaneEps;
    below = below || s < -kPlaneEps;
  }
  if (above && below) return std::nullopt;
  return above ? Plane{-normal, -offset} : Plane{normal, offset};
}

}  // namespace

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

std::vector<Vec2> convexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return pts;
  std::vector<Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (const Vec2& p : pts) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

std::vector<Plane> hullPlanes(const std::vector<Vec3>& pts) {
  std::vector<Plane> out;
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        const std::optional<Plane> p = supportingPlane(pts, i, j, k);
        if (p &&
            std::none_of(out.begin(), out.end(), [&](const Plane& q) { return samePlane(*p, q); }))
          out.push_back(*p);
      }
    }
  }
  return out;
}

std::optional<double> rayBoxEntry(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi,
                                  double max_t) {
  double t0 = 0.0, t1 = max_t;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < kParallel) {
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

// Kay-Kajiya: the ray's interval inside every half-space, entry clipped to [0, max_t].
std::optional<double> rayPolytopeEntry(const std::vector<Plane>& planes, const Vec3& o,
                                       const Vec3& d, double max_t) {
  double t0 = 0.0, t1 = max_t;
  for (const Plane& p : planes) {
    const double denom = p.normal.dot(d);
    const double gap = p.offset - p.normal.dot(o);  // >= 0 when o is inside this face
    if (std::abs(denom) < kParallel) {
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

std::optional<double> raySphereEntry(double r, const Vec3& o, const Vec3& d, double max_t) {
  const double b = o.dot(d), c = o.squaredNorm() - r * r;
  if (c <= 0) return 0.0;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  if (t < 0 || t > max_t) return std::nullopt;
  return t;
}

std::optional<double> rayUprightCylinderEntry(const Vec3& o, const Vec3& d, double cx, double cy,
                                              double r, double z0, double z1, double max_t) {
  double t0 = 0.0, t1 = max_t;
  if (std::abs(d.z()) < kParallel) {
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
  if (qa < kParallelSq) {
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

std::optional<double> rayTriangleHit(const Vec3& o, const Vec3& d, const std::array<Vec3, 3>& t) {
  const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
  const Vec3 pv = d.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < kParallel) return std::nullopt;
  const double inv = 1.0 / det;
  const Vec3 tv = o - t[0];
  const double u = tv.dot(pv) * inv;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 qv = tv.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double dist = e2.dot(qv) * inv;
  if (dist < 0) return std::nullopt;
  return dist;
}

Box3 boundsOf(const std::vector<Vec3>& points) {
  Box3 box;
  for (const Vec3& p : points) box.extend(p);
  return box;
}

Sphere boundingSphere(const std::vector<Vec3>& points) {
  Sphere s;
  if (points.empty()) return s;
  s.centre = boundsOf(points).center();
  for (const Vec3& p : points) s.radius = std::max(s.radius, (p - s.centre).norm());
  return s;
}

}  // namespace zt
