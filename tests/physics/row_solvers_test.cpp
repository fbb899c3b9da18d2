#include "physics/row_solvers.hpp"

#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

namespace zt::phys {
namespace {

// Bullet's scalar reference rows, as its solver installs them without SIMD.
struct StockRows : btSequentialImpulseConstraintSolver {
  StockRows() { setupSolverFunctions(false); }
  btSingleConstraintRowSolver generic() const { return m_resolveSingleConstraintRowGeneric; }
  btSingleConstraintRowSolver lowerLimit() const { return m_resolveSingleConstraintRowLowerLimit; }
  btSingleConstraintRowSolver split() const { return m_resolveSplitPenetrationImpulse; }
};

btSolverBody solverBody(btRigidBody* original, float scale) {
  btSolverBody b;
  b.m_worldTransform.setIdentity();
  b.m_deltaLinearVelocity = btVector3(0.01f, -0.02f, 0.03f) * scale;
  b.m_deltaAngularVelocity = btVector3(-0.4f, 0.2f, 0.1f) * scale;
  b.m_pushVelocity = btVector3(0.002f, 0.001f, -0.003f) * scale;
  b.m_turnVelocity = btVector3(0.05f, -0.01f, 0.02f) * scale;
  b.m_angularFactor = btVector3(1, 1, 1);
  b.m_linearFactor = btVector3(1, 1, 1);
  b.m_invMass = original != nullptr ? btVector3(250, 250, 250) : btVector3(0, 0, 0);
  b.m_originalBody = original;
  return b;
}

// A contact-like row between a puck (A) and a second body (B).
btSolverConstraint row(float lower, float upper) {
  btSolverConstraint c;
  c.m_contactNormal1 = btVector3(0.6f, 0.0f, 0.8f);
  c.m_contactNormal2 = -c.m_contactNormal1;
  c.m_relpos1CrossNormal = btVector3(0.004f, -0.01f, 0.002f);
  c.m_relpos2CrossNormal = btVector3(-0.003f, 0.02f, -0.001f);
  c.m_angularComponentA = btVector3(3.0f, -1.5f, 0.7f);
  c.m_angularComponentB = btVector3(-2.0f, 1.0f, -0.4f);
  c.m_jacDiagABInv = 0.0021f;
  c.m_rhs = 0.0015f;
  c.m_rhsPenetration = 0.0007f;
  c.m_cfm = 0.0f;
  c.m_appliedImpulse = 0.0004f;
  c.m_appliedPushImpulse = 0.0001f;
  c.m_lowerLimit = lower;
  c.m_upperLimit = upper;
  return c;
}

struct Outcome {
  btSolverBody a, b;
  btSolverConstraint c;
  float residual;
};

Outcome solve(btSingleConstraintRowSolver f, bool b_static, float lower, float upper) {
  static btSphereShape sphere(0.01f);
  static btRigidBody body(1.0f, nullptr, &sphere);
  Outcome o{solverBody(&body, 1.0f), solverBody(b_static ? nullptr : &body, -0.5f),
            row(lower, upper), 0.0f};
  o.residual = f(o.a, o.b, o.c);
  return o;
}

// Bit for bit: the SSE2 rows do scalar Bullet's float operations in its order.
void expectSame(const btVector3& x, const btVector3& y) {
  for (int i = 0; i < 3; ++i) EXPECT_EQ(x[i], y[i]) << i;
}

void expectSameStep(const Outcome& sse, const Outcome& ref) {
  EXPECT_EQ(sse.residual, ref.residual);
  EXPECT_EQ(sse.c.m_appliedImpulse, ref.c.m_appliedImpulse);
  EXPECT_EQ(sse.c.m_appliedPushImpulse, ref.c.m_appliedPushImpulse);
  for (const auto* pair : {&sse.a, &sse.b}) {
    const btSolverBody& r = pair == &sse.a ? ref.a : ref.b;
    expectSame(pair->m_deltaLinearVelocity, r.m_deltaLinearVelocity);
    expectSame(pair->m_deltaAngularVelocity, r.m_deltaAngularVelocity);
    expectSame(pair->m_pushVelocity, r.m_pushVelocity);
    expectSame(pair->m_turnVelocity, r.m_turnVelocity);
  }
}

TEST(Sse2Rows, UnclampedFrictionRowIsBulletsScalarRowBitForBit) {
  const StockRows stock;
  expectSameStep(solve(sse2RowGeneric, false, -1, 1), solve(stock.generic(), false, -1, 1));
}

TEST(Sse2Rows, FrictionRowClampedAtEitherLimitMatchesBulletsScalarRow) {
  const StockRows stock;
  expectSameStep(solve(sse2RowGeneric, false, 0.001f, 1), solve(stock.generic(), false, 0.001f, 1));
  expectSameStep(solve(sse2RowGeneric, false, -1, 0.0005f),
                 solve(stock.generic(), false, -1, 0.0005f));
}

TEST(Sse2Rows, ContactRowAgainstAStaticBodyLeavesTheStaticBodyAlone) {
  const StockRows stock;
  const Outcome sse = solve(sse2RowLowerLimit, true, 0, 0);
  expectSameStep(sse, solve(stock.lowerLimit(), true, 0, 0));
  expectSame(sse.b.m_deltaLinearVelocity, solverBody(nullptr, -0.5f).m_deltaLinearVelocity);
}

TEST(Sse2Rows, ContactRowClampedAtZeroMatchesBulletsScalarRow) {
  const StockRows stock;
  expectSameStep(solve(sse2RowLowerLimit, false, 0.01f, 0),
                 solve(stock.lowerLimit(), false, 0.01f, 0));
}

TEST(Sse2Rows, SplitPenetrationRowMatchesBulletsScalarRow) {
  const StockRows stock;
  expectSameStep(solve(sse2RowSplitPenetration, false, 0, 0), solve(stock.split(), false, 0, 0));
}

TEST(Sse2Rows, RowsLeaveThePaddingLaneUntouched) {
  const Outcome sse = solve(sse2RowGeneric, false, -1, 1);
  EXPECT_EQ(sse.a.m_deltaLinearVelocity.m_floats[3],
            solverBody(nullptr, 1).m_deltaLinearVelocity.m_floats[3]);
}

}  // namespace
}  // namespace zt::phys
