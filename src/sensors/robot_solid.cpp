#include "sensors/robot_solid.hpp"

#include <algorithm>

namespace zt::sensors {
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
      return raySphereEntry(p.radius, so, sd, max_t);
    case desc::ShapeKind::Cylinder:
      return rayUprightCylinderEntry(so, sd, 0.0, 0.0, p.radius, -p.half.z(), p.half.z(), max_t);
    case desc::ShapeKind::Box:
      return rayBoxEntry(so, sd, -p.half, p.half, max_t);
    case desc::ShapeKind::ConvexHull:
      break;
  }
  return rayPolytopeEntry(p.planes, so, sd, max_t);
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
