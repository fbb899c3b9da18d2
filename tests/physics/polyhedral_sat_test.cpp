// Our separating-axis test answers exactly as Bullet's does: the same verdict, the same axis and
// the same edge-edge contact, to the bit, for a skirt-like prism against a brick and against a
// wedge-like hull at random poses around touching.
#include "physics/polyhedral_sat.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

namespace zt::phys {
namespace {

struct Recorded : btDiscreteCollisionDetectorInterface::Result {
  std::vector<btScalar> values;  // normal, point, depth of each contact, in order
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3& n, const btVector3& p, btScalar depth) override {
    values.insert(values.end(), {n.x(), n.y(), n.z(), p.x(), p.y(), p.z(), depth});
  }
};

bool sameBits(const std::vector<btScalar>& a, const std::vector<btScalar>& b) {
  if (a.size() != b.size()) return false;
  return a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(btScalar)) == 0;
}

std::vector<btScalar> components(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

void prismPoints(btConvexHullShape& hull, int sides, double r, double half_height) {
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * std::numbers::pi * (i + 0.5) / sides;
    for (double z : {-half_height, half_height})
      hull.addPoint(btVector3(btScalar(r * std::cos(a)), btScalar(r * std::sin(a)), btScalar(z)),
                    false);
  }
  hull.recalcLocalAabb();
  hull.initializePolyhedralFeatures();
}

btTransform randomPose(std::mt19937& rng, double reach, double tilt) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  btQuaternion q(btVector3(btScalar(u(rng)), btScalar(u(rng)), btScalar(1.0)).normalized(),
                 btScalar(std::abs(u(rng)) * tilt));
  q = q * btQuaternion(btVector3(0, 0, 1), btScalar(u(rng) * std::numbers::pi));
  return btTransform(
      q, btVector3(btScalar(u(rng) * reach), btScalar(u(rng) * reach), btScalar(u(rng) * 0.02)));
}

// Runs both tests on 4000 random poses of `b` around `a`, which must reach both verdicts and the
// edge-edge branch, so that every path was compared.
void expectSameAnswers(const btConvexPolyhedron& a, const btConvexPolyhedron& b, double reach) {
  const int pairs = 4000;
  int overlapping = 0, with_edge_contact = 0;
  std::mt19937 rng(7);
  const btTransform ta = randomPose(rng, 0.005, 0.05);
  for (int k = 0; k < pairs; ++k) {
    const btTransform tb = randomPose(rng, reach, k % 2 == 0 ? 0.05 : 1.2);
    btVector3 sep_bullet(0, 0, 0), sep_ours(0, 0, 0);
    Recorded out_bullet, out_ours;
    const bool bullet =
        btPolyhedralContactClipping::findSeparatingAxis(a, b, ta, tb, sep_bullet, out_bullet);
    PlacedHull pa, pb;
    pa.place(a, ta);
    pb.place(b, tb);
    const bool ours = findSeparatingAxis(pa, pb, sep_ours, out_ours);
    ASSERT_EQ(bullet, ours) << "pair " << k;
    ASSERT_TRUE(sameBits(out_bullet.values, out_ours.values)) << "pair " << k;
    if (!bullet) continue;
    ++overlapping;
    if (!out_bullet.values.empty()) ++with_edge_contact;
    ASSERT_TRUE(sameBits(components(sep_bullet), components(sep_ours))) << "pair " << k;
  }
  EXPECT_GT(overlapping, pairs / 20);
  EXPECT_LT(overlapping, pairs - pairs / 20);
  EXPECT_GT(with_edge_contact, 10);
}

TEST(PolyhedralSat, GivesBulletsVerdictAxisAndEdgeContactForAPrismAgainstABrick) {
  btConvexHullShape prism;
  prismPoints(prism, 32, 0.0697, 0.0125);
  btBoxShape brick(btVector3(0.0159f, 0.0159f, 0.0048f));
  brick.initializePolyhedralFeatures();
  expectSameAnswers(*prism.getConvexPolyhedron(), *brick.getConvexPolyhedron(), 0.09);
}

TEST(PolyhedralSat, GivesBulletsVerdictAxisAndEdgeContactForTwoHulls) {
  btConvexHullShape prism, wedge;
  prismPoints(prism, 32, 0.0697, 0.0125);
  for (const btVector3& p :
       {btVector3(0.06f, 0.03f, 0), btVector3(0.06f, -0.03f, 0), btVector3(0.1f, 0, 0),
        btVector3(0.06f, 0.03f, 0.02f), btVector3(0.06f, -0.03f, 0.02f), btVector3(0.1f, 0, 0.02f)})
    wedge.addPoint(p, false);
  wedge.recalcLocalAabb();
  wedge.initializePolyhedralFeatures();
  expectSameAnswers(*prism.getConvexPolyhedron(), *wedge.getConvexPolyhedron(), 0.12);
}

}  // namespace
}  // namespace zt::phys
