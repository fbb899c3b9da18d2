// Bullet's separating-axis test for two convex polyhedra, with each hull's vertices carried into
// the world frame once per test instead of once per axis (physics/ internal).
#pragma once

#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/NarrowPhaseCollision/btDiscreteCollisionDetectorInterface.h>
#include <LinearMath/btAlignedObjectArray.h>
#include <LinearMath/btTransform.h>

namespace zt::phys {

// A polyhedron placed in the world: its vertices in the world frame, computed once.
class PlacedHull {
 public:
  void place(const btConvexPolyhedron& hull, const btTransform& frame);

  const btConvexPolyhedron& hull() const { return *hull_; }
  const btTransform& frame() const { return *frame_; }
  // The smallest and largest of point . axis over the vertices, and the first vertex reaching each
  // (what btConvexPolyhedron::project returns, from the same products), with its index if asked.
  void project(const btVector3& axis, btScalar& lo, btScalar& hi, btVector3& at_lo,
               btVector3& at_hi, int* lo_index = nullptr, int* hi_index = nullptr) const;
  // Vertex i's point . axis, the very float project() computes for it.
  btScalar along(int i, const btVector3& axis) const {
    return (xs_[i] * axis.x() + ys_[i] * axis.y()) + zs_[i] * axis.z();
  }

 private:
  const btConvexPolyhedron* hull_ = nullptr;
  const btTransform* frame_ = nullptr;
  btVector3 point(int i) const;  // vertex i, m, world frame

  // The vertices in the world frame as columns, so that the products of project() vectorise;
  // padded with NaN to a multiple of 4.
  btAlignedObjectArray<btScalar> xs_, ys_, zs_;  // m
};

// btPolyhedralContactClipping::findSeparatingAxis of Bullet 3.24 (with its TEST_INTERNAL_OBJECTS
// pre-test), the same axes in the same order with the same arithmetic, so the same answer to the
// bit: false when an axis separates the hulls; otherwise `sep` is the axis of least overlap,
// pointing from b to a, and an edge-edge contact is added to `out` when two edges give it.
// Why: Bullet transforms every vertex again for every axis it tries, which was most of the
// instructions of an OC2 trial's narrow phase (the 64-point skirt prism against pucks and walls).
bool findSeparatingAxis(const PlacedHull& a, const PlacedHull& b, btVector3& sep,
                        btDiscreteCollisionDetectorInterface::Result& out);

}  // namespace zt::phys
