// The SAT separation cache changes no contact: a box slid past, into and out of a prism gives the
// same manifold points, step by step, as Bullet's own convex-convex algorithm.
#include "physics/separation_cache.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace zt::phys {
namespace {

// A skirt-like upright 32-sided prism (r 69 mm, 25 mm high) and a 4x4 Lego brick, in a collision
// world whose dispatcher either caches separating axes or is Bullet's stock one.
struct Scene {
  explicit Scene(bool caching)
      : config(caching ? separationCachingConstructionInfo()
                       : btDefaultCollisionConstructionInfo()),
        dispatcher(&config),
        world(&dispatcher, &broadphase, &config) {
    if (caching) useSeparationCaching(dispatcher, create);
    world.getDispatchInfo().m_enableSatConvex = true;
    for (int i = 0; i < 32; ++i) {
      const double a = 2 * std::numbers::pi * (i + 0.5) / 32;
      for (double z : {-0.0125, 0.0125})
        prism.addPoint(
            btVector3(btScalar(0.0697 * std::cos(a)), btScalar(0.0697 * std::sin(a)), btScalar(z)),
            false);
    }
    prism.recalcLocalAabb();
    prism.initializePolyhedralFeatures();
    box.initializePolyhedralFeatures();
    skirt.setCollisionShape(&prism);
    puck.setCollisionShape(&box);
    world.addCollisionObject(&skirt);
    world.addCollisionObject(&puck);
  }
  ~Scene() {
    world.removeCollisionObject(&puck);
    world.removeCollisionObject(&skirt);
  }

  // Contact points (distance, world point on B) after one collision pass with the puck at `pose`.
  std::vector<btScalar> contactsAt(const btTransform& pose) {
    puck.setWorldTransform(pose);
    world.performDiscreteCollisionDetection();
    std::vector<btScalar> out;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* mf = dispatcher.getManifoldByIndexInternal(m);
      for (int i = 0; i < mf->getNumContacts(); ++i) {
        const btManifoldPoint& p = mf->getContactPoint(i);
        out.insert(out.end(), {p.getDistance(), p.getPositionWorldOnB().x(),
                               p.getPositionWorldOnB().y(), p.getPositionWorldOnB().z()});
      }
    }
    return out;
  }

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btCollisionWorld world;
  SeparationCachingConvexAlgorithm::CreateFunc create;
  btConvexHullShape prism;
  btBoxShape box{btVector3(0.0159f, 0.0159f, 0.0048f)};
  btCollisionObject skirt, puck;
};

TEST(SeparationCache, ABoxSlidIntoAndOutOfAPrismGetsBulletsOwnContacts) {
  Scene stock(false), cached(true);
  int touching_steps = 0;
  for (int step = 0; step <= 400; ++step) {
    // In from 12 cm along x with a slow yaw, 1.5 mm into the prism at the turn, then back out
    // sideways; 0.2-0.5 mm per step as a pushed puck moves.
    const double t = step / 400.0;
    const double x = t < 0.5 ? 0.12 - 0.21 * t : 0.015 + 0.1 * (t - 0.5);
    const double y = t < 0.5 ? 0.0 : 0.2 * (t - 0.5);
    btTransform pose(btQuaternion(btVector3(0, 0, 1), btScalar(0.8 * t)),
                     btVector3(btScalar(0.069 + x), btScalar(y), btScalar(-0.0077)));
    const std::vector<btScalar> a = stock.contactsAt(pose);
    const std::vector<btScalar> b = cached.contactsAt(pose);
    ASSERT_EQ(a, b) << "step " << step;
    touching_steps += a.empty() ? 0 : 1;
  }
  EXPECT_GT(touching_steps, 20);   // the path does touch
  EXPECT_LT(touching_steps, 380);  // and does part
}

}  // namespace
}  // namespace zt::phys
