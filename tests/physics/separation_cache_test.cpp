// The SAT separation cache changes no contact: a box slid past, into and out of a prism gives the
// same manifold points, step by step, as Bullet's own convex-convex algorithm. With speculative
// contacts, a box that could reach the prism within the step gets its contact before it touches.
#include "physics/separation_cache.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace zt::phys {
namespace {

constexpr btScalar kStep = 1.0f / 250;  // s, the twin's physics step

// A skirt-like upright 32-sided prism (r 69 mm, 25 mm high) and a 4x4 Lego brick, in a collision
// world whose dispatcher either caches separating axes or is Bullet's stock one.
struct Scene {
  explicit Scene(bool caching, btScalar speculative_steps = 0)
      : config(caching ? separationCachingConstructionInfo()
                       : btDefaultCollisionConstructionInfo()),
        dispatcher(&config),
        world(&dispatcher, &broadphase, &config) {
    create.speculative_steps = speculative_steps;
    // As the twin has it (physics_world.cpp): an absolute contact threshold, not one scaled by
    // the brick's size (0.46 mm), which would drop the speculative points.
    dispatcher.setDispatcherFlags(
        dispatcher.getDispatcherFlags() &
        ~btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD);
    if (caching) useSeparationCaching(dispatcher, create);
    world.getDispatchInfo().m_enableSatConvex = true;
    world.getDispatchInfo().m_timeStep = kStep;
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
  btCollisionObject skirt;
  btRigidBody puck{0.004f, nullptr, &box};  // kg, a moving body: its velocity sizes the window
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

// The puck beside the prism's face at +x (the face normal of the 32-gon at angle 0 lies between two
// vertices), its near face `gap` metres from it.
btTransform puckBesideTheFace(double gap) {
  const double face = 0.0697 * std::cos(std::numbers::pi / 32);  // m, centre to face
  return btTransform(btQuaternion::getIdentity(),
                     btVector3(btScalar(face + 0.0159 + gap), 0, btScalar(-0.0077)));
}

// Contacts with the puck `gap` from the face and moving along +x at `vx` (m/s), after it came
// there from 5 cm, 0.2 mm a step (a fresh pair has none).
std::vector<btScalar> contactsAt(Scene& s, double gap, double vx) {
  s.puck.setLinearVelocity(btVector3(btScalar(vx), 0, 0));
  for (double g = 0.05; g > gap; g -= 0.0002) s.contactsAt(puckBesideTheFace(g));
  return s.contactsAt(puckBesideTheFace(gap));
}

TEST(SeparationCache, APuckThatCanReachThePrismWithinTheStepGetsContactsAtItsGap) {
  Scene spec(true, 1);
  const std::vector<btScalar> c = contactsAt(spec, 0.0006, -0.4);  // 1.6 mm a step
  ASSERT_FALSE(c.empty());
  for (std::size_t i = 0; i < c.size(); i += 4)
    EXPECT_NEAR(c[i], 0.0006, 5e-5) << "point " << i / 4;
}

TEST(SeparationCache, APuckThatCannotReachThePrismWithinTheStepGetsNoContact) {
  Scene at_rest(true, 1), leaving(true, 1), slow(true, 1), off(true);
  EXPECT_TRUE(contactsAt(at_rest, 0.0006, 0.0).empty());
  EXPECT_TRUE(contactsAt(leaving, 0.0006, 0.4).empty());
  EXPECT_TRUE(contactsAt(slow, 0.0006, -0.1).empty());  // 0.4 mm a step
  EXPECT_TRUE(contactsAt(off, 0.0006, -0.4).empty());   // speculative contacts off
}

// A puck arriving 1.6 mm a step (0.4 m/s at 250 Hz) at the prism: the distance of the first step
// with a contact (negative: it is already inside).
double distanceAtFirstContact(Scene& s) {
  s.puck.setLinearVelocity(btVector3(-0.4f, 0, 0));
  for (double g = 0.0101; g > -0.01; g -= 0.4 * kStep) {
    const std::vector<btScalar> c = s.contactsAt(puckBesideTheFace(g));
    if (c.empty()) continue;
    btScalar nearest = c[0];
    for (std::size_t i = 0; i < c.size(); i += 4) nearest = std::min(nearest, c[i]);
    return nearest;
  }
  return 1.0;
}

TEST(SeparationCache, WithSpeculativeContactsAFastPuckIsMetBeforeItTouches) {
  Scene spec(true, 1), off(true);
  EXPECT_GT(distanceAtFirstContact(spec), 0.0);
  EXPECT_LT(distanceAtFirstContact(off), -0.001);
}

}  // namespace
}  // namespace zt::phys
