// SSE2 constraint-row solvers for Bullet's sequential-impulse solver (physics/ internal).
#pragma once

#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include <vector>

namespace zt::phys {

// Debian's Bullet defines BT_USE_SSE only on Apple and Windows, so on Linux its solver runs the
// scalar reference rows. These rows do the same projected Gauss-Seidel step with SSE2 vectors
// (the x86-64 baseline) and the same float operations in the same order, so results are
// bit-identical to stock Bullet's (same state hashes), on every x86-64 machine. Summing the dot
// products in another order saved twice the instructions but changed trajectories: contact
// dynamics amplify the last-bit differences (a spinning robot's yaw rate moved by 5 %).
btScalar sse2RowGeneric(btSolverBody& a, btSolverBody& b, const btSolverConstraint& c);
btScalar sse2RowLowerLimit(btSolverBody& a, btSolverBody& b, const btSolverConstraint& c);
btScalar sse2RowSplitPenetration(btSolverBody& a, btSolverBody& b, const btSolverConstraint& c);

// Bullet's solver with the three row functions above. Bullet's setup resets the row functions
// whenever the solver mode differs from the last solve's (always on the first), so they are set
// again after every setup.
//
// For the worlds the twin builds (contacts only: no joints, no rolling friction, Bullet's row
// order) the two sweeps are ours too: Bullet's loops over the contact and friction rows, with
// the same rows and the same residual, but with the rows inlined instead of called through
// Bullet's function pointers (12 % fewer instructions in the sweeps). The rows are visited in
// level order (orderByLevel), which keeps every body's rows in Bullet's order, so the floats are
// Bullet's, but lets rows on disjoint bodies overlap in the CPU: in Bullet's order each row
// mostly waits on the velocity update of the row before it. Anything else (a joint, rolling
// friction, a randomised or interleaved order) goes to Bullet's sweeps.
class Sse2ImpulseSolver : public btSequentialImpulseConstraintSolver {
 protected:
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds,
                                btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info,
                                btIDebugDraw* debug_drawer) override;
  void solveGroupCacheFriendlySplitImpulseIterations(
      btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
      int num_manifolds, btTypedConstraint** constraints, int num_constraints,
      const btContactSolverInfo& info, btIDebugDraw* debug_drawer) override;

  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* debug_drawer) override;

 private:
  void orderByLevel(const btConstraintArray& rows, btAlignedObjectArray<int>& order);

  // Scratch of orderByLevel, kept between steps so that a step allocates nothing:
  // body_free_from_[b] is the first level at which body b has no row yet.
  std::vector<int> body_free_from_, row_level_, level_start_;
};

}  // namespace zt::phys
