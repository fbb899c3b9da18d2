#include "physics/row_solvers.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/ConstraintSolver/btPoint2PointConstraint.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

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

// A heap of brick-sized boxes dropped onto a static floor, overlapping a little at the start (so
// split impulses push them apart), one of them thrown sideways (so friction rows clamp), and a
// sphere rolling into them; with `joint`, two of the boxes are pinned together, which sends the
// solver down Bullet's own sweeps; `copies` heaps stand 0.3 m apart (separate islands, whose rows
// Sse2ImpulseSolver's level order interleaves). Stepped as the twin steps: 250 Hz, 20 iterations,
// two friction directions with caching.
class Heap {
 public:
  Heap(std::unique_ptr<btSequentialImpulseConstraintSolver> solver, bool joint, int copies = 1)
      : solver_(std::move(solver)) {
    world_ = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher_, &broadphase_, solver_.get(),
                                                       &config_);
    world_->setGravity(btVector3(0, 0, -9.81f));
    btContactSolverInfo& info = world_->getSolverInfo();
    info.m_numIterations = 20;
    info.m_solverMode |=
        SOLVER_ENABLE_FRICTION_DIRECTION_CACHING | SOLVER_USE_2_FRICTION_DIRECTIONS;
    info.m_splitImpulsePenetrationThreshold = -0.0001f;  // m, the twin's: split pushes past 0.1 mm
    add(&floor_, 0.0f, btVector3(0, 0, -0.05f), btVector3(0, 0, 0));
    for (int copy = 0; copy < copies; ++copy) {
      const float x0 = 0.3f * static_cast<float>(copy);  // m
      const std::size_t first = bodies_.size();
      for (int i = 0; i < 6; ++i) {
        const float x = x0 + 0.02f * static_cast<float>(i % 3);
        const float y = 0.025f * static_cast<float>(i / 3);
        const float z = 0.0046f + 0.009f * static_cast<float>(i % 2);  // 0.2 mm into the floor
        btRigidBody* b = add(&brick_, 0.004f, btVector3(x, y, z), btVector3(0, 0, 0));
        b->getWorldTransform().setRotation(
            btQuaternion(btVector3(0, 0, 1), 0.3f * static_cast<float>(i + copy)));
      }
      bodies_[first]->setLinearVelocity(btVector3(0.4f, 0.1f * static_cast<float>(copy + 1), 0));
      add(&ball_, 0.05f, btVector3(x0 - 0.05f, 0.01f, 0.0101f), btVector3(0.3f, 0, 0));
    }
    if (joint) {
      joint_ = std::make_unique<btPoint2PointConstraint>(
          *bodies_[3], *bodies_[4], btVector3(0.01f, 0, 0), btVector3(-0.01f, 0, 0));
      world_->addConstraint(joint_.get());
    }
  }
  ~Heap() {
    if (joint_) world_->removeConstraint(joint_.get());
    for (auto& b : bodies_) world_->removeRigidBody(b.get());
  }
  Heap(const Heap&) = delete;
  Heap& operator=(const Heap&) = delete;

  void step(int n) {
    for (int i = 0; i < n; ++i) world_->stepSimulation(0.004f, 0, 0.004f);
  }
  // Every body's pose and velocity as floats, for a bitwise comparison.
  std::vector<float> state() const {
    std::vector<float> out;
    for (const auto& b : bodies_) {
      const btTransform& t = b->getWorldTransform();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.push_back(t.getBasis()[r][c]);
      for (const btVector3& v : {t.getOrigin(), b->getLinearVelocity(), b->getAngularVelocity()})
        for (int k = 0; k < 3; ++k) out.push_back(v[k]);
    }
    return out;
  }

 private:
  btRigidBody* add(btCollisionShape* shape, float mass, const btVector3& at, const btVector3& v) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo ci(mass, nullptr, shape, inertia);
    ci.m_startWorldTransform.setOrigin(at);
    ci.m_friction = 0.5f;
    bodies_.push_back(std::make_unique<btRigidBody>(ci));
    btRigidBody* b = bodies_.back().get();
    b->setLinearVelocity(v);
    b->setActivationState(DISABLE_DEACTIVATION);
    world_->addRigidBody(b);
    return b;
  }

  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btBoxShape floor_{btVector3(0.5f, 0.5f, 0.05f)};
  btBoxShape brick_{btVector3(0.0159f, 0.0159f, 0.0048f)};
  btSphereShape ball_{0.01f};
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::unique_ptr<btPoint2PointConstraint> joint_;
};

std::vector<float> heapAfter(std::unique_ptr<btSequentialImpulseConstraintSolver> solver,
                             bool joint, int steps = 250, int copies = 1) {
  Heap heap(std::move(solver), joint, copies);
  heap.step(steps);
  return heap.state();
}

void expectBitwiseEqual(const std::vector<float>& ours, const std::vector<float>& bullets) {
  ASSERT_EQ(ours.size(), bullets.size());
  for (std::size_t i = 0; i < ours.size(); ++i) EXPECT_EQ(ours[i], bullets[i]) << "value " << i;
}

TEST(Sse2Sweeps, ContactOnlyHeapEndsWhereBulletsOwnSolverLeavesItBitForBit) {
  const auto ours = heapAfter(std::make_unique<Sse2ImpulseSolver>(), false);
  const auto bullets = heapAfter(std::make_unique<btSequentialImpulseConstraintSolver>(), false);
  expectBitwiseEqual(ours, bullets);
  // The heap moved: a comparison of two resting states would prove nothing.
  EXPECT_NE(ours, heapAfter(std::make_unique<Sse2ImpulseSolver>(), false, 0));
}

TEST(Sse2Sweeps, SeparateHeapsSweptInLevelOrderEndWhereBulletsOwnSolverLeavesThem) {
  const auto ours = heapAfter(std::make_unique<Sse2ImpulseSolver>(), false, 250, 3);
  expectBitwiseEqual(
      ours, heapAfter(std::make_unique<btSequentialImpulseConstraintSolver>(), false, 250, 3));
  EXPECT_NE(ours, heapAfter(std::make_unique<Sse2ImpulseSolver>(), false, 0, 3));
}

TEST(Sse2Sweeps, HeapWithAJointGoesThroughBulletsSweepsAndMatchesThem) {
  expectBitwiseEqual(heapAfter(std::make_unique<Sse2ImpulseSolver>(), true),
                     heapAfter(std::make_unique<btSequentialImpulseConstraintSolver>(), true));
}

}  // namespace
}  // namespace zt::phys
