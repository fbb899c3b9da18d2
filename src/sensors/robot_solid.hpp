#pragma once
// A robot's collision shapes as exact solids for the geometric Pixy's line-of-sight tests: the
// entry distance of a ray in the robot's body frame, computed in closed form per shape (slabs for
// boxes, face planes for convex hulls, quadrics for cylinders and spheres: core/geometry.hpp). It
// replaces a Bullet ray query per sample ray: that walked the whole broadphase (pucks, arena) and
// ran a GJK convex cast per shape, and was half of a 16-robot trial's time (perf).
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "core/pose.hpp"
#include "description/body_description.hpp"

namespace zt::sensors {

class RobotSolid {
 public:
  explicit RobotSolid(const desc::BodyDescription& body);

  // Distance along the ray (origin o, unit direction d, body frame) at which it first enters one
  // of the shapes, when that is within [0, max_t] m; a ray starting inside a shape enters at 0.
  std::optional<double> entry(const Vec3& o, const Vec3& d, double max_t) const;

  std::size_t partCount() const { return parts_.size(); }

 private:
  struct Part {
    desc::ShapeKind kind = desc::ShapeKind::Box;
    Iso3 body_to_shape = Iso3::Identity();
    Vec3 half = Vec3::Zero();          // m, box half extents; cylinder (r, r, length / 2)
    double radius = 0.0;               // m, sphere and cylinder
    std::vector<Plane> planes;         // convex hull faces
    Vec3 bound_centre = Vec3::Zero();  // m, body frame: a sphere around the part
    double bound_radius = 0.0;         // m
  };
  static std::optional<double> partEntry(const Part& p, const Vec3& o, const Vec3& d, double max_t);
  std::vector<Part> parts_;
};

}  // namespace zt::sensors
