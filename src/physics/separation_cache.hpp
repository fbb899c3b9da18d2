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
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  // Bullet's SAT-and-clip step on the hulls placed in scratch_.
  void satAndClip(btPersistentManifold& manifold, btManifoldResult* out);

  Scratch* scratch_ = nullptr;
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
