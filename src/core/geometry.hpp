#pragma once
// Geometry several folders measure shapes with: the 2-D convex hull (footprints seen from above,
// outlines projected into an image), a convex solid's face planes, where a ray enters a box, a
// convex polytope, a sphere, an upright cylinder or a triangle, and bounding volumes of points.
// Frames and units are the caller's (metres in every use today).
#include <array>
#include <optional>
#include <vector>

#include "core/pose.hpp"

namespace zt {

using Vec2 = Eigen::Vector2d;

// z of (a - o) x (b - o): > 0 when o, a, b turn counter-clockwise.
double cross(const Vec2& o, const Vec2& a, const Vec2& b);

// Andrew's monotone chain: the hull counter-clockwise, no repeated end point, collinear points
// dropped; fewer than three points come back sorted by x, then y.
std::vector<Vec2> convexHull(std::vector<Vec2> points);

struct Plane {
  Vec3 normal = Vec3::UnitZ();  // unit, outward
  double offset = 0.0;          // inside is normal . x <= offset
};

// Face planes of the convex hull of points (brute force over point triples: the hulls here have
// tens of points and are built once per world). Coplanar duplicates are merged.
std::vector<Plane> hullPlanes(const std::vector<Vec3>& points);

// Entry distance of the ray (origin o, unit direction d) into a solid when it lies within
// [0, max_t]; 0 when o is inside. Box [lo, hi] by the slab test; the upright cylinder of radius r
// about (cx, cy) spans z in [z0, z1]; the sphere of radius r is centred on the origin.
std::optional<double> rayBoxEntry(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi,
                                  double max_t);
std::optional<double> rayPolytopeEntry(const std::vector<Plane>& planes, const Vec3& o,
                                       const Vec3& d, double max_t);
std::optional<double> raySphereEntry(double r, const Vec3& o, const Vec3& d, double max_t);
std::optional<double> rayUprightCylinderEntry(const Vec3& o, const Vec3& d, double cx, double cy,
                                              double r, double z0, double z1, double max_t);

// Möller-Trumbore: distance along the ray (o, d) to the triangle, when it is hit in front.
std::optional<double> rayTriangleHit(const Vec3& o, const Vec3& d, const std::array<Vec3, 3>& t);

using Box3 = Eigen::AlignedBox3d;

// The axis-aligned box of the points (empty for none).
Box3 boundsOf(const std::vector<Vec3>& points);

struct Sphere {
  Vec3 centre = Vec3::Zero();
  double radius = 0.0;
};

// A sphere holding the points: centred on their box, out to the farthest (zero for none).
Sphere boundingSphere(const std::vector<Vec3>& points);

}  // namespace zt
