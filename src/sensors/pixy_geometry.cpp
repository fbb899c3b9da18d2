#include "sensors/pixy_geometry.hpp"

#include <cstdint>
#include <numbers>
#include <set>

namespace zt::sensors {
namespace {

// Unit directions: a Fibonacci sphere of 48 plus the 6 axes. Support points in these directions
// outline a mesh's silhouette to within a few percent of its size from any viewpoint.
std::vector<Vec3> supportDirections() {
  std::vector<Vec3> dirs = {Vec3::UnitX(),  -Vec3::UnitX(), Vec3::UnitY(),
                            -Vec3::UnitY(), Vec3::UnitZ(),  -Vec3::UnitZ()};
  constexpr int kSpiral = 48;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kSpiral; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kSpiral;
    const double r = std::sqrt(1.0 - z * z);
    dirs.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return dirs;
}

}  // namespace

Outline outlineOf(const desc::BodyDescription& body, const std::string& link) {
  std::vector<Vec3> verts;
  for (const desc::Visual& v : body.visuals) {
    if (!link.empty() && v.link != link) continue;
    const auto& p = v.mesh.positions;
    for (std::size_t k = 0; k + 2 < p.size(); k += 3)
      verts.push_back(v.pose * Vec3(p[k], p[k + 1], p[k + 2]));
  }
  Outline o;
  if (verts.empty()) return o;
  const Box3 box = boundsOf(verts);
  o.lo = box.min();
  o.hi = box.max();
  std::set<std::size_t> chosen;
  for (const Vec3& d : supportDirections()) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < verts.size(); ++k) {
      if (verts[k].dot(d) > verts[best].dot(d)) best = k;
    }
    chosen.insert(best);
  }
  for (std::size_t k : chosen) o.points.push_back(verts[k]);
  return o;
}

std::vector<Vec3> shapeCorners(const desc::CollisionShape& s) {
  if (s.kind == desc::ShapeKind::ConvexHull) {
    std::vector<Vec3> out;
    for (const Vec3& p : s.hull_points) out.push_back(s.pose * p);
    return out;
  }
  Vec3 half;
  if (s.kind == desc::ShapeKind::Box)
    half = 0.5 * s.box_size;
  else if (s.kind == desc::ShapeKind::Sphere)
    half = Vec3::Constant(s.radius);
  else
    half = Vec3(s.radius, s.radius, 0.5 * s.length);
  std::vector<Vec3> out;
  for (int c = 0; c < 8; ++c) {
    out.push_back(s.pose * Vec3((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(),
                                (c & 4) ? half.z() : -half.z()));
  }
  return out;
}

std::vector<Cap> capsOf(const desc::BodyDescription& body, double marker_bottom) {
  std::vector<Cap> out;
  for (const desc::Visual& v : body.visuals) {
    if (v.link == "marker" || v.rgba[3] < 1.0f) continue;
    const auto& p = v.mesh.positions;
    const auto vert = [&](std::uint32_t i) {
      return v.pose * Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    };
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 2 < p.size(); k += 3)
      top = std::max(top, vert(static_cast<std::uint32_t>(k / 3)).z());
    if (top <= marker_bottom) continue;
    Cap cap;
    const auto& idx = v.mesh.indices;
    for (std::size_t k = 0; k + 2 < idx.size(); k += 3)
      cap.triangles.push_back({vert(idx[k]), vert(idx[k + 1]), vert(idx[k + 2])});
    if (cap.triangles.empty()) continue;
    cap.lo = cap.hi = cap.triangles.front()[0];
    for (const auto& tri : cap.triangles) {
      for (const Vec3& p : tri) {
        cap.lo = cap.lo.cwiseMin(p);
        cap.hi = cap.hi.cwiseMax(p);
      }
    }
    out.push_back(std::move(cap));
  }
  return out;
}

Sphere collisionBound(const desc::BodyDescription& body) {
  std::vector<Vec3> pts;
  for (const auto& s : body.shapes) {
    const auto c = shapeCorners(s);
    pts.insert(pts.end(), c.begin(), c.end());
  }
  return boundingSphere(pts);
}

std::vector<Column> columnsOf(const desc::BodyDescription& body, double split) {
  std::vector<Column> out;
  for (bool low : {true, false}) {
    std::vector<Vec3> pts;
    for (const auto& s : body.shapes) {
      const auto c = shapeCorners(s);
      double top = -std::numeric_limits<double>::infinity();
      for (const Vec3& p : c) top = std::max(top, p.z());
      if ((top <= split) == low) pts.insert(pts.end(), c.begin(), c.end());
    }
    if (pts.empty()) continue;
    double x0 = pts[0].x(), x1 = x0, y0 = pts[0].y(), y1 = y0, top = pts[0].z();
    for (const Vec3& p : pts) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
      top = std::max(top, p.z());
    }
    Column col{0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0, top};
    for (const Vec3& p : pts)
      col.radius = std::max(col.radius, std::hypot(p.x() - col.x, p.y() - col.y));
    out.push_back(col);
  }
  return out;
}

std::optional<double> collarEntry(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi) {
  return rayUprightCylinderEntry(o, d, 0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()),
                                 0.25 * ((hi.x() - lo.x()) + (hi.y() - lo.y())), lo.z(), hi.z(),
                                 kNoLimit);
}

}  // namespace zt::sensors
