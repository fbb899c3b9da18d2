#pragma once
// Hand-built bodies for physics tests: the same geometry as urdf/zumo32u4.urdf in miniature
// (chassis box, 3 track spheres per side, skirt prism), a 4x4 brick box and a walled TV, so the
// tests need no URDF and their answers can be computed by hand.
#include <cmath>
#include <numbers>

#include "description/body_description.hpp"
#include "description/world_description.hpp"

namespace zt::testing {

inline constexpr double kGauge = 0.085;         // m, track centre to centre
inline constexpr double kTrackSphereR = 0.004;  // m
inline constexpr double kSkirtRadius = 0.069;   // m

inline desc::CollisionShape box(const std::string& link, Vec3 size, Vec3 centre) {
  desc::CollisionShape s;
  s.link = link;
  s.kind = desc::ShapeKind::Box;
  s.box_size = size;
  s.pose.translation() = centre;
  return s;
}

inline desc::CollisionShape sphere(const std::string& link, double r, Vec3 centre) {
  desc::CollisionShape s;
  s.link = link;
  s.kind = desc::ShapeKind::Sphere;
  s.radius = r;
  s.pose.translation() = centre;
  return s;
}

inline Eigen::Matrix3d boxInertia(double m, Vec3 size) {
  const double x = size.x() * size.x(), y = size.y() * size.y(), z = size.z() * size.z();
  return (m / 12.0 * Vec3(y + z, x + z, x + y)).asDiagonal();
}

inline desc::BodyDescription robotBody() {
  desc::BodyDescription b;
  b.name = "test_robot";
  b.mass = 0.34;
  b.com = Vec3(0, 0, 0.02);
  b.inertia = boxInertia(b.mass, Vec3(0.12, 0.12, 0.04));
  b.shapes.push_back(box("base_link", Vec3(0.086, 0.072, 0.030), Vec3(0, 0, 0.020)));
  for (double x : {-0.024, 0.0, 0.024}) {
    b.shapes.push_back(sphere("left_track", kTrackSphereR, Vec3(x, kGauge / 2, kTrackSphereR)));
    b.shapes.push_back(sphere("right_track", kTrackSphereR, Vec3(x, -kGauge / 2, kTrackSphereR)));
  }
  // Skirt as urdf/zumo32u4.urdf has it: a cylinder r 0.069 plus the tangent wedge prism to 0.119,
  // z 0.002..0.027 (docs/hardware.md §14).
  desc::CollisionShape circle;
  circle.link = "skirt";
  circle.kind = desc::ShapeKind::Cylinder;
  circle.radius = kSkirtRadius;
  circle.length = 0.025;
  circle.pose.translation() = Vec3(0, 0, 0.0145);
  b.shapes.push_back(circle);
  desc::CollisionShape wedge;
  wedge.link = "skirt";
  wedge.kind = desc::ShapeKind::ConvexHull;
  const double apex = 0.119;
  const double xt = kSkirtRadius * kSkirtRadius / apex;
  const double yt = kSkirtRadius * std::sqrt(apex * apex - kSkirtRadius * kSkirtRadius) / apex;
  for (double z : {0.002, 0.027}) {
    wedge.hull_points.emplace_back(apex, 0, z);
    wedge.hull_points.emplace_back(xt, yt, z);
    wedge.hull_points.emplace_back(xt, -yt, z);
  }
  b.shapes.push_back(wedge);
  return b;
}

inline desc::BodyDescription puckBody() {
  desc::BodyDescription b;
  b.name = "test_puck";
  b.mass = 0.0042;
  b.com = Vec3(0, 0, 0.0048);
  b.inertia = boxInertia(b.mass, Vec3(0.0318, 0.0318, 0.0096));
  b.shapes.push_back(box("puck", Vec3(0.0318, 0.0318, 0.0096), Vec3(0, 0, 0.0048)));
  return b;
}

inline desc::BodyDescription arenaBody(double w = 1.649, double h = 0.928) {
  desc::BodyDescription b;
  b.name = "test_arena";
  b.shapes.push_back(box("screen", Vec3(w, h, 0.02), Vec3(w / 2, h / 2, -0.01)));
  const double t = 0.02, wall_h = 0.03;
  b.shapes.push_back(
      box("wall_south", Vec3(w + 2 * t, t, wall_h), Vec3(w / 2, -t / 2, wall_h / 2)));
  b.shapes.push_back(
      box("wall_north", Vec3(w + 2 * t, t, wall_h), Vec3(w / 2, h + t / 2, wall_h / 2)));
  b.shapes.push_back(box("wall_west", Vec3(t, h, wall_h), Vec3(-t / 2, h / 2, wall_h / 2)));
  b.shapes.push_back(box("wall_east", Vec3(t, h, wall_h), Vec3(w + t / 2, h / 2, wall_h / 2)));
  return b;
}

// Physics at fast's rate, as the world loader gives it at fast (it takes physics.fast.rate into the
// rate); at Full, a test checks that full ignores the fast keys it sets.
inline desc::PhysicsDef physicsAtFastRate(desc::Fidelity fidelity = desc::Fidelity::Fast) {
  desc::PhysicsDef def;
  def.fidelity = fidelity;
  def.rate = desc::FastPhysicsDef{}.rate;  // Hz
  return def;
}

}  // namespace zt::testing
