// Temporal coherence for Bullet's polyhedral SAT (physics/ internal).
#pragma once

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>

namespace zt::phys {

// Bullet's convex-convex algorithm with one addition: it remembers an axis that separated the
// pair's two polyhedra and, while that axis still separates them, skips the SAT and does what
// Bullet does when its SAT finds a separation (refresh the manifold's old points, add none).
// Any separating axis proves separation, and Bullet's SAT then adds nothing either, so contacts
// are unchanged (same state hashes). Why: 92 % of the SAT calls of an OC2 trial were pairs that
// do not touch (the skirt prism 2 mm above the screen slab, pucks beside a skirt). Skipping them
// saves 4-5 % of a trial's instructions (callgrind); the SAT of touching pairs (~65 k
// instructions a call against the 64-point prism) is most of what remains.
class SeparationCachingConvexAlgorithm : public btConvexConvexAlgorithm {
 public:
  using btConvexConvexAlgorithm::btConvexConvexAlgorithm;

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const btDispatcherInfo& info,
                        btManifoldResult* out) override;

  struct CreateFunc : btCollisionAlgorithmCreateFunc {
    btGjkEpaPenetrationDepthSolver depth_solver;
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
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
