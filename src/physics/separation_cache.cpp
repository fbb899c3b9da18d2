#include "physics/separation_cache.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/CollisionShapes/btPolyhedralConvexShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <algorithm>
#include <new>

namespace zt::phys {
namespace {

const btConvexPolyhedron* polyhedronOf(const btCollisionObjectWrapper* w) {
  const btCollisionShape* s = w->getCollisionShape();
  if (!s->isPolyhedral()) return nullptr;
  return static_cast<const btPolyhedralConvexShape*>(s)->getConvexPolyhedron();
}

// The gap between the projections of a and b on `axis` (negative: they overlap), and the axis
// turned to point from b to a. gap > 0 is Bullet's own separation test (TestSepAxis, max_a <
// min_b or max_b < min_a): for floats, x - y > 0 exactly when x > y.
btScalar gapAlong(const PlacedHull& a, const PlacedHull& b, const btVector3& axis,
                  btVector3& b_to_a) {
  btScalar min_a, max_a, min_b, max_b;
  btVector3 w0, w1;
  a.project(axis, min_a, max_a, w0, w1);
  b.project(axis, min_b, max_b, w0, w1);
  const btScalar a_beyond = min_a - max_b, b_beyond = min_b - max_a;
  b_to_a = a_beyond >= b_beyond ? axis : -axis;
  return a_beyond >= b_beyond ? a_beyond : b_beyond;
}

// The largest r . axis over the hull's vertices r, measured from `origin`.
btScalar farthestAlong(const PlacedHull& h, const btVector3& origin, const btVector3& axis) {
  if (axis.fuzzyZero()) return 0;
  btScalar lo, hi;
  btVector3 w0, w1;
  h.project(axis, lo, hi, w0, w1);
  return hi - origin.dot(axis);
}

}  // namespace

SeparationCachingConvexAlgorithm::Motion SeparationCachingConvexAlgorithm::motionOf(
    const btCollisionObjectWrapper* w) {
  const btRigidBody* body = btRigidBody::upcast(w->getCollisionObject());
  if (body == nullptr || body->isStaticOrKinematicObject()) return {};
  return {body->getLinearVelocity(), body->getAngularVelocity(), body->getCenterOfMassPosition()};
}

// How far the two surfaces can approach along `b_to_a` within the step: each vertex moves with
// its body (v + w x r), a's towards -b_to_a, b's towards +b_to_a; the fastest of each, over the
// speculative window. (w x r) . n = r . (n x w), so b's fastest vertex is its extreme along
// n x w and a's along w x n. Zero with speculative contacts off, so that every test below is
// Bullet's.
btScalar SeparationCachingConvexAlgorithm::band(const btVector3& b_to_a) const {
  if (window_ <= 0) return 0;
  const PlacedHull& a = scratch_->a;
  const PlacedHull& b = scratch_->b;
  const btScalar speed = motion_b_.v.dot(b_to_a) - motion_a_.v.dot(b_to_a) +
                         farthestAlong(a, motion_a_.c, motion_a_.w.cross(b_to_a)) +
                         farthestAlong(b, motion_b_.c, b_to_a.cross(motion_b_.w));
  return speed > 0 ? speed * window_ : btScalar(0);
}

// Whether the hulls stay apart along `axis` through the step (with speculative contacts off:
// whether it separates them, Bullet's test).
bool SeparationCachingConvexAlgorithm::apartThroughStep(const btVector3& axis) const {
  btVector3 b_to_a;
  const btScalar gap = gapAlong(scratch_->a, scratch_->b, axis, b_to_a);
  return gap > 0 && gap > band(b_to_a);
}

// A face normal of either hull along which they stay apart through the step (the smaller hull's
// faces first), into axis_; else false, with `widest` the face normal (pointing from b to a)
// along which they lie farthest apart, a lower bound of their distance.
bool SeparationCachingConvexAlgorithm::findApartFaceNormal(btVector3& widest,
                                                           btScalar& widest_gap) {
  const PlacedHull& a = scratch_->a;
  const PlacedHull& b = scratch_->b;
  const bool a_first = a.hull().m_faces.size() <= b.hull().m_faces.size();
  const PlacedHull* order[2] = {a_first ? &a : &b, a_first ? &b : &a};
  widest_gap = -BT_LARGE_FLOAT;
  for (const PlacedHull* h : order) {
    for (int f = 0; f < h->hull().m_faces.size(); ++f) {
      const btScalar* p = h->hull().m_faces[f].m_plane;
      const btVector3 n = h->frame().getBasis() * btVector3(p[0], p[1], p[2]);
      btVector3 b_to_a;
      const btScalar gap = gapAlong(a, b, n, b_to_a);
      if (gap > 0 && gap > band(b_to_a)) {
        axis_ = n;
        return true;
      }
      if (gap > widest_gap) {
        widest_gap = gap;
        widest = b_to_a;
      }
    }
  }
  return false;
}

namespace {

bool touches(const btPersistentManifold& m) {
  for (int i = 0; i < m.getNumContacts(); ++i)
    if (m.getContactPoint(i).getDistance() <= 0) return true;
  return false;
}

}  // namespace

void SeparationCachingConvexAlgorithm::processCollision(const btCollisionObjectWrapper* body0,
                                                        const btCollisionObjectWrapper* body1,
                                                        const btDispatcherInfo& info,
                                                        btManifoldResult* out) {
  const btConvexPolyhedron* a = polyhedronOf(body0);
  const btConvexPolyhedron* b = polyhedronOf(body1);
  if (a == nullptr || b == nullptr || !info.m_enableSatConvex) {
    btConvexConvexAlgorithm::processCollision(body0, body1, info, out);
    return;
  }
  const btTransform& ta = body0->getWorldTransform();
  const btTransform& tb = body1->getWorldTransform();
  scratch_->a.place(*a, ta);
  scratch_->b.place(*b, tb);
  window_ = speculative_steps_ * info.m_timeStep;
  if (window_ > 0) {
    motion_a_ = motionOf(body0);
    motion_b_ = motionOf(body1);
  }
  owned_.resize(0);
  getAllContactManifolds(owned_);  // Bullet refreshes only a manifold it owns
  if (has_axis_ && owned_.size() == 1 && apartThroughStep(axis_)) {
    out->setPersistentManifold(owned_[0]);
    out->refreshContactPoints();
    return;
  }
  has_axis_ = false;
  FaceSearch searched = FaceSearch::kNotDone;
  if (owned_.size() == 1) {
    searched = satAndClip(*owned_[0], out);
  } else {
    // The first call, which creates the manifold, and a manifold owned elsewhere go Bullet's way;
    // the first call then gets its speculative points too.
    btConvexConvexAlgorithm::processCollision(body0, body1, info, out);
    owned_.resize(0);
    getAllContactManifolds(owned_);
    if (window_ > 0 && owned_.size() == 1 && !touches(*owned_[0]))
      searched = speculate(*owned_[0], out);
  }
  const btPersistentManifold* m = getManifold();
  if (m == nullptr || touches(*m)) return;
  if (searched == FaceSearch::kNotDone) {
    btVector3 widest;
    btScalar widest_gap;
    has_axis_ = findApartFaceNormal(widest, widest_gap);
  } else {
    has_axis_ = searched == FaceSearch::kFound;
  }
}

// What btConvexConvexAlgorithm::processCollision does for two polyhedra with m_enableSatConvex
// (Bullet 3.24), with our faster SAT in place of btPolyhedralContactClipping's.
SeparationCachingConvexAlgorithm::FaceSearch SeparationCachingConvexAlgorithm::satAndClip(
    btPersistentManifold& manifold, btManifoldResult* out) {
  out->setPersistentManifold(&manifold);
  btVector3 sep;
  if (findSeparatingAxis(scratch_->a, scratch_->b, sep, *out)) {
    clipAlong(sep, contactThreshold(manifold, *out), manifold, out);
  } else if (window_ > 0) {
    return speculate(manifold, out);
  }
  out->refreshContactPoints();
  return FaceSearch::kNotDone;
}

// Two hulls apart now but maybe not through the step: the clipping along the widest face gap gives
// the points of positive distance that the solver lets close by no more than their distance.
// When no face normal shows them apart (an edge pair separates them), there is no face to clip
// along: a face that overlaps would give points of negative distance, a false overlap.
SeparationCachingConvexAlgorithm::FaceSearch SeparationCachingConvexAlgorithm::speculate(
    btPersistentManifold& manifold, btManifoldResult* out) {
  out->setPersistentManifold(&manifold);
  btVector3 widest;
  btScalar widest_gap;
  const bool apart = findApartFaceNormal(widest, widest_gap);
  if (!apart && widest_gap > 0)
    clipAlong(widest, std::min(contactThreshold(manifold, *out), band(widest)), manifold, out);
  out->refreshContactPoints();
  return apart ? FaceSearch::kFound : FaceSearch::kNone;
}

btScalar SeparationCachingConvexAlgorithm::contactThreshold(const btPersistentManifold& manifold,
                                                            const btManifoldResult& out) {
  return manifold.getContactBreakingThreshold() + out.m_closestPointDistanceThreshold;
}

// Bullet's clipping of the hulls in scratch_ along `sep` (pointing from b to a), as its
// convex-convex algorithm calls it: the points up to `max_dist` apart.
void SeparationCachingConvexAlgorithm::clipAlong(const btVector3& sep, btScalar max_dist,
                                                 const btPersistentManifold& manifold,
                                                 btManifoldResult* out) {
  const PlacedHull& a = scratch_->a;
  const PlacedHull& b = scratch_->b;
  const btScalar min_dist = -1e30f - contactThreshold(manifold, *out);
  scratch_->clip_in.resize(0);
  btPolyhedralContactClipping::clipHullAgainstHull(sep, a.hull(), b.hull(), a.frame(), b.frame(),
                                                   min_dist, max_dist, scratch_->clip_in,
                                                   scratch_->clip_out, *out);
}

btCollisionAlgorithm* SeparationCachingConvexAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* mem =
      ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SeparationCachingConvexAlgorithm));
  // Bullet's default convex-convex CreateFunc: no perturbation iterations, threshold 3.
  auto* algorithm = new (mem)
      SeparationCachingConvexAlgorithm(ci.m_manifold, ci, body0, body1, &depth_solver, 0, 3);
  algorithm->scratch_ = &scratch;
  const bool speculative =
      speculates == nullptr || speculates(body0->getCollisionObject(), body1->getCollisionObject());
  algorithm->speculative_steps_ = speculative ? speculative_steps : btScalar(0);
  return algorithm;
}

btDefaultCollisionConstructionInfo separationCachingConstructionInfo() {
  btDefaultCollisionConstructionInfo ci;
  ci.m_customCollisionAlgorithmMaxElementSize =
      static_cast<int>(sizeof(SeparationCachingConvexAlgorithm));
  return ci;
}

void useSeparationCaching(btCollisionDispatcher& dispatcher,
                          SeparationCachingConvexAlgorithm::CreateFunc& func) {
  dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, &func);
  dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE, &func);
  dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE,
                                         &func);
}

}  // namespace zt::phys
