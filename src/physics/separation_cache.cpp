#include "physics/separation_cache.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/CollisionShapes/btPolyhedralConvexShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>

#include <new>

namespace zt::phys {
namespace {

const btConvexPolyhedron* polyhedronOf(const btCollisionObjectWrapper* w) {
  const btCollisionShape* s = w->getCollisionShape();
  if (!s->isPolyhedral()) return nullptr;
  return static_cast<const btPolyhedralConvexShape*>(s)->getConvexPolyhedron();
}

// Bullet's own separation test (btPolyhedralContactClipping's TestSepAxis): the two projections
// on `axis` do not overlap.
bool separates(const PlacedHull& a, const PlacedHull& b, const btVector3& axis) {
  btScalar min_a, max_a, min_b, max_b;
  btVector3 w0, w1;
  a.project(axis, min_a, max_a, w0, w1);
  b.project(axis, min_b, max_b, w0, w1);
  return max_a < min_b || max_b < min_a;
}

// A face normal of either polyhedron that separates them (the smaller one's faces first), if any.
bool findSeparatingFaceNormal(const PlacedHull& a, const PlacedHull& b, btVector3& axis) {
  const bool a_first = a.hull().m_faces.size() <= b.hull().m_faces.size();
  const PlacedHull* order[2] = {a_first ? &a : &b, a_first ? &b : &a};
  for (const PlacedHull* h : order) {
    for (int f = 0; f < h->hull().m_faces.size(); ++f) {
      const btScalar* p = h->hull().m_faces[f].m_plane;
      const btVector3 n = h->frame().getBasis() * btVector3(p[0], p[1], p[2]);
      if (separates(a, b, n)) {
        axis = n;
        return true;
      }
    }
  }
  return false;
}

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
  if (has_axis_ && separates(scratch_->a, scratch_->b, axis_)) {
    owned_.resize(0);
    getAllContactManifolds(owned_);  // Bullet refreshes only a manifold it owns
    if (owned_.size() == 1) {
      out->setPersistentManifold(owned_[0]);
      out->refreshContactPoints();
      return;
    }
  }
  has_axis_ = false;
  owned_.resize(0);
  getAllContactManifolds(owned_);
  if (owned_.size() == 1) {
    satAndClip(*owned_[0], out);
  } else {
    // The first call, which creates the manifold, and a manifold owned elsewhere go Bullet's way.
    btConvexConvexAlgorithm::processCollision(body0, body1, info, out);
  }
  const btPersistentManifold* m = getManifold();
  if (m != nullptr && !touches(*m))
    has_axis_ = findSeparatingFaceNormal(scratch_->a, scratch_->b, axis_);
}

// What btConvexConvexAlgorithm::processCollision does for two polyhedra with m_enableSatConvex
// (Bullet 3.24), with our faster SAT in place of btPolyhedralContactClipping's.
void SeparationCachingConvexAlgorithm::satAndClip(btPersistentManifold& manifold,
                                                  btManifoldResult* out) {
  const PlacedHull& a = scratch_->a;
  const PlacedHull& b = scratch_->b;
  out->setPersistentManifold(&manifold);
  const btScalar threshold =
      manifold.getContactBreakingThreshold() + out->m_closestPointDistanceThreshold;
  const btScalar min_dist = -1e30f;
  btVector3 sep;
  if (findSeparatingAxis(a, b, sep, *out)) {
    scratch_->clip_in.resize(0);
    btPolyhedralContactClipping::clipHullAgainstHull(sep, a.hull(), b.hull(), a.frame(), b.frame(),
                                                     min_dist - threshold, threshold,
                                                     scratch_->clip_in, scratch_->clip_out, *out);
  }
  out->refreshContactPoints();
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
