// Closed-form contacts for fast (physics/ internal): contacts found in the screen's plane
// (physics.fast.flat_puck_contacts, flat_robot_contacts) and bodies standing on the screen's top
// face (physics.fast.screen_plane_contacts). Written here because Bullet has neither: its compound
// algorithms test every child pair in 3-D.
#pragma once

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <vector>

class btCollisionConfiguration;
class btCollisionDispatcher;
class btCollisionShape;
class btPersistentManifold;

namespace zt::phys {

// One collision shape of a body seen from above, in an upright frame of the body: its outline (the
// convex hull of its vertices in that frame's xy plane, counter-clockwise) and its height range.
struct Outline {
  std::vector<btVector3> corners;  // m, z = 0
  btVector3 centre{0, 0, 0};       // m, z = 0: a circle in xy holding every corner...
  btScalar radius = 0;             // m, ...of this radius
  btScalar bottom = 0;             // m, lowest point
  btScalar top = 0;                // m, highest point
  int child = -1;                  // compound child index; -1 for a body of one plain shape
  // The shape in 3-D, for its contacts with the screen's top face: a sphere's centre and radius,
  // or the vertices of anything else (radius 0).
  std::vector<btVector3> vertices;  // m
  btScalar sphere_radius = 0;       // m
};

// A body's outlines and the upright frame they are in, as a pose in its collision shape's frame
// (a rigid body's shape sits in its principal frame, whose axes need not be upright).
struct Outlines {
  btTransform frame = btTransform::getIdentity();
  std::vector<Outline> parts;
};

// The outlines of a body's collision shape (a compound's children, or the shape itself) in the
// upright frame at `frame` in the shape's frame. Boxes and hulls by their vertices, spheres as a
// 16-gon, anything else by its bounding box.
Outlines outlinesOf(const btCollisionShape& shape, const btTransform& frame);

using OutlinesOf = const Outlines* (*)(const btCollisionObject*);

// What the two algorithms below share: no continuous collision detection (as for every pair in
// the twin) and manifolds of their own, made on first use and released with the pair.
class OwnManifoldsAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  using btActivatingCollisionAlgorithm::btActivatingCollisionAlgorithm;
  ~OwnManifoldsAlgorithm() override;
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override;

 protected:
  static constexpr int kSlots = 16;
  // The manifold in `slot` (0 .. kSlots - 1), made for the pair if it has none yet.
  btPersistentManifold* manifoldIn(int slot, const btCollisionObjectWrapper* body0,
                                   const btCollisionObjectWrapper* body1);
  bool hasManifold(int slot) const { return manifolds_[slot] != nullptr; }

 private:
  btPersistentManifold* manifolds_[kSlots] = {};
};

// A gliding puck cannot leave the screen's plane, so wherever it meets another body the contact
// lies in that plane: the two outlines' overlap in 2-D (separating axis over their edge normals,
// the incident edge clipped against the reference edge, as in Box2D's polygon manifold), placed at
// the middle of the shapes' shared height range, with a level normal; where a point lies deeper
// across than the vertical distance that would part the shapes (a thin plate pushed under a
// skirt's edge), the normal is vertical and that distance its depth, as Bullet's SAT chooses the
// shorter axis. This replaces Bullet's compound traversal and 3-D SAT with clipping for every
// pair a gliding puck is in (and, with physics.fast.flat_robot_contacts, for robots meeting robots
// and walls). Like Bullet's polyhedral path, a pair gets points only while its outlines overlap,
// each clipped point within the manifold's breaking threshold, and Bullet's manifold keeps them
// from step to step. One manifold a pair: a puck meets at most two of a robot's shapes at once
// (skirt circle and wedge).
class FlatContactAlgorithm : public OwnManifoldsAlgorithm {
 public:
  FlatContactAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, OutlinesOf outlines_of);

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                        btManifoldResult* out) override;

 private:
  OutlinesOf outlines_of_;
};

// The screen is a box whose top face every robot stands on, inside the arena's walls: a body's
// contacts with it are its vertices (a sphere's lowest point) at or below that face, found by
// height alone. This replaces Bullet's compound traversal, sphere-box and SAT tests of each child
// against the screen box. Each child keeps its own manifold, as under Bullet's compound algorithm
// (six track spheres need six points); like Bullet's polyhedral path, a polyhedron gets points only
// while it reaches the face, then every vertex within the breaking threshold; a sphere within it.
class ScreenPlaneAlgorithm : public OwnManifoldsAlgorithm {
 public:
  ScreenPlaneAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, OutlinesOf outlines_of,
                       bool screen_is_body1);

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                        btManifoldResult* out) override;

  // Whether every one of a body's parts has a manifold slot here (Bullet's algorithm takes the
  // pair otherwise).
  static bool handles(const Outlines& body);

 private:
  OutlinesOf outlines_of_;
  bool screen_is_body1_;
  bool face_known_ = false;
  btScalar face_ = 0;  // m, the screen's top face's height
};

// Sends each top-level pair that meets in the plane (flat) to FlatContactAlgorithm, each pair of
// a body with the screen (is_screen) to ScreenPlaneAlgorithm, and every other pair, and every
// compound's child pair, to the configuration's algorithm. A null predicate is off.
struct FlatCreateFunc : btCollisionAlgorithmCreateFunc {
  btCollisionAlgorithmCreateFunc* before = nullptr;
  bool (*flat)(const btCollisionObject*, const btCollisionObject*) = nullptr;
  bool (*is_screen)(const btCollisionObject*) = nullptr;
  OutlinesOf outlines_of = nullptr;
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
};

// The four pairings of boxes and compounds (what robots, pucks, walls and the screen are made of).
// `funcs` must outlive the dispatcher.
void useFlatContacts(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                     FlatCreateFunc (&funcs)[4],
                     bool (*flat)(const btCollisionObject*, const btCollisionObject*),
                     bool (*is_screen)(const btCollisionObject*), OutlinesOf outlines_of);

}  // namespace zt::phys
