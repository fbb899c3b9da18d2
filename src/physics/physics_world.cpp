#include "physics/physics_world.hpp"

#include <BulletCollision/CollisionDispatch/btSphereBoxCollisionAlgorithm.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>

#include "physics/flat_contacts.hpp"
#include "physics/row_solvers.hpp"
#include "physics/separation_cache.hpp"

namespace zt::phys {
namespace {

// Contact materials: which friction coefficient a pair of surfaces gets, and which contacts are
// track belts (conveyor contacts).
enum class Material : std::uint8_t { Screen, Wall, LeftTrack, RightTrack, RobotShell, Puck, Count };
constexpr int kMaterials = static_cast<int>(Material::Count);
// m (negative: a depth), contacts deeper than this are pushed apart by Bullet's split-impulse pass
// (positions only); the -4 cm default would never act at mm scale.
constexpr double kSplitImpulseDepth = -0.0001;
constexpr double kGravity = 9.81;  // m/s^2, downwards

bool isTrack(Material m) {
  return m == Material::LeftTrack || m == Material::RightTrack;
}

// A sphere in the body's frame that holds one collision shape, its margin included.
struct Bound {
  btVector3 centre;  // m
  btScalar radius;   // m
};

// Attached to every btCollisionObject as its user pointer.
struct BodyInfo {
  BodyRef ref;
  std::vector<Material> child_material;  // per compound child; [0] for a plain shape
  std::vector<float> child_bottom;       // m, lowest point of each child above the body origin
  std::vector<float> child_top;          // m, highest point
  std::vector<Bound> bounds;             // one per compound child (childBound)
  Outlines outlines;                     // flat and screen-plane contacts: seen from above
  bool flat = false;                     // meets others in the screen's plane (meetsFlat)
  float bottom(int child) const { return child_bottom[clampChild(child)]; }
  float top(int child) const { return child_top[clampChild(child)]; }
  std::size_t clampChild(int child) const {
    return child < 0 || child >= static_cast<int>(child_bottom.size())
               ? 0
               : static_cast<std::size_t>(child);
  }
  Material material(int child_index) const {
    if (child_index < 0 || child_index >= static_cast<int>(child_material.size())) {
      return child_material.front();
    }
    return child_material[static_cast<std::size_t>(child_index)];
  }
};

btVector3 toBt(const Vec3& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()),
                   static_cast<btScalar>(v.z()));
}
Vec3 toEigen(const btVector3& v) {
  return Vec3(v.x(), v.y(), v.z());
}

btTransform toBt(const Iso3& t) {
  const Quat q(t.rotation());
  return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                  static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                     toBt(Vec3(t.translation())));
}
Iso3 toEigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Iso3 out = Iso3::Identity();
  out.linear() = Quat(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = toEigen(t.getOrigin());
  return out;
}

Iso3 planarPose(const Pose2& p, double z) {
  Iso3 t = Iso3::Identity();
  t.linear() = Eigen::AngleAxisd(p.yaw, Vec3::UnitZ()).toRotationMatrix();
  t.translation() = Vec3(p.x, p.y, z);
  return t;
}

// m/s: Bullet's own restitution velocity threshold at full (btContactSolverInfo's default).
constexpr double kBulletRestitutionThreshold = 0.2;

double restitutionThreshold(const desc::PhysicsDef& def) {
  return def.fidelity == desc::Fidelity::Fast ? def.fast.restitution_threshold
                                              : kBulletRestitutionThreshold;
}

// Sides of the prism a cylinder collides as at full fidelity: its faces lie on the cylinder, its
// edges at most r (1/cos(pi/N) - 1) = 0.33 mm outside it at r = 69 mm. The SAT's edge-edge axes
// grow with the sides, so they cost; fast uses physics.fast.cylinder_sides (16: 1.35 mm).
constexpr int kCylinderSides = 32;

int cylinderSides(const desc::PhysicsDef& def) {
  return def.fidelity == desc::Fidelity::Fast ? def.fast.cylinder_sides : kCylinderSides;
}

// Points of a z-axis cylinder's circumscribed prism: its faces lie on the cylinder.
std::vector<Vec3> cylinderPrism(double radius, double length, int sides) {
  std::vector<Vec3> pts;
  const double r = radius / std::cos(std::numbers::pi / sides);
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * std::numbers::pi * (i + 0.5) / sides;
    for (double z : {-0.5 * length, 0.5 * length})
      pts.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return pts;
}

const BodyInfo& infoOf(const btCollisionObject* o) {
  return *static_cast<const BodyInfo*>(o->getUserPointer());
}

bool isWall(const BodyInfo& info) {
  return info.ref.kind == BodyKind::Arena && info.child_material.front() == Material::Wall;
}

// physics.fast.flat_puck_contacts / flat_robot_contacts: which pairs meet in the screen's plane.
bool meetsFlat(const btCollisionObject* a, const btCollisionObject* b) {
  const BodyInfo& ia = infoOf(a);
  const BodyInfo& ib = infoOf(b);
  auto flatPuck = [](const BodyInfo& i) { return i.flat && i.ref.kind == BodyKind::Puck; };
  auto flatRobot = [](const BodyInfo& i) { return i.flat && i.ref.kind == BodyKind::Robot; };
  if (flatPuck(ia) || flatPuck(ib)) return true;
  return (flatRobot(ia) && (flatRobot(ib) || isWall(ib))) ||
         (flatRobot(ib) && (flatRobot(ia) || isWall(ia)));
}

const Outlines* outlinesOfBody(const btCollisionObject* o) {
  return &infoOf(o).outlines;
}

bool isScreen(const btCollisionObject* o) {
  const BodyInfo& info = infoOf(o);
  return info.ref.kind == BodyKind::Arena && info.child_material.front() == Material::Screen;
}

// Bullet's pool of collision algorithms, its elements sized for the largest of ours.
btDefaultCollisionConstructionInfo collisionConstructionInfo() {
  btDefaultCollisionConstructionInfo ci = separationCachingConstructionInfo();
  ci.m_customCollisionAlgorithmMaxElementSize = std::max(
      {ci.m_customCollisionAlgorithmMaxElementSize, static_cast<int>(sizeof(FlatContactAlgorithm)),
       static_cast<int>(sizeof(ScreenPlaneAlgorithm))});
  return ci;
}

// Speculative contacts between two robots made the OC2 trial's squeezes worse (README *Health*:
// seeds 1-48, 0.24 % of steps over 2 mm with them, 0.18 % without, 0.17 % with none at all): two
// polygonal skirts are closest along no face normal of either, so their speculative normal is off
// the line between them, and two heavy bodies held apart a few mm early pinch the pucks between
// them. Robots meet pucks, walls and the screen with them; each other without.
bool notTwoRobots(const btCollisionObject* a, const btCollisionObject* b) {
  const auto* ia = static_cast<const BodyInfo*>(a->getUserPointer());
  const auto* ib = static_cast<const BodyInfo*>(b->getUserPointer());
  return ia == nullptr || ib == nullptr || ia->ref.kind != BodyKind::Robot ||
         ib->ref.kind != BodyKind::Robot;
}

// A convex hull whose bounding box reaches farther by `reach`. Bullet's compound algorithms test
// a pair of children only while their boxes overlap, and create its manifold the first time; with
// the box alone, a skirt arriving at 2.6 mm a step was first tested already inside a puck, too late
// for a speculative contact. The box is all that changes: contacts come from the hull's points.
class ReachingHullShape final : public btConvexHullShape {
 public:
  void setReach(btScalar reach) { reach_ = reach; }
  void getAabb(const btTransform& t, btVector3& lo, btVector3& hi) const override {
    btConvexHullShape::getAabb(t, lo, hi);
    const btVector3 pad(reach_, reach_, reach_);
    lo -= pad;
    hi += pad;
  }

 private:
  btScalar reach_ = 0;  // m
};

// A convex hull of the given points. Every pair a hull meets is polyhedron against polyhedron, and
// the SAT path measures the raw points, so the points are the surface; the margin only pads GJK.
std::unique_ptr<btConvexHullShape> hullShape(const std::vector<Vec3>& points, double margin) {
  auto hull = std::make_unique<ReachingHullShape>();
  for (const Vec3& p : points) hull->addPoint(toBt(p), false);
  hull->setMargin(static_cast<btScalar>(margin));
  hull->recalcLocalAabb();
  return hull;
}

// The sphere around a shape placed at t: about the middle of its vertices for a polyhedron, its
// own for a sphere, about its box otherwise; the radius reaches its farthest point and margin.
Bound childBound(const btCollisionShape& shape, const btTransform& t) {
  if (shape.getShapeType() == SPHERE_SHAPE_PROXYTYPE) {
    return {t.getOrigin(), static_cast<const btSphereShape&>(shape).getRadius()};
  }
  btVector3 lo, hi;
  if (!shape.isPolyhedral()) {
    shape.getAabb(t, lo, hi);
    return {(lo + hi) * btScalar(0.5), (hi - lo).length() * btScalar(0.5)};
  }
  const auto& poly = static_cast<const btPolyhedralConvexShape&>(shape);
  std::vector<btVector3> vertices(static_cast<std::size_t>(poly.getNumVertices()));
  for (int i = 0; i < poly.getNumVertices(); ++i) {
    poly.getVertex(i, vertices[static_cast<std::size_t>(i)]);
    vertices[static_cast<std::size_t>(i)] = t * vertices[static_cast<std::size_t>(i)];
  }
  lo = hi = vertices.front();
  for (const btVector3& v : vertices) {
    lo.setMin(v);
    hi.setMax(v);
  }
  Bound b{(lo + hi) * btScalar(0.5), 0};
  for (const btVector3& v : vertices) b.radius = std::max(b.radius, (v - b.centre).length());
  b.radius += poly.getMargin();
  return b;
}

std::vector<Bound> childBounds(const btCollisionShape& shape) {
  if (!shape.isCompound()) return {childBound(shape, btTransform::getIdentity())};
  const auto& compound = static_cast<const btCompoundShape&>(shape);
  std::vector<Bound> bounds;
  for (int i = 0; i < compound.getNumChildShapes(); ++i)
    bounds.push_back(childBound(*compound.getChildShape(i), compound.getChildTransform(i)));
  return bounds;
}

btScalar squaredDistanceToSegment(const btVector3& p, const btVector3& a, const btVector3& b) {
  const btVector3 ab = b - a;
  const btScalar len_sq = ab.length2();
  const btScalar along =
      len_sq > 0 ? btClamped((p - a).dot(ab) / len_sq, btScalar(0), btScalar(1)) : btScalar(0);
  return (a + ab * along - p).length2();
}

// Boxes and hulls get polyhedral features and cylinders become prisms, so every robot-puck pair is
// polyhedron against polyhedron and collides by SAT + face clipping (m_enableSatConvex). Bullet's
// GJK/EPA misses a flat puck face pressed against the skirt cylinder or a hull until it is 4-8 mm
// deep (tests/physics: PuckFacePressedOnTheSkirtGivesAContactAtOnce).
std::unique_ptr<btCollisionShape> makeShape(const desc::CollisionShape& s, double margin,
                                            int cylinder_sides) {
  switch (s.kind) {
    case desc::ShapeKind::Box: {
      auto box = std::make_unique<btBoxShape>(toBt(s.box_size * 0.5));
      box->setMargin(static_cast<btScalar>(margin));  // inside the box: its size is kept
      box->initializePolyhedralFeatures();
      return box;
    }
    case desc::ShapeKind::Sphere:
      return std::make_unique<btSphereShape>(static_cast<btScalar>(s.radius));  // margin = radius
    case desc::ShapeKind::Cylinder: {
      auto prism = hullShape(cylinderPrism(s.radius, s.length, cylinder_sides), margin);
      prism->initializePolyhedralFeatures();
      return prism;
    }
    case desc::ShapeKind::ConvexHull: {
      auto hull = hullShape(s.hull_points, margin);
      hull->initializePolyhedralFeatures();
      return hull;
    }
  }
  return nullptr;
}

// Principal frame of a body: origin at the COM, axes along the inertia eigenvectors (right-handed).
struct PrincipalFrame {
  Iso3 in_body = Iso3::Identity();
  Vec3 moments = Vec3::Zero();  // kg m^2
};

PrincipalFrame principalFrame(const desc::BodyDescription& body) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(body.inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  PrincipalFrame f;
  f.in_body.linear() = axes;
  f.in_body.translation() = body.com;
  f.moments = eig.eigenvalues().cwiseMax(1e-12);
  return f;
}

std::uint64_t fnvBytes(std::uint64_t h, const void* data, std::size_t n) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= bytes[i];
    h *= 0x100000001B3ull;
  }
  return h;
}

}  // namespace

struct PhysicsWorld::Impl {
  struct Robot {
    btRigidBody* body = nullptr;
    Iso3 principal_in_body = Iso3::Identity();
    Iso3 body_in_principal = Iso3::Identity();  // its inverse, kept: robotPose() is hot
    btVector3 local_forward;                    // body-frame +x in the rigid body's principal frame
    double steering_efficiency = 1.0;
    double contact_left = 0.0;  // m/s, belt speeds as applied at the contacts
    double contact_right = 0.0;
    TrackTraction traction;
  };
  struct Puck {
    btRigidBody* body = nullptr;
    Iso3 principal_in_body = Iso3::Identity();
    Iso3 body_in_principal = Iso3::Identity();  // its inverse, kept: puckPose() is hot
    // physics.fast.gliding_pucks: what the screen's friction takes from it each step.
    btScalar speed_loss = 0;  // m/s a step: mu g dt
    btScalar spin_loss = 0;   // rad/s a step: mu m g r dt / I_zz, r the footprint's corner radius
  };

  class TrackedWorld : public btDiscreteDynamicsWorld {
   public:
    TrackedWorld(Impl& impl, btDispatcher* d, btBroadphaseInterface* b, btConstraintSolver* s,
                 btCollisionConfiguration* c)
        : btDiscreteDynamicsWorld(d, b, s, c), impl_(impl) {}

   protected:
    // Runs after this step's collision detection and before the solve: the only point where
    // contact friction directions and surface velocities can be set for this step.
    void solveConstraints(btContactSolverInfo& info) override {
      if (impl_.bare) {
        impl_.driveBeltsOnly();
        btDiscreteDynamicsWorld::solveConstraints(info);
        return;
      }
      impl_.glide();
      impl_.prepareContacts();
      btDiscreteDynamicsWorld::solveConstraints(info);
      impl_.collectTraction();
    }

   private:
    Impl& impl_;
  };

  desc::PhysicsDef def;
  bool bare = false;
  double dt = 1.0 / 240.0;
  std::int64_t steps = 0;
  btScalar friction[kMaterials][kMaterials] = {};

  btDefaultCollisionConfiguration config{collisionConstructionInfo()};
  btCollisionDispatcher dispatcher{&config};
  SeparationCachingConvexAlgorithm::CreateFunc separation_caching;   // physics/separation_cache.hpp
  btSphereBoxCollisionAlgorithm::CreateFunc sphere_box, box_sphere;  // useClosedFormSphereBox()
  FlatCreateFunc flat[4];                                            // physics/flat_contacts.hpp
  btDbvtBroadphase broadphase;
  Sse2ImpulseSolver solver;  // physics/row_solvers.hpp
  std::unique_ptr<TrackedWorld> world;

  std::deque<BodyInfo> infos;  // stable addresses: user pointers
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMotionState>> motion_states;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<Robot> robots;
  std::vector<Puck> pucks;

  StepHealth health;

  Impl(const desc::PhysicsDef& physics, Mode mode) : def(physics), bare(mode == Mode::Bare) {
    dt = 1.0 / def.rate;
    // Process-wide Bullet globals, set before any shape or proxy (docs/engineering-notes.md §4).
    gContactBreakingThreshold = static_cast<btScalar>(def.contact_breaking_threshold);
    gDbvtMargin = static_cast<btScalar>(def.broadphase_margin);
    // s a body must stay below its sleeping thresholds before it sleeps; Bullet's 2 s kept about
    // 15 of 40 pucks awake in an OC2 trial. At 0.5 s a released puck (< 5 mm/s) moves < 2.5 mm
    // more before it sleeps; -24 % instructions in a 4-robot trial's first 6 s, ~5-15 % over
    // 240 s, tests and health figures unchanged or better (docs/benchmark-history.md).
    gDeactivationTime = btScalar(0.5);
    // Absolute, not relative, contact threshold: the relative one (angular-motion disc x 2 mm,
    // about 40 um for a puck) drops a contact point as soon as the bodies part by a hair, so
    // resting and pushing contacts would be rebuilt every step instead of persisting.
    dispatcher.setDispatcherFlags(
        dispatcher.getDispatcherFlags() &
        ~btCollisionDispatcher::CD_USE_RELATIVE_CONTACT_BREAKING_THRESHOLD);
    separation_caching.speculative_steps = static_cast<btScalar>(def.speculative_steps);
    separation_caching.speculates = notTwoRobots;
    useSeparationCaching(dispatcher, separation_caching);
    useClosedFormSphereBox();
    if (flatContacts() || screenPlaneContacts()) {
      useFlatContacts(dispatcher, config, flat, flatContacts() ? meetsFlat : nullptr,
                      screenPlaneContacts() ? isScreen : nullptr, outlinesOfBody);
    }
    world = std::make_unique<TrackedWorld>(*this, &dispatcher, &broadphase, &solver, &config);
    world->setGravity(btVector3(0, 0, btScalar(-kGravity)));
    world->getDispatchInfo().m_enableSatConvex = true;
    btContactSolverInfo& info = world->getSolverInfo();
    info.m_numIterations = def.solver_iterations;
    info.m_warmstartingFactor = static_cast<btScalar>(def.warmstart_factor);
    // Conveyor contacts need the solver to keep our friction directions and constrain both.
    info.m_solverMode |=
        SOLVER_ENABLE_FRICTION_DIRECTION_CACHING | SOLVER_USE_2_FRICTION_DIRECTIONS;
    info.m_splitImpulsePenetrationThreshold = btScalar(kSplitImpulseDepth);
    info.m_restitutionVelocityThreshold = btScalar(restitutionThreshold(def));
    fillFrictionTable();
  }

  ~Impl() {
    for (auto& b : bodies) world->removeRigidBody(b.get());
  }

  // The track spheres stand on the screen box: by default Bullet sends a sphere-box pair to GJK,
  // about 5 400 instructions per pair and step (7.6 % of an OC2 trial, 10 % with 16 robots). Its
  // closed-form sphere-box algorithm (the centre clamped into the box; the nearest face when the
  // centre is inside) gives the same contact geometry (sphere radius plus box margin, one point)
  // exactly rather than to GJK's tolerance, in 870. Bullet fixed it (commit 394bb10) but left it
  // unregistered because it "changes behavior in subtle ways" (bullet3 PR #2916); measured here in
  // README *Benchmark* and *Health*.
  void useClosedFormSphereBox() {
    box_sphere.m_swapped = true;
    dispatcher.registerCollisionCreateFunc(SPHERE_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
                                           &sphere_box);
    dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, SPHERE_SHAPE_PROXYTYPE,
                                           &box_sphere);
  }

  // physics.fast.planar: a body turns about the vertical only (Bullet scales each world-frame
  // component of its angular velocity change by the factor). Measured in docs/fidelity.md: the
  // robot then no longer drives straight, so it is off by default.
  void makePlanarIfAsked(btRigidBody& body) const {
    if (def.fidelity == desc::Fidelity::Fast && def.fast.planar)
      body.setAngularFactor(btVector3(0, 0, 1));
  }

  void setPair(Material a, Material b, double mu) {
    friction[static_cast<int>(a)][static_cast<int>(b)] = static_cast<btScalar>(mu);
    friction[static_cast<int>(b)][static_cast<int>(a)] = static_cast<btScalar>(mu);
  }

  void fillFrictionTable() {
    for (int a = 0; a < kMaterials; ++a)
      for (int b = 0; b < kMaterials; ++b)
        friction[a][b] = static_cast<btScalar>(def.skirt_friction);
    for (Material m :
         {Material::LeftTrack, Material::RightTrack, Material::RobotShell, Material::Puck}) {
      setPair(m, Material::Wall, def.wall_friction);
    }
    setPair(Material::Puck, Material::Screen, def.puck_friction);
    setPair(Material::Puck, Material::Puck, def.puck_puck_friction);
    setPair(Material::RobotShell, Material::RobotShell, def.skirt_skirt_friction);
    // Track pairs come from robots.drive.track_friction, shared by all robots (addRobot).
  }

  btRigidBody* addBody(BodyInfo info, std::unique_ptr<btCollisionShape> shape, double mass,
                       const Vec3& moments, const btTransform& start,
                       const btTransform& upright = btTransform::getIdentity()) {
    info.bounds = childBounds(*shape);
    if (flatContacts() || screenPlaneContacts()) info.outlines = outlinesOf(*shape, upright);
    info.flat = (info.ref.kind == BodyKind::Puck && flatPuckContacts()) ||
                (info.ref.kind == BodyKind::Robot && flatRobotContacts());
    infos.push_back(std::move(info));
    auto state = std::make_unique<btDefaultMotionState>(start);
    btRigidBody::btRigidBodyConstructionInfo ci(static_cast<btScalar>(mass), state.get(),
                                                shape.get(), toBt(moments));
    ci.m_restitution = static_cast<btScalar>(def.restitution);
    auto body = std::make_unique<btRigidBody>(ci);
    body->setUserPointer(&infos.back());
    body->setUserIndex(static_cast<int>(bodies.size()));  // its index in `bodies`
    btRigidBody* raw = body.get();
    shapes.push_back(std::move(shape));
    motion_states.push_back(std::move(state));
    bodies.push_back(std::move(body));
    return raw;
  }

  struct Placed {
    btRigidBody* body;
    Iso3 principal_in_body;
  };

  // A robot or puck: one compound rigid body in its principal-inertia frame, body frame at pose
  // (a puck with physics.fast.plain_pucks: its one shape, centred on its centre of mass).
  Placed addDynamicBody(const desc::BodyDescription& body, BodyRef ref, const Pose2& pose,
                        double z) {
    PrincipalFrame pf = principalFrame(body);
    BodyInfo info{ref, {}, {}, {}, {}, {}};
    std::unique_ptr<btCollisionShape> shape;
    if (ref.kind == BodyKind::Puck && collidesAsPlainShape(body, pf)) {
      pf.in_body.translation() = body.shapes.front().pose.translation();
      shape = childShape(body.shapes.front(), false, info);
    } else {
      shape = compoundFor(body, pf.in_body, ref.kind == BodyKind::Robot, info);
    }
    const btTransform start = toBt(planarPose(pose, z) * pf.in_body);
    // The body frame is upright (z along the screen's normal); the principal frame need not be.
    const btTransform upright = toBt(pf.in_body.inverse());
    return {addBody(std::move(info), std::move(shape), body.mass, pf.moments, start, upright),
            pf.in_body};
  }

  // physics.fast.plain_pucks: a body of one shape whose axes are its principal axes can be that
  // shape alone once its centre of mass is moved to the shape's origin (the moments stay).
  bool collidesAsPlainShape(const desc::BodyDescription& body, const PrincipalFrame& pf) const {
    constexpr double kSameAxes = 1e-9;  // -, rotation matrix entries
    return def.fidelity == desc::Fidelity::Fast && def.fast.plain_pucks &&
           body.shapes.size() == 1 &&
           body.shapes.front().pose.linear().isApprox(pf.in_body.linear(), kSameAxes);
  }

  // m, how far ahead of its hull a body's box reaches with speculative contacts on: their window
  // at the fastest approach the twin's bodies make (a Zumo at 50:1 runs 0.98 m/s; a struck puck
  // leaves at up to about 0.7 m/s, measured). One step's worth (4 mm at 250 Hz) instead of the
  // window made the OC2 trial's squeezes worse (README *Health*).
  btScalar speculativeReach() const {
    constexpr double kFastestApproach = 1.0;  // m/s
    return static_cast<btScalar>(def.speculative_steps / def.rate * kFastestApproach);
  }

  // Merged compound in the principal frame; returns the shape and fills the child materials.
  std::unique_ptr<btCollisionShape> compoundFor(const desc::BodyDescription& body,
                                                const Iso3& principal_in_body, bool robot,
                                                BodyInfo& info) {
    auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(body.shapes.size()));
    const Iso3 body_in_principal = principal_in_body.inverse();
    for (const desc::CollisionShape& s : body.shapes) {
      auto child = childShape(s, robot, info);
      compound->addChildShape(toBt(body_in_principal * s.pose), child.get());
      shapes.push_back(std::move(child));
    }
    return compound;
  }

  // One collision shape of a body; its height range and material go into info.
  std::unique_ptr<btCollisionShape> childShape(const desc::CollisionShape& s, bool robot,
                                               BodyInfo& info) const {
    auto child = makeShape(s, def.collision_margin, cylinderSides(def));
    btVector3 lo, hi;
    child->getAabb(toBt(s.pose), lo, hi);  // in the body frame, origin on the floor
    info.child_bottom.push_back(lo.z() + child->getMargin());
    info.child_top.push_back(hi.z() - child->getMargin());
    if (auto* hull = dynamic_cast<ReachingHullShape*>(child.get()))
      hull->setReach(speculativeReach());
    info.child_material.push_back(materialOf(s, robot));
    return child;
  }

  static Material materialOf(const desc::CollisionShape& s, bool robot) {
    if (!robot) return Material::Puck;
    if (s.link == "left_track") return Material::LeftTrack;
    if (s.link == "right_track") return Material::RightTrack;
    return Material::RobotShell;
  }

  // Collision groups of gliding pucks and the screen, beside Bullet's Default (1) and Static (2)
  // filters: a gliding puck and the screen never make a pair; everything else pairs as before.
  static constexpr int kScreenGroup = 1 << 6;
  static constexpr int kGlidingPuckGroup = 1 << 7;

  bool glidingPucks() const {
    return def.fidelity == desc::Fidelity::Fast && def.fast.gliding_pucks;
  }

  // physics.fast.flat_puck_contacts: gliding pucks meet everything in the screen's plane.
  bool flatPuckContacts() const { return glidingPucks() && def.fast.flat_puck_contacts; }

  // physics.fast.flat_robot_contacts: robots meet each other and the walls in the same way.
  bool flatRobotContacts() const {
    return def.fidelity == desc::Fidelity::Fast && def.fast.flat_robot_contacts;
  }
  bool flatContacts() const { return flatPuckContacts() || flatRobotContacts(); }

  // physics.fast.screen_plane_contacts: bodies meet the screen at its top face, by height alone.
  bool screenPlaneContacts() const {
    return def.fidelity == desc::Fidelity::Fast && def.fast.screen_plane_contacts;
  }

  void addArena(const desc::BodyDescription& arena) {
    Vec3 screen_centre = Vec3::Zero();
    Vec3 screen_size = Vec3::Zero();  // m
    for (const desc::CollisionShape& s : arena.shapes) {
      if (s.link != "screen") continue;
      screen_centre = s.pose.translation();
      screen_size = s.box_size;
    }
    // One static body per shape: pucks and robots then meet plain boxes, not a compound.
    for (const desc::CollisionShape& urdf_shape : arena.shapes) {
      const bool screen = urdf_shape.link == "screen";
      const desc::CollisionShape s =
          screen ? urdf_shape : fastWall(urdf_shape, screen_centre, screen_size);
      BodyInfo info{{BodyKind::Arena, -1},
                    {screen ? Material::Screen : Material::Wall},
                    {0.0f},
                    {0.0f},
                    {},
                    {}};
      btRigidBody* b =
          addBody(std::move(info), makeShape(s, def.collision_margin, cylinderSides(def)), 0.0,
                  Vec3::Zero(), toBt(s.pose));
      if (screen && glidingPucks()) {
        world->addRigidBody(
            b, kScreenGroup,
            btBroadphaseProxy::AllFilter & ~btBroadphaseProxy::StaticFilter & ~kGlidingPuckGroup);
      } else {
        world->addRigidBody(b);
      }
    }
  }

  // physics.fast.gliding_pucks: a puck moves in the screen's plane only (it cannot lift, tip or
  // sink), and instead of the screen's contact patch (a manifold of 4 points, 12 solver rows,
  // while it is awake) the screen's Coulomb friction on its weight is taken from its velocity
  // before the solve, so contacts that push it pay for it as they would for the patch's friction.
  // The patch's friction torque is that of its 4 corner points (what full's box-box manifold
  // holds), so its spin loses mu m g r dt / I_zz with r the footprint's corner radius.
  void addGlidingPuck(Puck& puck) {
    btRigidBody& body = *puck.body;
    body.setLinearFactor(btVector3(1, 1, 0));
    body.setAngularFactor(btVector3(0, 0, 1));
    btVector3 lo, hi;  // a box's margin lies inside it, so its box is its size
    body.getCollisionShape()->getAabb(btTransform::getIdentity(), lo, hi);
    const btVector3 half = 0.5 * (hi - lo);
    const double corner = std::hypot(static_cast<double>(half.x()), static_cast<double>(half.y()));
    const double mu_g_dt = def.puck_friction * kGravity * dt;
    const double inv_izz = static_cast<double>(body.getInvInertiaDiagLocal().z());
    const double mass = 1.0 / static_cast<double>(body.getInvMass());
    puck.speed_loss = static_cast<btScalar>(mu_g_dt);
    puck.spin_loss = static_cast<btScalar>(mu_g_dt * mass * corner * inv_izz);
    world->addRigidBody(&body, kGlidingPuckGroup, btBroadphaseProxy::AllFilter & ~kScreenGroup);
  }

  // The screen's friction on each awake gliding puck, as a loss of speed and spin (never past 0).
  void glide() {
    if (!glidingPucks()) return;
    for (const Puck& p : pucks) {
      if (!p.body->isActive()) continue;
      btVector3 v = p.body->getLinearVelocity();
      v.setZ(0);
      const btScalar speed = v.length();
      p.body->setLinearVelocity(speed <= p.speed_loss ? btVector3(0, 0, 0)
                                                      : v * ((speed - p.speed_loss) / speed));
      const btScalar spin = p.body->getAngularVelocity().z();
      const btScalar left = std::max(btScalar(0), std::abs(spin) - p.spin_loss);
      p.body->setAngularVelocity(btVector3(0, 0, spin < 0 ? -left : left));
    }
  }

  // physics.fast.wall_height / wall_thickness: an axis-aligned box standing out of the screen (a
  // wall) grown upwards and away from the screen's centre along its thin axis, so its inner face
  // stays where it is. It also reaches wall_thickness past both screen edges along its length
  // (the grown walls close the corners) and as far below the screen: a puck pressed deep into a
  // wall by a squeeze is then pushed back out through the inner face, its nearest way out, never
  // along the wall by an end face into the next wall's box, nor down by the bottom face.
  desc::CollisionShape fastWall(desc::CollisionShape s, const Vec3& screen_centre,
                                const Vec3& screen_size) const {
    Vec3 centre = s.pose.translation();
    const double screen_top = screen_centre.z() + 0.5 * screen_size.z();  // m
    if (def.fidelity != desc::Fidelity::Fast || s.kind != desc::ShapeKind::Box ||
        !s.pose.linear().isIdentity(1e-9) || centre.z() + 0.5 * s.box_size.z() <= screen_top)
      return s;
    Vec3& size = s.box_size;
    const int thin = size.x() < size.y() ? 0 : 1;
    const double grow = std::max(0.0, def.fast.wall_thickness - size[thin]);
    centre[thin] += (centre[thin] < screen_centre[thin] ? -0.5 : 0.5) * grow;
    size[thin] += grow;
    const int along = 1 - thin;
    const double reach = 0.5 * screen_size[along] + def.fast.wall_thickness;  // m from the centre
    const double lo = std::min(centre[along] - 0.5 * size[along], screen_centre[along] - reach);
    const double hi = std::max(centre[along] + 0.5 * size[along], screen_centre[along] + reach);
    size[along] = hi - lo;
    centre[along] = 0.5 * (lo + hi);
    const double bottom =
        std::min(centre.z() - 0.5 * size.z(), screen_top - def.fast.wall_thickness);
    const double top = std::max(centre.z() + 0.5 * size.z(), screen_top + def.fast.wall_height);
    size.z() = top - bottom;
    centre.z() = 0.5 * (top + bottom);
    s.pose.translation() = centre;
    return s;
  }

  void prepareContacts() {
    health = StepHealth{};
    const int n = dispatcher.getNumManifolds();
    for (int i = 0; i < n; ++i) {
      btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      if (m->getNumContacts() == 0) continue;
      const auto* a = static_cast<const BodyInfo*>(m->getBody0()->getUserPointer());
      const auto* b = static_cast<const BodyInfo*>(m->getBody1()->getUserPointer());
      for (int j = 0; j < m->getNumContacts(); ++j) {
        btManifoldPoint& p = m->getContactPoint(j);
        if (-static_cast<double>(p.getDistance()) > def.max_contact_depth) {
          // A collision-detection failure, not an overlap the bodies reached: see PhysicsDef.
          m->removeContactPoint(j--);
          ++health.rejected_contacts;
          continue;
        }
        const Material ma = a->material(p.m_index0);
        const Material mb = b->material(p.m_index1);
        p.m_combinedFriction = friction[static_cast<int>(ma)][static_cast<int>(mb)];
        p.m_combinedRestitution = static_cast<btScalar>(def.restitution);
        if (ma == Material::RobotShell && mb == Material::Puck) {
          keepShellNormalLevel(p, *m->getBody0(), *a, p.m_index0, *m->getBody1(), *b, p.m_index1,
                               true);
        } else if (mb == Material::RobotShell && ma == Material::Puck) {
          keepShellNormalLevel(p, *m->getBody1(), *b, p.m_index1, *m->getBody0(), *a, p.m_index0,
                               false);
        }
        recordDepth(*a, *b, ma, mb, -static_cast<double>(p.getDistance()));
        setSplitImpulseErp(p);
        if (isTrack(ma) && !isTrack(mb) && b->ref.kind != BodyKind::Robot) {
          driveBelt(p, robots[static_cast<std::size_t>(a->ref.index)], ma, true);
        } else if (isTrack(mb) && !isTrack(ma) && a->ref.kind != BodyKind::Robot) {
          driveBelt(p, robots[static_cast<std::size_t>(b->ref.index)], mb, false);
        }
      }
    }
  }

  // The skirt, chassis and camera parts are upright walls whose bottoms sit above the screen. While
  // a puck's top is higher than such a part's bottom, the part cannot be above the puck, so a
  // steep normal between them is EPA choosing the shorter way out of a deep overlap: it would press
  // the puck into the screen and trap it under the skirt. Such normals are laid level. A puck
  // lower than the part's bottom (a skirt with clearance above the puck) keeps its true normal.
  void keepShellNormalLevel(btManifoldPoint& p, const btCollisionObject& robot_obj,
                            const BodyInfo& robot, int robot_child,
                            const btCollisionObject& puck_obj, const BodyInfo& puck, int puck_child,
                            bool robot_is_body0) {
    btVector3 n = p.m_normalWorldOnB;  // from body1 towards body0
    if (std::abs(n.z()) < btScalar(0.2)) return;
    const btTransform& rt = robot_obj.getWorldTransform();
    const btTransform& pt = puck_obj.getWorldTransform();
    const Robot& r = robots[static_cast<std::size_t>(robot.ref.index)];
    const Puck& q = pucks[static_cast<std::size_t>(puck.ref.index)];
    const btScalar robot_floor =
        rt.getOrigin().z() - btScalar(r.principal_in_body.translation().z());
    const btScalar puck_floor =
        pt.getOrigin().z() - btScalar(q.principal_in_body.translation().z());
    if (puck_floor + puck.top(puck_child) <= robot_floor + robot.bottom(robot_child)) return;
    btVector3 level(n.x(), n.y(), 0);
    if (level.length2() < btScalar(1e-6)) {
      // Straight up or down: push along the line between the two bodies instead.
      const btVector3 away =
          robot_is_body0 ? rt.getOrigin() - pt.getOrigin() : pt.getOrigin() - rt.getOrigin();
      level = btVector3(away.x(), away.y(), 0);
      if (level.length2() < btScalar(1e-12)) return;
    }
    p.m_normalWorldOnB = level.normalized();
  }

  // Bullet uses one ERP (m_erp2) both for the velocity bias of shallow contacts and for the
  // split-impulse push of deep ones. A high one on shallow contacts is a stiff Baumgarte term that
  // rocks a robot on its six track spheres (a drag of 0.5-0.7 N while cruising, measured); on deep
  // ones it only moves positions. So contact_erp acts on the deep contacts alone (of any pair:
  // leaving the track contacts out doubled the steps > 2 mm, README *Health*).
  void setSplitImpulseErp(btManifoldPoint& p) const {
    if (p.getDistance() < btScalar(kSplitImpulseDepth)) {
      p.m_contactERP = static_cast<btScalar>(def.contact_erp);
      p.m_contactPointFlags |= BT_CONTACT_FLAG_HAS_CONTACT_ERP;
    } else {
      p.m_contactPointFlags &= ~BT_CONTACT_FLAG_HAS_CONTACT_ERP;
    }
  }

  // Bare mode: the conveyor alone, so robots move as in the full model.
  void driveBeltsOnly() {
    const int n = dispatcher.getNumManifolds();
    for (int i = 0; i < n; ++i) {
      btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      const auto* a = static_cast<const BodyInfo*>(m->getBody0()->getUserPointer());
      const auto* b = static_cast<const BodyInfo*>(m->getBody1()->getUserPointer());
      if ((a->ref.kind == BodyKind::Robot) == (b->ref.kind == BodyKind::Robot)) continue;
      for (int j = 0; j < m->getNumContacts(); ++j) {
        btManifoldPoint& p = m->getContactPoint(j);
        const Material ma = a->material(p.m_index0);
        const Material mb = b->material(p.m_index1);
        if (isTrack(ma)) driveBelt(p, robots[static_cast<std::size_t>(a->ref.index)], ma, true);
        if (isTrack(mb)) driveBelt(p, robots[static_cast<std::size_t>(b->ref.index)], mb, false);
      }
    }
  }

  void recordDepth(const BodyInfo& a, const BodyInfo& b, Material ma, Material mb, double depth) {
    if (depth <= 0) return;
    health.max_penetration = std::max(health.max_penetration, depth);
    const auto pair = [&](BodyKind x, BodyKind y) {
      return (a.ref.kind == x && b.ref.kind == y) || (a.ref.kind == y && b.ref.kind == x);
    };
    if (pair(BodyKind::Robot, BodyKind::Puck)) {
      health.max_robot_puck_penetration = std::max(health.max_robot_puck_penetration, depth);
    }
    if ((ma == Material::Puck && mb == Material::Screen) ||
        (mb == Material::Puck && ma == Material::Screen)) {
      health.max_puck_screen_penetration = std::max(health.max_puck_screen_penetration, depth);
    }
  }

  // The conveyor contact (docs/engineering-notes.md §5): friction along the robot's heading drives
  // the relative velocity at the contact to the belt speed, lateral friction holds it at zero.
  void driveBelt(btManifoldPoint& p, const Robot& r, Material track, bool robot_is_body0) {
    const btVector3 forward = r.body->getWorldTransform().getBasis() * r.local_forward;
    const btVector3& n = p.m_normalWorldOnB;
    btVector3 dir1 = forward - n * forward.dot(n);
    const btScalar len = dir1.length();
    if (len < btScalar(1e-6)) return;  // contact plane perpendicular to the track
    dir1 /= len;
    const double belt = track == Material::LeftTrack ? r.contact_left : r.contact_right;
    p.m_lateralFrictionDir1 = dir1;
    p.m_lateralFrictionDir2 = dir1.cross(n);
    p.m_contactMotion1 = static_cast<btScalar>(robot_is_body0 ? belt : -belt);
    p.m_contactMotion2 = 0;
    p.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
  }

  // Sums what the solver applied along each belt: the traction the ground gave each track.
  void collectTraction() {
    for (Robot& r : robots) r.traction = TrackTraction{};
    const int n = dispatcher.getNumManifolds();
    const double inv_dt = 1.0 / dt;
    for (int i = 0; i < n; ++i) {
      btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      const auto* a = static_cast<const BodyInfo*>(m->getBody0()->getUserPointer());
      const auto* b = static_cast<const BodyInfo*>(m->getBody1()->getUserPointer());
      const bool a_robot = a->ref.kind == BodyKind::Robot;
      const bool b_robot = b->ref.kind == BodyKind::Robot;
      if (a_robot == b_robot) continue;
      const BodyInfo& robot_info = a_robot ? *a : *b;
      Robot& r = robots[static_cast<std::size_t>(robot_info.ref.index)];
      const btVector3 forward = r.body->getWorldTransform().getBasis() * r.local_forward;
      for (int j = 0; j < m->getNumContacts(); ++j) {
        const btManifoldPoint& p = m->getContactPoint(j);
        const Material mat = robot_info.material(a_robot ? p.m_index0 : p.m_index1);
        if (!isTrack(mat)) continue;
        // Body0 receives +dir1 * impulse, body1 the opposite.
        const double along = static_cast<double>(p.m_appliedImpulseLateral1) *
                             static_cast<double>(p.m_lateralFrictionDir1.dot(forward)) *
                             (a_robot ? 1.0 : -1.0) * inv_dt;
        (mat == Material::LeftTrack ? r.traction.left : r.traction.right) += along;
      }
    }
  }

  int countNonFinite() const {
    int bad = 0;
    for (const auto& b : bodies) {
      if (b->isStaticObject()) continue;
      const btTransform& t = b->getWorldTransform();
      const btVector3& o = t.getOrigin();
      const btVector3& v = b->getLinearVelocity();
      const btVector3& w = b->getAngularVelocity();
      const bool finite = std::isfinite(o.x()) && std::isfinite(o.y()) && std::isfinite(o.z()) &&
                          std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()) &&
                          std::isfinite(w.x()) && std::isfinite(w.y()) && std::isfinite(w.z());
      bad += finite ? 0 : 1;
    }
    return bad;
  }
};

PhysicsWorld::PhysicsWorld(const desc::PhysicsDef& physics, const desc::BodyDescription& arena,
                           Mode mode)
    : impl_(std::make_unique<Impl>(physics, mode)) {
  impl_->addArena(arena);
}

PhysicsWorld::~PhysicsWorld() = default;

int PhysicsWorld::addRobot(const desc::BodyDescription& body, const desc::DriveDef& drive,
                           const Pose2& pose, double z) {
  Impl& m = *impl_;
  const int index = static_cast<int>(m.robots.size());
  const Impl::Placed placed = m.addDynamicBody(body, {BodyKind::Robot, index}, pose, z);
  placed.body->setActivationState(DISABLE_DEACTIVATION);  // motors can start at any tick
  m.makePlanarIfAsked(*placed.body);
  m.world->addRigidBody(placed.body);
  for (Material t : {Material::LeftTrack, Material::RightTrack}) {
    m.setPair(t, Material::Screen, drive.track_friction);
    m.setPair(t, Material::Puck, drive.track_friction);
  }
  Impl::Robot r;
  r.body = placed.body;
  r.principal_in_body = placed.principal_in_body;
  r.body_in_principal = placed.principal_in_body.inverse();
  r.local_forward = toBt(Vec3(placed.principal_in_body.linear().transpose() * Vec3::UnitX()));
  r.steering_efficiency = drive.steering_efficiency;
  m.robots.push_back(r);
  return index;
}

int PhysicsWorld::addPuck(const desc::BodyDescription& body, const Pose2& pose, double z) {
  Impl& m = *impl_;
  const int index = static_cast<int>(m.pucks.size());
  const Impl::Placed placed = m.addDynamicBody(body, {BodyKind::Puck, index}, pose, z);
  // Bullet's sleeping thresholds (0.8 m/s, 1 rad/s) suit metre-sized bodies; a puck rests when
  // it moves less than 5 mm/s and turns less than 0.05 rad/s.
  placed.body->setSleepingThresholds(btScalar(0.005), btScalar(0.05));
  if (!m.def.sleeping) placed.body->setActivationState(DISABLE_DEACTIVATION);
  m.makePlanarIfAsked(*placed.body);
  m.pucks.push_back({placed.body, placed.principal_in_body, placed.principal_in_body.inverse()});
  if (m.glidingPucks()) {
    m.addGlidingPuck(m.pucks.back());
  } else {
    m.world->addRigidBody(placed.body);
  }
  return index;
}

void PhysicsWorld::movePuck(int puck, const Pose2& pose, double z) {
  Impl& m = *impl_;
  const Impl::Puck& p = m.pucks.at(static_cast<std::size_t>(puck));
  const btTransform t = toBt(planarPose(pose, z) * p.principal_in_body);
  p.body->setWorldTransform(t);
  p.body->setInterpolationWorldTransform(t);
  if (p.body->getMotionState() != nullptr) p.body->getMotionState()->setWorldTransform(t);
  p.body->setLinearVelocity(btVector3(0, 0, 0));
  p.body->setAngularVelocity(btVector3(0, 0, 0));
  p.body->setInterpolationLinearVelocity(btVector3(0, 0, 0));
  p.body->setInterpolationAngularVelocity(btVector3(0, 0, 0));
  p.body->clearForces();
  p.body->activate(true);
  // Contact points from the old place would be warm-started against the new one.
  m.world->getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(
      p.body->getBroadphaseHandle(), &m.dispatcher);
  m.world->updateSingleAabb(p.body);
}

void PhysicsWorld::setPuckVelocity(int puck, const Vec3& linear, double spin) {
  const Impl::Puck& p = impl_->pucks.at(static_cast<std::size_t>(puck));
  p.body->setLinearVelocity(toBt(linear));
  p.body->setAngularVelocity(btVector3(0, 0, static_cast<btScalar>(spin)));
  p.body->activate(true);
}

void PhysicsWorld::setBeltSpeeds(int robot, double left, double right) {
  Impl::Robot& r = impl_->robots.at(static_cast<std::size_t>(robot));
  // Skid-steer slip (Gazebo's steering efficiency): only part of the speed difference turns the
  // robot; the mean speed is kept.
  const double mean = 0.5 * (left + right);
  const double half_diff = 0.5 * (right - left) * r.steering_efficiency;
  r.contact_left = mean - half_diff;
  r.contact_right = mean + half_diff;
}

StepHealth PhysicsWorld::step() {
  Impl& m = *impl_;
  // maxSubSteps = 0: one step of dt, no accumulator rounding (docs/engineering-notes.md §6).
  m.world->stepSimulation(static_cast<btScalar>(m.dt), 0, static_cast<btScalar>(m.dt));
  ++m.steps;
  if (!m.bare) m.health.nan_bodies = m.countNonFinite();
  return m.health;
}

double PhysicsWorld::timeStep() const {
  return impl_->dt;
}
std::int64_t PhysicsWorld::stepCount() const {
  return impl_->steps;
}

Iso3 PhysicsWorld::robotPose(int robot) const {
  const Impl::Robot& r = impl_->robots.at(static_cast<std::size_t>(robot));
  return toEigen(r.body->getWorldTransform()) * r.body_in_principal;
}

Iso3 PhysicsWorld::puckPose(int puck) const {
  const Impl::Puck& p = impl_->pucks.at(static_cast<std::size_t>(puck));
  return toEigen(p.body->getWorldTransform()) * p.body_in_principal;
}

Vec3 PhysicsWorld::robotLinearVelocity(int robot) const {
  const Impl::Robot& r = impl_->robots.at(static_cast<std::size_t>(robot));
  const Vec3 origin = robotPose(robot).translation();
  const Vec3 com = toEigen(r.body->getWorldTransform().getOrigin());
  return toEigen(r.body->getLinearVelocity()) +
         toEigen(r.body->getAngularVelocity()).cross(origin - com);
}

Vec3 PhysicsWorld::robotAngularVelocity(int robot) const {
  return toEigen(impl_->robots.at(static_cast<std::size_t>(robot)).body->getAngularVelocity());
}

Vec3 PhysicsWorld::puckLinearVelocity(int puck) const {
  return toEigen(impl_->pucks.at(static_cast<std::size_t>(puck)).body->getLinearVelocity());
}

TrackTraction PhysicsWorld::traction(int robot) const {
  return impl_->robots.at(static_cast<std::size_t>(robot)).traction;
}

int PhysicsWorld::robotCount() const {
  return static_cast<int>(impl_->robots.size());
}
int PhysicsWorld::puckCount() const {
  return static_cast<int>(impl_->pucks.size());
}

namespace {
struct SkipBodyRayCallback : btCollisionWorld::ClosestRayResultCallback {
  SkipBodyRayCallback(const btVector3& from, const btVector3& to, const btCollisionObject* skip,
                      bool exact)
      : ClosestRayResultCallback(from, to), skip_(skip) {
    if (exact) m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (proxy->m_clientObject == skip_) return false;
    return ClosestRayResultCallback::needsCollision(proxy);
  }
  const btCollisionObject* skip_;
};
}  // namespace

std::optional<RayHit> PhysicsWorld::rayCast(const Vec3& from, const Vec3& to,
                                            std::optional<int> skip_robot,
                                            RayAccuracy accuracy) const {
  const btCollisionObject* skip =
      skip_robot ? impl_->robots.at(static_cast<std::size_t>(*skip_robot)).body : nullptr;
  SkipBodyRayCallback cb(toBt(from), toBt(to), skip, accuracy == RayAccuracy::Exact);
  impl_->world->rayTest(cb.m_rayFromWorld, cb.m_rayToWorld, cb);
  if (!cb.hasHit()) return std::nullopt;
  const auto* info = static_cast<const BodyInfo*>(cb.m_collisionObject->getUserPointer());
  return RayHit{static_cast<double>(cb.m_closestHitFraction) * (to - from).norm(), info->ref};
}

namespace {
// A robot's broadphase box is wide (its wedge swings round with it), so a compound counts only
// when one of its children's boxes reaches into the query box.
bool childReaches(const btCollisionObject& obj, const btVector3& lo, const btVector3& hi) {
  const auto* compound = dynamic_cast<const btCompoundShape*>(obj.getCollisionShape());
  if (compound == nullptr) return true;
  for (int i = 0; i < compound->getNumChildShapes(); ++i) {
    btVector3 child_lo, child_hi;
    compound->getChildShape(i)->getAabb(obj.getWorldTransform() * compound->getChildTransform(i),
                                        child_lo, child_hi);
    if (TestAabbAgainstAabb2(lo, hi, child_lo, child_hi)) return true;
  }
  return false;
}

// Bullet's aabbTest visits every overlapping proxy (process's result does not stop it); the
// bodies are collected in the order it visits them.
struct BodiesNear : btBroadphaseAabbCallback {
  BodiesNear(const btCollisionObject* skip, const btVector3& lo, const btVector3& hi,
             std::vector<int>& out)
      : skip_(skip), lo_(lo), hi_(hi), out_(out) {}
  bool process(const btBroadphaseProxy* proxy) override {
    const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    const auto* info = static_cast<const BodyInfo*>(obj->getUserPointer());
    const bool ignored = obj == skip_ || (info->ref.kind == BodyKind::Arena &&
                                          info->child_material.front() == Material::Screen);
    if (!ignored && childReaches(*obj, lo_, hi_)) out_.push_back(obj->getUserIndex());
    return true;
  }
  const btCollisionObject* skip_;
  btVector3 lo_;
  btVector3 hi_;
  std::vector<int>& out_;
};
}  // namespace

std::vector<int> PhysicsWorld::bodiesNear(const Vec3& lo, const Vec3& hi,
                                          std::optional<int> skip_robot) const {
  std::vector<int> out;
  const btCollisionObject* skip =
      skip_robot ? impl_->robots.at(static_cast<std::size_t>(*skip_robot)).body : nullptr;
  BodiesNear cb(skip, toBt(lo), toBt(hi), out);
  impl_->broadphase.aabbTest(toBt(lo), toBt(hi), cb);
  return out;
}

namespace {
bool segmentMeetsABound(const BodyInfo& info, const btTransform& pose, const btVector3& from,
                        const btVector3& to) {
  constexpr btScalar kSpare = btScalar(1e-3);  // m, far beyond the ray cast's tolerance
  const btVector3 a = pose.invXform(from), b = pose.invXform(to);  // in the body's frame
  for (const Bound& bound : info.bounds) {
    const btScalar r = bound.radius + kSpare;
    if (squaredDistanceToSegment(bound.centre, a, b) <= r * r) return true;
  }
  return false;
}
}  // namespace

bool PhysicsWorld::rayHitsAny(const std::vector<int>& bodies, const Vec3& from, const Vec3& to,
                              RayAccuracy accuracy) const {
  btTransform from_t = btTransform::getIdentity(), to_t = btTransform::getIdentity();
  from_t.setOrigin(toBt(from));
  to_t.setOrigin(toBt(to));
  // The segment's box, padded: a body whose box it misses cannot be hit (Bullet's hits lie on the
  // shapes, inside the body's box), so its ray test is skipped with the same answer.
  constexpr btScalar kPad = btScalar(1e-5);  // m, far above the float rounding of either box
  const btVector3 pad(kPad, kPad, kPad);
  btVector3 seg_lo = from_t.getOrigin(), seg_hi = from_t.getOrigin();
  seg_lo.setMin(to_t.getOrigin());
  seg_hi.setMax(to_t.getOrigin());
  seg_lo -= pad;
  seg_hi += pad;
  for (int k : bodies) {
    btRigidBody* b = impl_->bodies.at(static_cast<std::size_t>(k)).get();
    btVector3 body_lo, body_hi;
    b->getCollisionShape()->getAabb(b->getWorldTransform(), body_lo, body_hi);
    if (!TestAabbAgainstAabb2(seg_lo, seg_hi, body_lo, body_hi)) continue;
    // A box's corners reach past a round skirt: a segment that passes every child's bounding
    // sphere, with a millimetre to spare, cannot hit the body either and skips the ray cast.
    if (!segmentMeetsABound(*static_cast<const BodyInfo*>(b->getUserPointer()),
                            b->getWorldTransform(), from_t.getOrigin(), to_t.getOrigin()))
      continue;
    // What btCollisionWorld::rayTest does with each body whose box the ray crosses.
    SkipBodyRayCallback cb(from_t.getOrigin(), to_t.getOrigin(), nullptr,
                           accuracy == RayAccuracy::Exact);
    btCollisionWorld::rayTestSingle(from_t, to_t, b, b->getCollisionShape(), b->getWorldTransform(),
                                    cb);
    if (cb.hasHit()) return true;
  }
  return false;
}

std::vector<std::pair<int, int>> PhysicsWorld::touchingRobotPairs() const {
  // Walks the manifolds Bullet kept from the last step (a few per body): cheap enough for every
  // control tick, and computed only when asked, so the step itself pays nothing.
  std::vector<std::pair<int, int>> pairs;
  btCollisionDispatcher& dispatcher = impl_->dispatcher;
  const int n = dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const auto* a = static_cast<const BodyInfo*>(m->getBody0()->getUserPointer());
    const auto* b = static_cast<const BodyInfo*>(m->getBody1()->getUserPointer());
    if (a == nullptr || b == nullptr || a->ref.kind != BodyKind::Robot ||
        b->ref.kind != BodyKind::Robot)
      continue;
    bool touching = false;
    for (int j = 0; j < m->getNumContacts() && !touching; ++j) {
      touching = m->getContactPoint(j).getDistance() <= 0;
    }
    if (touching) {
      pairs.emplace_back(std::min(a->ref.index, b->ref.index),
                         std::max(a->ref.index, b->ref.index));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

std::uint64_t PhysicsWorld::stateHash() const {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const auto& b : impl_->bodies) {
    if (b->isStaticObject()) continue;
    const btTransform& t = b->getWorldTransform();
    btScalar values[18];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) values[r * 3 + c] = t.getBasis()[r][c];
    for (int k = 0; k < 3; ++k) {
      values[9 + k] = t.getOrigin()[k];
      values[12 + k] = b->getLinearVelocity()[k];
      values[15 + k] = b->getAngularVelocity()[k];
    }
    h = fnvBytes(h, values, sizeof(values));
  }
  return h;
}

}  // namespace zt::phys
