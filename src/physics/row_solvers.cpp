#include "physics/row_solvers.hpp"

#include <emmintrin.h>

#include <algorithm>
#include <limits>

namespace zt::phys {
namespace {

__m128 load(const btVector3& v) {
  return _mm_loadu_ps(v.m_floats);
}
void store(btVector3& v, __m128 x) {
  _mm_storeu_ps(v.m_floats, x);
}

// All bits set in x, y, z; w is Bullet's padding lane, never read by scalar Bullet and kept
// unchanged here (a product lane there could hold any value).
__m128 xyzMask() {
  return _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
}

// The two halves of the row's relative velocity, J_a . (v_a, w_a) and J_b . (v_b, w_b). The four
// dot products are summed in scalar Bullet's order, (x + y) + z, each lane one dot product after a
// transpose, so every float operation is the scalar row's and results stay bit-identical.
struct RowVelocity {
  float a;
  float b;
};
[[gnu::always_inline]] inline RowVelocity rowVelocity(const btSolverConstraint& c,
                                                      const btVector3& lin_a,
                                                      const btVector3& ang_a,
                                                      const btVector3& lin_b,
                                                      const btVector3& ang_b) {
  __m128 p0 = _mm_mul_ps(load(c.m_contactNormal1), load(lin_a));
  __m128 p1 = _mm_mul_ps(load(c.m_relpos1CrossNormal), load(ang_a));
  __m128 p2 = _mm_mul_ps(load(c.m_contactNormal2), load(lin_b));
  __m128 p3 = _mm_mul_ps(load(c.m_relpos2CrossNormal), load(ang_b));
  _MM_TRANSPOSE4_PS(p0, p1, p2, p3);  // p0 = the four x products, p1 the y, p2 the z
  const __m128 dots = _mm_add_ps(_mm_add_ps(p0, p1), p2);
  // Lane 0 = dot 0 + dot 1, lane 2 = dot 2 + dot 3 (float addition is commutative, bit for bit).
  const __m128 halves = _mm_add_ps(dots, _mm_shuffle_ps(dots, dots, _MM_SHUFFLE(2, 3, 0, 1)));
  return {_mm_cvtss_f32(halves), _mm_cvtss_f32(_mm_movehl_ps(halves, halves))};
}

// lin += normal * inv_mass * impulse * linear_factor; ang += angular * (impulse * angular_factor):
// Bullet's btSolverBody::internalApplyImpulse, on the given velocity pair. Static bodies (no
// original body) are left alone, as in Bullet.
[[gnu::always_inline]] inline void applyImpulse(const btSolverBody& body, btVector3& lin,
                                                btVector3& ang, const btVector3& normal,
                                                const btVector3& angular, float impulse) {
  if (body.m_originalBody == nullptr) return;
  const __m128 mask = xyzMask();
  const __m128 j = _mm_set1_ps(impulse);
  const __m128 dv = _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(load(normal), load(body.m_invMass)), j),
                               load(body.m_linearFactor));
  const __m128 dw = _mm_mul_ps(load(angular), _mm_mul_ps(j, load(body.m_angularFactor)));
  store(lin, _mm_add_ps(load(lin), _mm_and_ps(dv, mask)));
  store(ang, _mm_add_ps(load(ang), _mm_and_ps(dw, mask)));
}

// One projected Gauss-Seidel step of a row on the velocity pairs: the impulse change that drives
// the row's velocity to its target, clamped so the accumulated impulse stays in [lower, upper].
// Returns the row's residual, as Bullet's rows do (its early exit needs exactly zero for none).
[[gnu::always_inline]] inline float solveRow(btSolverBody& a, btSolverBody& b,
                                             const btSolverConstraint& c, float target,
                                             btSimdScalar& accumulated, float lower, float upper,
                                             btVector3& lin_a, btVector3& ang_a, btVector3& lin_b,
                                             btVector3& ang_b) {
  const RowVelocity v = rowVelocity(c, lin_a, ang_a, lin_b, ang_b);
  float delta = target - accumulated * c.m_cfm;
  delta -= v.a * c.m_jacDiagABInv;
  delta -= v.b * c.m_jacDiagABInv;
  const float sum = accumulated + delta;
  if (sum < lower) {
    delta = lower - accumulated;
    accumulated = lower;
  } else if (sum > upper) {
    delta = upper - accumulated;
    accumulated = upper;
  } else {
    accumulated = sum;
  }
  applyImpulse(a, lin_a, ang_a, c.m_contactNormal1, c.m_angularComponentA, delta);
  applyImpulse(b, lin_b, ang_b, c.m_contactNormal2, c.m_angularComponentB, delta);
  return static_cast<float>(delta * (1.0 / c.m_jacDiagABInv));  // in double, as Bullet's rows
}

[[gnu::always_inline]] inline float genericRow(btSolverBody& a, btSolverBody& b,
                                               const btSolverConstraint& c) {
  return solveRow(a, b, c, c.m_rhs, c.m_appliedImpulse, c.m_lowerLimit, c.m_upperLimit,
                  a.m_deltaLinearVelocity, a.m_deltaAngularVelocity, b.m_deltaLinearVelocity,
                  b.m_deltaAngularVelocity);
}

[[gnu::always_inline]] inline float lowerLimitRow(btSolverBody& a, btSolverBody& b,
                                                  const btSolverConstraint& c) {
  return solveRow(a, b, c, c.m_rhs, c.m_appliedImpulse, c.m_lowerLimit,
                  std::numeric_limits<float>::infinity(), a.m_deltaLinearVelocity,
                  a.m_deltaAngularVelocity, b.m_deltaLinearVelocity, b.m_deltaAngularVelocity);
}

// Split impulse: the same row on the pseudo velocities that only correct penetration.
[[gnu::always_inline]] inline float splitPenetrationRow(btSolverBody& a, btSolverBody& b,
                                                        const btSolverConstraint& c) {
  if (c.m_rhsPenetration == 0) return 0;
  return solveRow(a, b, c, c.m_rhsPenetration, c.m_appliedPushImpulse, c.m_lowerLimit,
                  std::numeric_limits<float>::infinity(), a.m_pushVelocity, a.m_turnVelocity,
                  b.m_pushVelocity, b.m_turnVelocity);
}

// btMax(residual_sq, r * r), as Bullet's sweeps accumulate it (a NaN on the right is kept).
float maxSquare(float residual_sq, float r) {
  const float sq = r * r;
  return residual_sq > sq ? residual_sq : sq;
}

}  // namespace

btScalar sse2RowGeneric(btSolverBody& a, btSolverBody& b, const btSolverConstraint& c) {
  return genericRow(a, b, c);
}

btScalar sse2RowLowerLimit(btSolverBody& a, btSolverBody& b, const btSolverConstraint& c) {
  return lowerLimitRow(a, b, c);
}

btScalar sse2RowSplitPenetration(btSolverBody& a, btSolverBody& b, const btSolverConstraint& c) {
  return splitPenetrationRow(a, b, c);
}

namespace {
// The sweeps below are Bullet's only for contact and friction rows in Bullet's own order.
bool plainContactRows(const btContactSolverInfo& info, int num_constraints, int non_contact_rows,
                      int rolling_friction_rows) {
  return num_constraints == 0 && non_contact_rows == 0 && rolling_friction_rows == 0 &&
         (info.m_solverMode &
          (SOLVER_RANDMIZE_ORDER | SOLVER_INTERLEAVE_CONTACT_AND_FRICTION_CONSTRAINTS)) == 0;
}
}  // namespace

btScalar Sse2ImpulseSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug_drawer) {
  const btScalar r = btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
      debug_drawer);
  m_resolveSingleConstraintRowGeneric = sse2RowGeneric;
  m_resolveSingleConstraintRowLowerLimit = sse2RowLowerLimit;
  m_resolveSplitPenetrationImpulse = sse2RowSplitPenetration;
  if (plainContactRows(info, num_constraints, m_tmpSolverNonContactConstraintPool.size(),
                       m_tmpSolverContactRollingFrictionConstraintPool.size())) {
    orderByLevel(m_tmpSolverContactConstraintPool, m_orderTmpConstraintPool);
    orderByLevel(m_tmpSolverContactFrictionConstraintPool, m_orderFrictionConstraintPool);
  }
  return r;
}

// Within one loop of a sweep a row writes only its own impulse and the velocities of the bodies
// it moves (applyImpulse skips static bodies, whose velocities stay zero), and reads nothing
// else that the loop writes (a friction row reads its contact's impulse, which the contact loop
// has finished). So two rows that move no body in common commute bit for bit, and any order
// that keeps the rows of each body in Bullet's order gives Bullet's floats; the residual is a
// maximum, the same in any order (a NaN aside). Level order is such an order: a row's level is
// one more than the last level of the bodies it moves, and rows go level by level, in Bullet's
// order within a level. Rows of one level move disjoint bodies, so the CPU can overlap them
// instead of waiting on each row's velocity update before the next.
void Sse2ImpulseSolver::orderByLevel(const btConstraintArray& rows,
                                     btAlignedObjectArray<int>& order) {
  const int n = rows.size();
  body_free_from_.assign(static_cast<std::size_t>(m_tmpSolverBodyPool.size()), 0);
  row_level_.resize(static_cast<std::size_t>(n));
  level_start_.assign(1, 0);  // level_start_[l + 1] counts the rows of level l, then is summed
  const auto moves = [this](int body) {
    return m_tmpSolverBodyPool[body].m_originalBody != nullptr;
  };
  for (int j = 0; j < n; ++j) {
    const int a = rows[j].m_solverBodyIdA, b = rows[j].m_solverBodyIdB;
    int& free_a = body_free_from_[static_cast<std::size_t>(a)];
    int& free_b = body_free_from_[static_cast<std::size_t>(b)];
    const int level = std::max(moves(a) ? free_a : 0, moves(b) ? free_b : 0);
    if (moves(a)) free_a = level + 1;
    if (moves(b)) free_b = level + 1;
    row_level_[static_cast<std::size_t>(j)] = level;
    const auto slot = static_cast<std::size_t>(level) + 1;
    if (slot >= level_start_.size()) level_start_.resize(slot + 1, 0);
    ++level_start_[slot];
  }
  // Counting sort by level, stable: level_start_[l] becomes the first slot of level l.
  for (std::size_t l = 1; l < level_start_.size(); ++l) level_start_[l] += level_start_[l - 1];
  for (int j = 0; j < n; ++j)
    order[level_start_[static_cast<std::size_t>(row_level_[static_cast<std::size_t>(j)])]++] = j;
}

// Bullet's solveSingleIteration for contact-only islands: every contact row (in level order,
// which gives Bullet's floats), then every friction row whose contact pushes, its limits set from
// that push.
btScalar Sse2ImpulseSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                                 int num_bodies, btPersistentManifold** manifolds,
                                                 int num_manifolds, btTypedConstraint** constraints,
                                                 int num_constraints,
                                                 const btContactSolverInfo& info,
                                                 btIDebugDraw* debug_drawer) {
  if (!plainContactRows(info, num_constraints, m_tmpSolverNonContactConstraintPool.size(),
                        m_tmpSolverContactRollingFrictionConstraintPool.size())) {
    return btSequentialImpulseConstraintSolver::solveSingleIteration(
        iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
        debug_drawer);
  }
  float residual_sq = 0.f;
  const int num_contacts = m_tmpSolverContactConstraintPool.size();
  // Past the contact iterations only joints are solved; there are none. No contact, no friction.
  if (iteration >= info.m_numIterations || num_contacts == 0) return residual_sq;
  btSolverConstraint* contacts = &m_tmpSolverContactConstraintPool[0];
  btSolverBody* solver_bodies = &m_tmpSolverBodyPool[0];
  const int* contact_order = &m_orderTmpConstraintPool[0];
  for (int j = 0; j < num_contacts; ++j) {
    const btSolverConstraint& c = contacts[contact_order[j]];
    residual_sq = maxSquare(residual_sq, lowerLimitRow(solver_bodies[c.m_solverBodyIdA],
                                                       solver_bodies[c.m_solverBodyIdB], c));
  }
  const int num_frictions = m_tmpSolverContactFrictionConstraintPool.size();
  for (int j = 0; j < num_frictions; ++j) {
    btSolverConstraint& f =
        m_tmpSolverContactFrictionConstraintPool[m_orderFrictionConstraintPool[j]];
    const btScalar push = contacts[f.m_frictionIndex].m_appliedImpulse;
    if (!(push > btScalar(0))) continue;
    f.m_lowerLimit = -(f.m_friction * push);
    f.m_upperLimit = f.m_friction * push;
    residual_sq = maxSquare(residual_sq, genericRow(solver_bodies[f.m_solverBodyIdA],
                                                    solver_bodies[f.m_solverBodyIdB], f));
  }
  return residual_sq;
}

// Bullet's split-impulse sweeps: the contact rows' penetration parts until none moves or the
// iterations run out.
void Sse2ImpulseSolver::solveGroupCacheFriendlySplitImpulseIterations(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* debug_drawer) {
  if (!plainContactRows(info, num_constraints, m_tmpSolverNonContactConstraintPool.size(),
                        m_tmpSolverContactRollingFrictionConstraintPool.size())) {
    btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySplitImpulseIterations(
        bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
        debug_drawer);
    return;
  }
  if (!info.m_splitImpulse) return;
  const int num_contacts = m_tmpSolverContactConstraintPool.size();
  for (int iteration = 0; iteration < info.m_numIterations; ++iteration) {
    float residual_sq = 0.f;
    for (int j = 0; j < num_contacts; ++j) {
      const btSolverConstraint& c = m_tmpSolverContactConstraintPool[m_orderTmpConstraintPool[j]];
      residual_sq =
          maxSquare(residual_sq, splitPenetrationRow(m_tmpSolverBodyPool[c.m_solverBodyIdA],
                                                     m_tmpSolverBodyPool[c.m_solverBodyIdB], c));
    }
    if (residual_sq <= info.m_leastSquaresResidualThreshold ||
        iteration >= info.m_numIterations - 1)
      break;
  }
}

}  // namespace zt::phys
