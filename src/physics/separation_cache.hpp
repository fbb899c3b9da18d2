// Temporal coherence for Bullet's polyhedral SAT (physics/ internal).
#pragma once

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>

#include "physics/polyhedral_sat.hpp"

namespace zt::phys {

// Bullet's convex-convex algorithm with one addition: it remembers an axis that separated the
// pair's two polyhedra and, while that axis still separates them, skips the SAT and does what
// Bullet does when its SAT finds a separation (refresh the manifold's old points, add none).
// Any separating axis proves separation, and Bullet's SAT then adds nothing either, so contacts
// are unchanged (same state hashes). Why: 92 % of the SAT calls of an OC2 trial were pairs that
// do not touch (the skirt prism 2 mm above the screen slab, pucks beside a skirt). Skipping them
// saves 4-5 % of a trial's instructions (callgrind). For the pairs it does test, the SAT is
// polyhedral_sat.hpp's, which gives Bullet's answer from vertices carried to the world once.
//
// With physics.speculative_steps above 0 it adds what Bullet's SAT path lacks, speculative
// contacts: two polyhedra apart now, whose surfaces could still meet within that many steps at
// their bodies' current velocities (every vertex moving with v + w x r, along each face normal),
// get the contact points of Bullet's clipping along the face normal that shows them farthest
// apart, with their positive distance. The solver lets such a contact close by its distance in a
// step and no more, so a body arriving at speed stops at contact instead of up to a step's travel
// inside the other (a Zumo at full speed moves 2.6 mm a step at 250 Hz; Bullet's SAT gives a pair
// no point until it overlaps). Bodies at rest or parting get none, so resting pairs cost nothing
// more; a pair that only an edge-edge axis shows apart gets none either (no face to clip along).
// The first call of a pair, which Bullet's algorithm handles to create the manifold, gets its
// speculative points after it; the robots' hulls reach farther in their bounding boxes
// (physics_world.cpp, ReachingHullShape) so that Bullet's compound algorithms start the pair in
// time. At 0 every test is Bullet's (same floats, same state hashes).
class SeparationCachingConvexAlgorithm : public btConvexConvexAlgorithm {
 public:
  using btConvexConvexAlgorithm::btConvexConvexAlgorithm;

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                        btManifoldResult* out) override;

  // Buffers shared by every pair of one dispatcher (Bullet collides its pairs one at a time).
  struct Scratch {
    PlacedHull a, b;
    btAlignedObjectArray<btVector3> clip_in, clip_out;
  };

  struct CreateFunc : btCollisionAlgorithmCreateFunc {
    btGjkEpaPenetrationDepthSolver depth_solver;
    Scratch scratch;
    btScalar speculative_steps = 0;  // physics.speculative_steps
    // Which pairs of bodies get speculative contacts (null: every pair), decided per pair.
    bool (*speculates)(const btCollisionObject*, const btCollisionObject*) = nullptr;
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  // Whether a face normal along which the hulls stay apart through the step was looked for.
  enum class FaceSearch : unsigned char { kNotDone, kFound, kNone };
  // Bullet's SAT-and-clip step on the hulls placed in scratch_ (and the speculative points).
  FaceSearch satAndClip(btPersistentManifold& manifold, btManifoldResult* out);
  FaceSearch speculate(btPersistentManifold& manifold, btManifoldResult* out);
  static btScalar contactThreshold(const btPersistentManifold& manifold,
                                   const btManifoldResult& out);
  void clipAlong(const btVector3& sep, btScalar max_dist, const btPersistentManifold& manifold,
                 btManifoldResult* out);

  struct Motion {
    btVector3 v{0, 0, 0};  // m/s, linear velocity
    btVector3 w{0, 0, 0};  // rad/s, angular velocity
    btVector3 c{0, 0, 0};  // m, centre of mass
  };
  static Motion motionOf(const btCollisionObjectWrapper* w);
  btScalar band(const btVector3& b_to_a) const;
  bool apartThroughStep(const btVector3& axis) const;
  bool findApartFaceNormal(btVector3& widest, btScalar& widest_gap);

  Scratch* scratch_ = nullptr;
  btScalar speculative_steps_ = 0;
  btScalar window_ = 0;  // s, this call's speculative window: steps x time step (0 = off)
  Motion motion_a_, motion_b_;
  bool has_axis_ = false;
  btVector3 axis_{0, 0, 0};  // world frame, unit
  btManifoldArray owned_;    // reused: getAllContactManifolds() would allocate on every call
};

// Bullet's default configuration with its algorithm pool sized for the class above.
btDefaultCollisionConstructionInfo separationCachingConstructionInfo();

// Makes hull-box and hull-hull pairs use SeparationCachingConvexAlgorithm (box-box keeps Bullet's
// box-box algorithm). `func` must outlive the dispatcher.
void useSeparationCaching(btCollisionDispatcher& dispatcher,
                          SeparationCachingConvexAlgorithm::CreateFunc& func);

}  // namespace zt::phys
