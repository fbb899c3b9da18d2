#include "physics/flat_contacts.hpp"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionDispatch/btCollisionConfiguration.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <numbers>

#include "core/geometry.hpp"

namespace zt::phys {
namespace {

// m: hull corners closer than this are one corner. A prism's top and bottom vertices, carried into
// the upright frame, can land a float's rounding apart, and the edge between them has no direction:
// its normal would be a separating axis pointing anywhere.
constexpr double kSameCorner = 1e-6;
constexpr int kSphereSides = 16;  // a track sphere's outline (0.1 mm inside its circle at 4 mm)
// m: a pair's second outline is the reference only when it shows the pair this much farther apart
// than the first, so the reference edge does not flip between steps on a tie (Box2D's 0.1 slop).
constexpr btScalar kReferenceTolerance = btScalar(5e-5);

std::vector<btVector3> boxCorners(const btVector3& lo, const btVector3& hi) {
  std::vector<btVector3> v;
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  return v;
}

// The vertices a shape collides with, in its own frame.
std::vector<btVector3> verticesOf(const btCollisionShape& shape) {
  switch (shape.getShapeType()) {
    case BOX_SHAPE_PROXYTYPE: {
      const btVector3 half = static_cast<const btBoxShape&>(shape).getHalfExtentsWithMargin();
      return boxCorners(-half, half);
    }
    case CONVEX_HULL_SHAPE_PROXYTYPE: {
      const auto& hull = static_cast<const btConvexHullShape&>(shape);
      std::vector<btVector3> v;
      for (int i = 0; i < hull.getNumPoints(); ++i) v.push_back(hull.getScaledPoint(i));
      return v;
    }
    case SPHERE_SHAPE_PROXYTYPE: {
      const btScalar r = static_cast<const btSphereShape&>(shape).getRadius();
      std::vector<btVector3> v{btVector3(0, 0, -r), btVector3(0, 0, r)};
      for (int i = 0; i < kSphereSides; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kSphereSides;
        v.emplace_back(r * btScalar(std::cos(a)), r * btScalar(std::sin(a)), 0);
      }
      return v;
    }
    default: {
      btVector3 lo, hi;
      shape.getAabb(btTransform::getIdentity(), lo, hi);
      return boxCorners(lo, hi);
    }
  }
}

// The hull's corners without the near-duplicates kSameCorner merges (first and last included).
std::vector<Vec2> distinctCorners(const std::vector<Vec2>& hull) {
  std::vector<Vec2> out;
  for (const Vec2& c : hull)
    if (out.empty() || (c - out.back()).norm() > kSameCorner) out.push_back(c);
  while (out.size() > 1 && (out.back() - out.front()).norm() <= kSameCorner) out.pop_back();
  return out;
}

void addOutline(const btCollisionShape& shape, const btTransform& in_frame, int child,
                std::vector<Outline>& out) {
  Outline o;
  o.child = child;
  o.bottom = BT_LARGE_FLOAT;
  o.top = -BT_LARGE_FLOAT;
  const bool sphere = shape.getShapeType() == SPHERE_SHAPE_PROXYTYPE;
  if (sphere) {  // it meets the screen by its centre and radius
    o.sphere_radius = static_cast<const btSphereShape&>(shape).getRadius();
    o.vertices = {in_frame.getOrigin()};
  }
  std::vector<Vec2> xy;
  for (const btVector3& v : verticesOf(shape)) {
    const btVector3 p = in_frame * v;
    xy.emplace_back(p.x(), p.y());
    o.bottom = std::min(o.bottom, p.z());
    o.top = std::max(o.top, p.z());
    if (!sphere) o.vertices.push_back(p);
  }
  const std::vector<Vec2> hull = distinctCorners(convexHull(std::move(xy)));
  if (hull.size() < 3) return;  // no area seen from above: nothing to meet in the plane
  for (const Vec2& c : hull) o.corners.emplace_back(btScalar(c.x()), btScalar(c.y()), 0);
  for (const btVector3& c : o.corners) o.centre += c;
  o.centre /= btScalar(o.corners.size());
  for (const btVector3& c : o.corners) o.radius = std::max(o.radius, (c - o.centre).length());
  out.push_back(std::move(o));
}

// An outline carried to the world at one height and seen from above (z = 0).
struct Placed {
  std::vector<btVector3> corners;  // m
  std::vector<btVector3> normals;  // outward unit normal of the edge from corner i to i + 1
};

void place(const Outline& o, const btTransform& pose, btScalar local_z, Placed& out) {
  out.corners.clear();
  out.normals.clear();
  for (const btVector3& c : o.corners) {
    btVector3 w = pose * btVector3(c.x(), c.y(), local_z);
    w.setZ(0);
    out.corners.push_back(w);
  }
  const std::size_t n = out.corners.size();
  for (std::size_t i = 0; i < n; ++i) {
    const btVector3 e = out.corners[(i + 1) % n] - out.corners[i];
    out.normals.push_back(btVector3(e.y(), -e.x(), 0).normalized());  // counter-clockwise: right
  }
}

// The largest, over a's edges, of how far b lies outside that edge (> 0: apart), and its edge.
btScalar maxSeparation(const Placed& a, const Placed& b, int& edge) {
  btScalar best = -BT_LARGE_FLOAT;
  for (std::size_t i = 0; i < a.corners.size(); ++i) {
    btScalar s = BT_LARGE_FLOAT;
    for (const btVector3& q : b.corners) s = std::min(s, a.normals[i].dot(q - a.corners[i]));
    if (s > best) {
      best = s;
      edge = static_cast<int>(i);
      if (best > 0) return best;  // a separating axis: no need to look further
    }
  }
  return best;
}

// The part of segment (p[0], p[1]) where normal . x <= offset; false when none is left.
bool clipToSide(btVector3 (&p)[2], const btVector3& normal, btScalar offset) {
  const btScalar d0 = normal.dot(p[0]) - offset;
  const btScalar d1 = normal.dot(p[1]) - offset;
  if (d0 > 0 && d1 > 0) return false;
  if (d0 > 0) p[0] = p[0] + (p[1] - p[0]) * (d0 / (d0 - d1));
  if (d1 > 0) p[1] = p[1] + (p[0] - p[1]) * (d1 / (d1 - d0));
  return true;
}

struct FlatContact {
  btVector3 point;  // m, on the incident outline, z = 0
  btScalar depth;   // m, < 0 overlapping
};

// Box2D's polygon manifold: the incident edge (the most anti-parallel to the reference edge's
// normal) clipped to the reference edge's span, each end's distance along its normal.
int clipIncident(const Placed& ref, int edge, const Placed& inc, btScalar threshold,
                 FlatContact (&out)[2]) {
  const btVector3& n = ref.normals[static_cast<std::size_t>(edge)];
  int k = 0;
  btScalar most = BT_LARGE_FLOAT;
  for (std::size_t i = 0; i < inc.normals.size(); ++i) {
    const btScalar d = inc.normals[i].dot(n);
    if (d < most) {
      most = d;
      k = static_cast<int>(i);
    }
  }
  const std::size_t r0 = static_cast<std::size_t>(edge), r1 = (r0 + 1) % ref.corners.size();
  const std::size_t i0 = static_cast<std::size_t>(k), i1 = (i0 + 1) % inc.corners.size();
  const btVector3 t = (ref.corners[r1] - ref.corners[r0]).normalized();
  btVector3 seg[2] = {inc.corners[i0], inc.corners[i1]};
  if (!clipToSide(seg, -t, -t.dot(ref.corners[r0])) || !clipToSide(seg, t, t.dot(ref.corners[r1])))
    return 0;
  int count = 0;
  for (const btVector3& q : seg) {
    const btScalar depth = n.dot(q - ref.corners[r0]);
    if (depth <= threshold) out[count++] = {q, depth};
  }
  return count;
}

}  // namespace

Outlines outlinesOf(const btCollisionShape& shape, const btTransform& frame) {
  Outlines out;
  out.frame = frame;
  const btTransform shape_in_frame = frame.inverse();
  if (shape.isCompound()) {
    const auto& compound = static_cast<const btCompoundShape&>(shape);
    for (int i = 0; i < compound.getNumChildShapes(); ++i) {
      addOutline(*compound.getChildShape(i), shape_in_frame * compound.getChildTransform(i), i,
                 out.parts);
    }
  } else {
    addOutline(shape, shape_in_frame, -1, out.parts);
  }
  return out;
}

OwnManifoldsAlgorithm::~OwnManifoldsAlgorithm() {
  for (btPersistentManifold* m : manifolds_)
    if (m) m_dispatcher->releaseManifold(m);
}

void OwnManifoldsAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  for (btPersistentManifold* m : manifolds_)
    if (m) manifolds.push_back(m);
}

btPersistentManifold* OwnManifoldsAlgorithm::manifoldIn(int slot,
                                                        const btCollisionObjectWrapper* body0,
                                                        const btCollisionObjectWrapper* body1) {
  btPersistentManifold*& m = manifolds_[slot];
  if (!m)
    m = m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject());
  return m;
}

FlatContactAlgorithm::FlatContactAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                           OutlinesOf outlines_of)
    : OwnManifoldsAlgorithm(ci), outlines_of_(outlines_of) {}

void FlatContactAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                            const btCollisionObjectWrapper* body1,
                                            const btDispatcherInfo&, btManifoldResult* out) {
  btPersistentManifold* manifold = manifoldIn(0, body0, body1);  // one a pair
  out->setPersistentManifold(manifold);
  const Outlines& outlines_a = *outlines_of_(body0->getCollisionObject());
  const Outlines& outlines_b = *outlines_of_(body1->getCollisionObject());
  const btTransform ta = body0->getWorldTransform() * outlines_a.frame;
  const btTransform tb = body1->getWorldTransform() * outlines_b.frame;
  const btScalar threshold = manifold->getContactBreakingThreshold();
  thread_local Placed pa, pb;  // reused: Bullet collides one pair at a time
  for (const Outline& a : outlines_a.parts) {
    for (const Outline& b : outlines_b.parts) {
      // Bodies stay upright here (a gliding puck cannot tip; a robot tilts by a degree or two),
      // so each outline's height range is its body's height plus its own.
      const btScalar a_lo = ta.getOrigin().z() + a.bottom, a_hi = ta.getOrigin().z() + a.top;
      const btScalar b_lo = tb.getOrigin().z() + b.bottom, b_hi = tb.getOrigin().z() + b.top;
      const btScalar lo = std::max(a_lo, b_lo), hi = std::min(a_hi, b_hi);
      if (lo >= hi) continue;
      const btScalar h = btScalar(0.5) * (lo + hi);  // m, where the contact points lie
      const btScalar za = h - ta.getOrigin().z(), zb = h - tb.getOrigin().z();
      btVector3 gap = ta * btVector3(a.centre.x(), a.centre.y(), za) -
                      tb * btVector3(b.centre.x(), b.centre.y(), zb);
      gap.setZ(0);
      const btScalar reach = a.radius + b.radius + threshold;
      if (gap.length2() > reach * reach) continue;
      place(a, ta, za, pa);
      place(b, tb, zb, pb);
      int edge_a = 0, edge_b = 0;
      const btScalar sep_a = maxSeparation(pa, pb, edge_a);
      if (sep_a > 0) continue;
      const btScalar sep_b = maxSeparation(pb, pa, edge_b);
      if (sep_b > 0) continue;
      const bool b_is_reference = sep_b > sep_a + kReferenceTolerance;
      FlatContact contacts[2];
      const int count = b_is_reference ? clipIncident(pb, edge_b, pa, threshold, contacts)
                                       : clipIncident(pa, edge_a, pb, threshold, contacts);
      const btVector3& n = b_is_reference ? pb.normals[static_cast<std::size_t>(edge_b)]
                                          : pa.normals[static_cast<std::size_t>(edge_a)];
      out->setShapeIdentifiersA(-1, a.child);
      out->setShapeIdentifiersB(-1, b.child);
      // m: the vertical distance that would part them (a plate under a skirt's edge: 1.2 mm)
      const btScalar vertical = std::min(a_hi - b_lo, b_hi - a_lo);
      const bool a_above = a_lo + a_hi > b_lo + b_hi;
      for (int i = 0; i < count; ++i) {
        // Bullet wants the normal from body1 towards body0 and the point on body1.
        const FlatContact& c = contacts[i];
        const btVector3 on_b = b_is_reference ? c.point - n * c.depth : c.point;
        if (-c.depth > vertical) {
          // Shallower vertically than across: the separating axis Bullet's SAT takes is vertical
          // (PhysicsWorld then lays it level between a skirt and a puck, as at full).
          out->addContactPoint(btVector3(0, 0, a_above ? 1 : -1),
                               btVector3(on_b.x(), on_b.y(), a_above ? b_hi : b_lo), -vertical);
          continue;
        }
        const btVector3 normal_on_b = b_is_reference ? n : -n;
        out->addContactPoint(normal_on_b, btVector3(on_b.x(), on_b.y(), h), c.depth);
      }
    }
  }
  out->refreshContactPoints();
}

ScreenPlaneAlgorithm::ScreenPlaneAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                           OutlinesOf outlines_of, bool screen_is_body1)
    : OwnManifoldsAlgorithm(ci), outlines_of_(outlines_of), screen_is_body1_(screen_is_body1) {}

bool ScreenPlaneAlgorithm::handles(const Outlines& body) {
  return std::all_of(body.parts.begin(), body.parts.end(),
                     [](const Outline& part) { return part.child < kSlots; });
}

void ScreenPlaneAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                            const btCollisionObjectWrapper* body1,
                                            const btDispatcherInfo&, btManifoldResult* out) {
  const bool screen_is_1 = screen_is_body1_;
  const btCollisionObjectWrapper* body = screen_is_1 ? body0 : body1;
  const btCollisionObjectWrapper* screen = screen_is_1 ? body1 : body0;
  if (!face_known_) {  // the screen does not move: its face is found once a pair
    btVector3 lo, hi;
    screen->getCollisionShape()->getAabb(screen->getWorldTransform(), lo, hi);
    face_ = hi.z();  // the screen box is level
    face_known_ = true;
  }
  const btScalar face = face_;
  const Outlines& outlines = *outlines_of_(body->getCollisionObject());
  const btTransform pose = body->getWorldTransform() * outlines.frame;
  const btVector3 row_z(pose.getBasis()[2]);
  const btScalar lift = pose.getOrigin().z() - face;  // m, the upright frame's origin above it
  // Bullet wants the normal from body1 towards body0 and the point on body1.
  const btVector3 normal_on_1 = screen_is_1 ? btVector3(0, 0, 1) : btVector3(0, 0, -1);
  for (const Outline& part : outlines.parts) {
    const int slot = std::max(part.child, 0);
    btScalar lowest = BT_LARGE_FLOAT;
    for (const btVector3& v : part.vertices) lowest = std::min(lowest, row_z.dot(v));
    lowest += lift - part.sphere_radius;
    if (!hasManifold(slot) && lowest > 0) continue;  // apart, and no points to keep
    btPersistentManifold* manifold = manifoldIn(slot, body0, body1);  // one a child
    out->setPersistentManifold(manifold);
    const btScalar threshold = manifold->getContactBreakingThreshold();
    const bool touches = part.sphere_radius > 0 ? lowest <= threshold : lowest <= 0;
    if (touches) {
      if (screen_is_1) {
        out->setShapeIdentifiersA(-1, part.child);
      } else {
        out->setShapeIdentifiersB(-1, part.child);
      }
      for (const btVector3& v : part.vertices) {
        const btScalar depth = row_z.dot(v) + lift - part.sphere_radius;
        if (depth > threshold) continue;
        btVector3 at = pose * v;  // m, the vertex (a sphere's centre)
        at.setZ(at.z() - part.sphere_radius);
        const btVector3 on_1 = screen_is_1 ? btVector3(at.x(), at.y(), face) : at;
        out->addContactPoint(normal_on_1, on_1, depth);
      }
    }
    out->refreshContactPoints();
  }
}

btCollisionAlgorithm* FlatCreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  const btCollisionObject* a = body0->getCollisionObject();
  const btCollisionObject* b = body1->getCollisionObject();
  // A compound's child pairs come here too, wrapped with their parents' objects.
  const bool whole_bodies = body0->getCollisionShape() == a->getCollisionShape() &&
                            body1->getCollisionShape() == b->getCollisionShape();
  if (whole_bodies && flat && flat(a, b)) {
    void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(FlatContactAlgorithm));
    return new (memory) FlatContactAlgorithm(ci, outlines_of);
  }
  if (whole_bodies && is_screen && is_screen(a) != is_screen(b) &&
      ScreenPlaneAlgorithm::handles(*outlines_of(is_screen(b) ? a : b))) {
    void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(ScreenPlaneAlgorithm));
    return new (memory) ScreenPlaneAlgorithm(ci, outlines_of, is_screen(b));
  }
  return before->CreateCollisionAlgorithm(ci, body0, body1);
}

void useFlatContacts(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                     FlatCreateFunc (&funcs)[4],
                     bool (*flat)(const btCollisionObject*, const btCollisionObject*),
                     bool (*is_screen)(const btCollisionObject*), OutlinesOf outlines_of) {
  const int types[2] = {BOX_SHAPE_PROXYTYPE, COMPOUND_SHAPE_PROXYTYPE};
  for (int i = 0; i < 4; ++i) {
    const int t0 = types[i / 2], t1 = types[i % 2];
    funcs[i].before = config.getCollisionAlgorithmCreateFunc(t0, t1);
    funcs[i].flat = flat;
    funcs[i].is_screen = is_screen;
    funcs[i].outlines_of = outlines_of;
    dispatcher.registerCollisionCreateFunc(t0, t1, &funcs[i]);
  }
}

}  // namespace zt::phys
