// physics.fast.flat_puck_contacts: a gliding puck's contacts found in the screen's plane
// (physics/flat_contacts.hpp), against Bullet's compound and polyhedral contacts.
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "physics/flat_contacts.hpp"
#include "physics/physics_world.hpp"
#include "test_bodies.hpp"

namespace zt::phys {
namespace {

using zt::testing::arenaBody;
using zt::testing::physicsAtFastRate;
using zt::testing::puckBody;
using zt::testing::robotBody;

desc::PhysicsDef fastWith(bool flat, desc::Fidelity fidelity = desc::Fidelity::Fast) {
  desc::PhysicsDef def = physicsAtFastRate(fidelity);
  def.fast.flat_puck_contacts = flat;
  return def;
}

// Drives robot 0 straight at 0.2 m/s for `steps` steps; returns the deepest contact of any step.
double driveStraight(PhysicsWorld& world, int steps) {
  double deepest = 0.0;  // m
  for (int i = 0; i < steps; ++i) {
    world.setBeltSpeeds(0, 0.2, 0.2);  // m/s
    deepest = std::max(deepest, world.step().max_penetration);
  }
  return deepest;
}

// A brick of a compound, turned 30 degrees and raised: seen from above it is its footprint,
// counter-clockwise, and it spans its own height.
TEST(FlatPuckContacts, OutlineOfACompoundsBoxIsItsFootprintAndHeight) {
  btBoxShape box(btVector3(0.02f, 0.01f, 0.005f));
  btCompoundShape compound;
  btTransform pose(btQuaternion(btVector3(0, 0, 1), btScalar(M_PI / 6)), btVector3(0.1f, 0, 0.3f));
  compound.addChildShape(pose, &box);
  const Outlines outlines = outlinesOf(compound, btTransform::getIdentity());
  ASSERT_EQ(outlines.parts.size(), 1u);
  const Outline& o = outlines.parts.front();
  EXPECT_EQ(o.child, 0);
  EXPECT_NEAR(o.bottom, 0.295, 1e-6);
  EXPECT_NEAR(o.top, 0.305, 1e-6);
  ASSERT_EQ(o.corners.size(), 4u);
  double area = 0.0;  // m^2, shoelace: positive when counter-clockwise
  for (std::size_t i = 0; i < 4; ++i) {
    const btVector3& p = o.corners[i];
    const btVector3& q = o.corners[(i + 1) % 4];
    area += 0.5 * (p.x() * q.y() - q.x() * p.y());
  }
  EXPECT_NEAR(area, 0.04 * 0.02, 1e-9);
  EXPECT_NEAR(o.centre.x(), 0.1, 1e-6);
  EXPECT_NEAR(o.radius, std::hypot(0.02, 0.01), 1e-6);
}

// A robot driving at a puck off its line meets it with the wedge's side: the puck is turned aside
// past the skirt and left behind, where Bullet's contacts leave it to within a centimetre.
TEST(FlatPuckContacts, WedgeTurnsAPuckAsideAsBulletsContactsDo) {
  auto push = [](bool flat) {
    auto w = std::make_unique<PhysicsWorld>(fastWith(flat), arenaBody());
    w->addRobot(robotBody(), desc::DriveDef{}, Pose2{0.30, 0.46, 0.0});  // wedge tip at x 0.419
    w->addPuck(puckBody(), Pose2{0.50, 0.49, 0.0});
    driveStraight(*w, 400);  // 2 s at 0.2 m/s
    return w->puckPose(0).translation();
  };
  const Vec3 flat = push(true);
  const Vec3 bullet = push(false);
  EXPECT_GT(flat.y(), 0.46 + 0.069);  // m: beside the skirt's circle
  EXPECT_LT(flat.x(), 0.30 + 0.4);    // m: behind the robot's centre
  EXPECT_NEAR(flat.x(), bullet.x(), 0.01);
  EXPECT_NEAR(flat.y(), bullet.y(), 0.01);
  EXPECT_NEAR(flat.z(), 0.0, 1e-9);
}

// Pushed into a wall, the puck jams at its face; it is not pushed into it or through it.
TEST(FlatPuckContacts, PuckPushedIntoAWallJamsAtItsFace) {
  auto w = std::make_unique<PhysicsWorld>(fastWith(true), arenaBody());
  w->addRobot(robotBody(), desc::DriveDef{}, Pose2{1.30, 0.46, 0.0});  // wedge tip at x 1.419
  w->addPuck(puckBody(), Pose2{1.45, 0.46, 0.0});
  const double deepest = driveStraight(*w, 800);  // m; 4 s: the tip reaches the wall in 1.2 s
  EXPECT_NEAR(w->puckPose(0).translation().x(), 1.649 - 0.0159, 0.003);
  EXPECT_LT(deepest, 0.003);
}

// A struck puck hits a resting one square on: the resting one leaves along the line and the
// struck one is left slower, as with Bullet's box contacts (on a slippery screen, so that both
// still move when they are compared).
TEST(FlatPuckContacts, StruckPuckPassesItsMomentumToTheOneItHits) {
  auto strike = [](bool flat) {
    desc::PhysicsDef def = fastWith(flat);
    def.puck_friction = 0.02;
    auto w = std::make_unique<PhysicsWorld>(def, arenaBody());
    w->addPuck(puckBody(), Pose2{0.40, 0.46, 0.0});
    w->addPuck(puckBody(), Pose2{0.45, 0.46, 0.0});
    w->step();
    w->setPuckVelocity(0, Vec3(0.5, 0, 0), 0.0);
    for (int i = 0; i < 20; ++i) w->step();  // 0.1 s: they meet after ~0.04 s
    return std::make_pair(w->puckLinearVelocity(0), w->puckLinearVelocity(1));
  };
  const auto [struck, hit] = strike(true);
  EXPECT_GT(hit.x(), 0.2);  // m/s
  EXPECT_LT(struck.x(), hit.x());
  EXPECT_NEAR(hit.y(), 0.0, 1e-3);
  const auto [bullet_struck, bullet_hit] = strike(false);
  EXPECT_NEAR(hit.x(), bullet_hit.x(), 0.05);
  EXPECT_NEAR(struck.x(), bullet_struck.x(), 0.05);
}

// With flat robot contacts a robot driving into a wall stops with its wedge's tip at the wall's
// face, where Bullet's contacts stop it.
TEST(FlatPuckContacts, RobotDrivenIntoAWallStopsAtItsFaceWithFlatRobotContacts) {
  auto drive = [](bool flat) {
    desc::PhysicsDef def = fastWith(false);
    def.fast.flat_robot_contacts = flat;
    auto w = std::make_unique<PhysicsWorld>(def, arenaBody());
    w->addRobot(robotBody(), desc::DriveDef{}, Pose2{1.40, 0.46, 0.0});  // wedge tip at x 1.519
    driveStraight(*w, 400);  // 2 s at 0.2 m/s: the tip reaches the wall after ~0.65 s
    return w->robotPose(0).translation();
  };
  const Vec3 flat = drive(true);
  EXPECT_NEAR(flat.x(), 1.649 - 0.119, 0.003);  // m: the tip at the wall's face
  EXPECT_NEAR(flat.x(), drive(false).x(), 0.003);
  EXPECT_NEAR(flat.y(), 0.46, 0.002);
}

// One point of a pair's manifolds: its distance (m, < 0 overlapping) and its normal, pointing
// towards the first body.
struct PointSeen {
  btScalar distance;
  btVector3 normal;
};

// Collides two objects once, with Bullet's algorithms or with the flat ones (each object's
// Outlines at its user pointer), and returns every point of their manifolds.
std::vector<PointSeen> collideOnce(btCollisionObject& first, btCollisionObject& second, bool flat) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  FlatCreateFunc funcs[4];
  if (flat) {
    useFlatContacts(
        dispatcher, config, funcs,
        [](const btCollisionObject*, const btCollisionObject*) { return true; }, nullptr,
        [](const btCollisionObject* o) {
          return static_cast<const Outlines*>(o->getUserPointer());
        });
  }
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  world.addCollisionObject(&first);
  world.addCollisionObject(&second);
  world.performDiscreteCollisionDetection();
  std::vector<PointSeen> points;
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const btScalar towards_first = m->getBody0() == &first ? 1 : -1;
    for (int j = 0; j < m->getNumContacts(); ++j) {
      const btManifoldPoint& p = m->getContactPoint(j);
      points.push_back({p.getDistance(), towards_first * p.m_normalWorldOnB});
    }
  }
  world.removeCollisionObject(&second);
  world.removeCollisionObject(&first);
  return points;
}

// A wedge prism (apex 163 mm ahead, as the 50-degree skirt's), a compound's child whose frame is
// turned by `tilt` (rad) about y from the upright frame the outlines are built in: its top corners
// then land a float's rounding from its bottom ones in that frame, as a skirt piece's do on a
// robot, whose principal frame is not quite upright.
struct TiltedWedge {
  btConvexHullShape wedge;
  btCompoundShape robot;
  Outlines outlines;
  explicit TiltedWedge(double tilt) {
    for (const btScalar z : {0.002f, 0.027f}) {
      wedge.addPoint(btVector3(0.1633f, 0, z), false);
      wedge.addPoint(btVector3(0.0292f, 0.0625f, z), false);
      wedge.addPoint(btVector3(0.0292f, -0.0625f, z), false);
    }
    wedge.recalcLocalAabb();
    wedge.setMargin(0.0001f);
    robot.addChildShape(btTransform::getIdentity(), &wedge);
    const btTransform upright(btQuaternion(btVector3(0, 1, 0), btScalar(tilt)));
    outlines = outlinesOf(robot, upright);
  }
};

TEST(FlatPuckContacts, PrismsTopAndBottomCornersARoundingApartAreOneCorner) {
  for (int k = 1; k <= 20; ++k) {
    const TiltedWedge w(1e-7 * k);
    ASSERT_EQ(w.outlines.parts.size(), 1u);
    EXPECT_EQ(w.outlines.parts.front().corners.size(), 3u) << "tilt " << 1e-7 * k;
  }
}

// A plate overlapping that wedge's apex by 1 mm: its points closer than 0 from
// FlatContactAlgorithm.
int flatPointsOfPlateAtApex(TiltedWedge& w) {
  btBoxShape plate(btVector3(0.0159f, 0.0159f, 0.0016f));
  plate.setMargin(0.0001f);
  Outlines plate_outlines = outlinesOf(plate, btTransform::getIdentity());
  btCollisionObject robot_obj, plate_obj;
  robot_obj.setCollisionShape(&w.robot);
  plate_obj.setCollisionShape(&plate);
  // On the screen, where the world's coordinates swallow the rounding: that edge's two ends become
  // one point, and its normal is not a number.
  const btTransform at(btQuaternion::getIdentity(), btVector3(0.5f, 0.464f, 0));
  robot_obj.setWorldTransform(at * w.outlines.frame.inverse());  // the upright frame level
  plate_obj.setWorldTransform(at * btTransform(btQuaternion::getIdentity(),
                                               btVector3(0.1633f + 0.0159f - 0.001f, 0, 0.0016f)));
  robot_obj.setUserPointer(&w.outlines);
  plate_obj.setUserPointer(&plate_outlines);
  const std::vector<PointSeen> points = collideOnce(robot_obj, plate_obj, true);
  return static_cast<int>(std::count_if(points.begin(), points.end(),
                                        [](const PointSeen& p) { return p.distance < 0; }));
}

// The plate meets the apex in the plane whatever the rounding: an edge of no length between two
// such corners would have a normal pointing anywhere, a false separating axis.
TEST(FlatPuckContacts, PlateMeetsTheApexOfAPrismWhoseCornersAreARoundingApart) {
  for (int k = 1; k <= 20; ++k) {
    TiltedWedge w(1e-7 * k);
    EXPECT_GT(flatPointsOfPlateAtApex(w), 0) << "tilt " << 1e-7 * k;
  }
}

// The normal of the deepest point between a skirt-like box (its bottom 2 mm up, as the skirt's)
// and a plate (3.2 mm) pushed `under` (m) beneath its edge, from the plate towards the box: with
// Bullet's algorithms, or with FlatContactAlgorithm.
btVector3 normalOfPlateUnderAnEdge(double under, bool flat) {
  Outlines box_outlines, plate_outlines;
  btBoxShape box(btVector3(0.05f, 0.05f, 0.0125f));
  btBoxShape plate(btVector3(0.0159f, 0.0159f, 0.0016f));
  box.setMargin(0.0001f);
  plate.setMargin(0.0001f);
  btCompoundShape robot, puck;  // compounds, as the twin's bodies are
  robot.addChildShape(btTransform::getIdentity(), &box);
  puck.addChildShape(btTransform::getIdentity(), &plate);
  box_outlines = outlinesOf(robot, btTransform::getIdentity());
  plate_outlines = outlinesOf(puck, btTransform::getIdentity());
  btCollisionObject robot_obj, plate_obj;
  robot_obj.setCollisionShape(&robot);
  plate_obj.setCollisionShape(&puck);
  robot_obj.setWorldTransform(
      btTransform(btQuaternion::getIdentity(), btVector3(0.5f, 0.5f, 0.0145f)));
  plate_obj.setWorldTransform(
      btTransform(btQuaternion::getIdentity(),
                  btVector3(btScalar(0.5 + 0.05 + 0.0159 - under), 0.5f, 0.0016f)));
  robot_obj.setUserPointer(&box_outlines);
  plate_obj.setUserPointer(&plate_outlines);
  btVector3 normal(0, 0, 0);
  btScalar deepest = 0;  // m
  for (const PointSeen& p : collideOnce(robot_obj, plate_obj, flat)) {
    if (p.distance < deepest) {
      deepest = p.distance;
      normal = p.normal;  // from the plate towards the box
    }
  }
  return normal;
}

// 1 mm under the edge (less than the 1.2 mm of height they share) the plate is pushed out
// sideways; 3 mm under it, parting them vertically is shorter and the separating axis is
// vertical, as Bullet's box-box contact finds it (the twin lays that normal level between a
// skirt and a puck, PhysicsWorld's keepShellNormalLevel; between two pucks it parts nothing).
TEST(FlatPuckContacts, PlateDeeperUnderAnEdgeThanTheirSharedHeightMeetsItVertically) {
  for (const bool flat : {false, true}) {
    const btVector3 shallow = normalOfPlateUnderAnEdge(0.001, flat);
    EXPECT_NEAR(shallow.x(), -1.0, 1e-3) << (flat ? "flat" : "Bullet");  // back towards the box
    const btVector3 deep = normalOfPlateUnderAnEdge(0.003, flat);
    EXPECT_NEAR(deep.z(), 1.0, 1e-3) << (flat ? "flat" : "Bullet");
  }
}

desc::PhysicsDef onScreenPlane(bool plane) {
  desc::PhysicsDef def = fastWith(false);
  def.fast.screen_plane_contacts = plane;
  return def;
}

// On the screen's top face a robot stands on its six track spheres where Bullet's sphere-box
// contacts stand it, and drives the same distance.
TEST(ScreenPlaneContacts, RobotStandsAndDrivesAsOnBulletsSphereBoxContacts) {
  auto drive = [](bool plane) {
    auto w = std::make_unique<PhysicsWorld>(onScreenPlane(plane), arenaBody());
    w->addRobot(robotBody(), desc::DriveDef{}, Pose2{0.40, 0.46, 0.0});
    driveStraight(*w, 400);  // 2 s at 0.2 m/s
    return w->robotPose(0).translation();
  };
  const Vec3 plane = drive(true);
  const Vec3 bullet = drive(false);
  EXPECT_GT(plane.x(), 0.40 + 0.3);  // m: most of the belts' 0.4 m
  EXPECT_NEAR(plane.x(), bullet.x(), 0.002);
  EXPECT_NEAR(plane.y(), bullet.y(), 0.001);
  EXPECT_NEAR(plane.z(), bullet.z(), 1e-4);
}

// A puck that does not glide rests on the screen's face on its four bottom corners, at the
// height Bullet's box-box contacts hold it.
TEST(ScreenPlaneContacts, NonGlidingPuckRestsOnTheFaceAtBulletsHeight) {
  auto rest = [](bool plane) {
    desc::PhysicsDef def = onScreenPlane(plane);
    def.fast.gliding_pucks = false;
    auto w = std::make_unique<PhysicsWorld>(def, arenaBody());
    w->addPuck(puckBody(), Pose2{0.5, 0.5, 0.3}, 0.002);  // dropped from 2 mm
    for (int i = 0; i < 200; ++i) w->step();
    return w->puckPose(0);
  };
  const Iso3 plane = rest(true);
  EXPECT_NEAR(plane.translation().z(), rest(false).translation().z(), 1e-4);
  EXPECT_NEAR(plane.translation().z(), 0.0, 5e-4);
  EXPECT_NEAR(Eigen::AngleAxisd(plane.linear()).angle(), 0.3, 1e-3);  // level, not tipped
}

// A body of more shapes than the screen-plane algorithm has slots for is left to Bullet's
// algorithm whole: this one stands on its 17th shape only, and it stays on the screen.
TEST(ScreenPlaneContacts, BodyOfManyShapesStandsOnItsLastOne) {
  desc::BodyDescription body = puckBody();
  body.shapes.clear();
  for (int i = 0; i < 16; ++i) {
    body.shapes.push_back(zt::testing::box("puck", Vec3(0.01, 0.01, 0.005),
                                           Vec3(0.01 * (i % 4), 0.01 * (i / 4), 0.05)));
  }
  body.shapes.push_back(
      zt::testing::box("puck", Vec3(0.04, 0.04, 0.01), Vec3(0.015, 0.015, 0.005)));
  desc::PhysicsDef def = onScreenPlane(true);
  def.fast.gliding_pucks = false;
  auto w = std::make_unique<PhysicsWorld>(def, arenaBody());
  w->addPuck(body, Pose2{0.5, 0.5, 0.0}, 0.002);
  for (int i = 0; i < 200; ++i) w->step();  // 1 s
  EXPECT_NEAR(w->puckPose(0).translation().z(), 0.0, 5e-4);
}

// Full ignores the keys; at fast each changes how a robot meets a puck or the screen.
TEST(FlatPuckContacts, OnlyFastFindsContactsFlat) {
  auto hash = [](const desc::PhysicsDef& def) {
    PhysicsWorld w(def, arenaBody());
    w.addRobot(robotBody(), desc::DriveDef{}, Pose2{0.40, 0.46, 0.0});
    w.addPuck(puckBody(), Pose2{0.50, 0.46, 0.0});
    driveStraight(w, 100);
    return w.stateHash();
  };
  desc::PhysicsDef full_plane = onScreenPlane(true);
  full_plane.fidelity = desc::Fidelity::Full;
  const std::uint64_t full = hash(fastWith(false, desc::Fidelity::Full));
  EXPECT_EQ(hash(fastWith(true, desc::Fidelity::Full)), full);
  EXPECT_EQ(hash(full_plane), full);
  EXPECT_NE(hash(fastWith(true)), hash(fastWith(false)));
  EXPECT_NE(hash(onScreenPlane(true)), hash(onScreenPlane(false)));
  desc::PhysicsDef full_robots = fastWith(false, desc::Fidelity::Full);
  full_robots.fast.flat_robot_contacts = true;
  EXPECT_EQ(hash(full_robots), full);
}

}  // namespace
}  // namespace zt::phys
