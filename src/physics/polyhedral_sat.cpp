#include "physics/polyhedral_sat.hpp"

#include <emmintrin.h>

#include <cfloat>
#include <limits>

// Every expression below keeps the operand order of Bullet's own code (btPolyhedralContactClipping
// .cpp, btConvexPolyhedron::project): with -ffp-contract=off each float result is then the one
// Bullet computes, and the contacts, and so the state hashes, do not change
// (tests/physics/polyhedral_sat_test.cpp compares the two on random pairs).

namespace zt::phys {
namespace {

using Result = btDiscreteCollisionDetectorInterface::Result;

btVector3 faceNormal(const btFace& f) {
  return btVector3(f.m_plane[0], f.m_plane[1], f.m_plane[2]);
}

// Half-width of a hull along a world axis as its inner box and inscribed sphere bound it (the
// larger of the two): a cheap lower bound on its extent that Bullet uses to skip axes.
btScalar innerReach(const btConvexPolyhedron& hull, const btTransform& frame,
                    const btVector3& axis) {
  const btMatrix3x3& r = frame.getBasis();
  const btScalar x = r[0].x() * axis.x() + r[1].x() * axis.y() + r[2].x() * axis.z();
  const btScalar y = r[0].y() * axis.x() + r[1].y() * axis.y() + r[2].y() * axis.z();
  const btScalar z = r[0].z() * axis.x() + r[1].z() * axis.y() + r[2].z() * axis.z();
  const btScalar px = x < 0.0f ? -hull.m_extents[0] : hull.m_extents[0];
  const btScalar py = y < 0.0f ? -hull.m_extents[1] : hull.m_extents[1];
  const btScalar pz = z < 0.0f ? -hull.m_extents[2] : hull.m_extents[2];
  const btScalar reach = px * x + py * y + pz * z;
  return reach > hull.m_radius ? reach : hull.m_radius;
}

// False when the inner bounds already show that `axis` overlaps by more than `best`, so it cannot
// be the axis of least overlap (Bullet's TestInternalObjects).
bool mayOverlapLess(const PlacedHull& a, const PlacedHull& b, const btVector3& centres,
                    const btVector3& axis, btScalar best) {
  const btScalar along = centres.dot(axis);
  const btScalar reach_a = innerReach(a.hull(), a.frame(), axis);
  const btScalar reach_b = innerReach(b.hull(), b.frame(), axis);
  const btScalar both = reach_b + reach_a;
  const btScalar d0 = both + along;
  const btScalar d1 = both - along;
  const btScalar overlap = d0 < d1 ? d0 : d1;
  return !(overlap > best);
}

struct AxisOverlap {
  btScalar depth = 0;
  btVector3 witness_a{0, 0, 0}, witness_b{0, 0, 0};
};

// The extreme vertices of both hulls on the last axis projected in full (-1: none yet).
struct Extremes {
  int lo_a = -1, hi_a = -1, lo_b = -1, hi_b = -1;
};

// False when the projections on `axis` are apart; otherwise their overlap and the vertex of each
// hull at the overlap's ends.
bool overlapOn(const PlacedHull& a, const PlacedHull& b, const btVector3& axis, AxisOverlap& o,
               Extremes& ext) {
  btScalar min_a, max_a, min_b, max_b;
  btVector3 lo_a(0, 0, 0), hi_a(0, 0, 0), lo_b(0, 0, 0), hi_b(0, 0, 0);
  a.project(axis, min_a, max_a, lo_a, hi_a, &ext.lo_a, &ext.hi_a);
  b.project(axis, min_b, max_b, lo_b, hi_b, &ext.lo_b, &ext.hi_b);
  if (max_a < min_b || max_b < min_a) return false;
  const btScalar d0 = max_a - min_b;
  const btScalar d1 = max_b - min_a;
  if (d0 < d1) {
    o = {d0, hi_a, lo_b};
  } else {
    o = {d1, lo_a, hi_b};
  }
  return true;
}

bool nearlyZero(const btVector3& v) {
  return !(btFabs(v.x()) > 1e-6 || btFabs(v.y()) > 1e-6 || btFabs(v.z()) > 1e-6);
}

struct Search {
  const PlacedHull& a;
  const PlacedHull& b;
  btVector3 centres;  // a's centre minus b's, m
  btScalar best = FLT_MAX;
  btVector3& sep;
  Extremes ext;

  // True when `axis` surely overlaps by more than `best`, from the vertices that were extreme on
  // the last axis projected in full (the next axes are near it, and so are their extremes). Exact:
  // those vertices' products are project()'s own floats, so their spread lies inside the full
  // projections', and float subtraction is monotonic, so the overlap they give is at most the full
  // one. Such an axis is neither kept (that needs less than `best`) nor separating (`best` >= 0).
  bool surelyOverlapsMore(const btVector3& axis) const {
    if (ext.lo_a < 0 || ext.hi_a < 0 || ext.lo_b < 0 || ext.hi_b < 0) return false;
    const btScalar a0 = a.along(ext.lo_a, axis), a1 = a.along(ext.hi_a, axis);
    const btScalar b0 = b.along(ext.lo_b, axis), b1 = b.along(ext.hi_b, axis);
    const btScalar max_a = a0 > a1 ? a0 : a1, min_a = a0 > a1 ? a1 : a0;
    const btScalar max_b = b0 > b1 ? b0 : b1, min_b = b0 > b1 ? b1 : b0;
    const btScalar d0 = max_a - min_b;
    const btScalar d1 = max_b - min_a;
    return (d0 < d1 ? d0 : d1) > best;
  }

  // False as soon as `axis` separates; otherwise keeps it when it overlaps least so far.
  bool tryAxis(btVector3 axis, AxisOverlap* kept_overlap = nullptr) {
    if (centres.dot(axis) < 0) axis *= -1.f;
    if (!mayOverlapLess(a, b, centres, axis, best)) return true;
    if (surelyOverlapsMore(axis)) return true;
    AxisOverlap o;
    if (!overlapOn(a, b, axis, o, ext)) return false;
    if (o.depth < best) {
      best = o.depth;
      sep = axis;
      if (kept_overlap != nullptr) *kept_overlap = o;
    }
    return true;
  }

  bool faceNormalsOf(const PlacedHull& h) {
    const btConvexPolyhedron& hull = h.hull();
    for (int i = 0; i < hull.m_faces.size(); ++i)
      if (!tryAxis(h.frame().getBasis() * faceNormal(hull.m_faces[i]))) return false;
    return true;
  }
};

// Closest points of the two lines through the witnesses along the kept edges (Bullet's
// btSegmentsClosestPoints with unbounded segments), as one contact.
void addEdgeContact(const AxisOverlap& o, const btVector3& edge_a, const btVector3& edge_b,
                    const btVector3& centres, Result& out) {
  const btScalar hlen = 1e30f;
  const btVector3 translation = o.witness_b - o.witness_a;
  const btScalar ab = btDot(edge_a, edge_b);
  const btScalar at = btDot(edge_a, translation);
  const btScalar bt = btDot(edge_b, translation);
  const btScalar denom = 1.0f - ab * ab;
  btScalar ta = 0.0f;
  if (denom != 0.0f) {
    ta = (at - bt * ab) / denom;
    if (ta < -hlen)
      ta = -hlen;
    else if (ta > hlen)
      ta = hlen;
  }
  btScalar tb = ta * ab - bt;
  if (tb < -hlen || tb > hlen) {
    tb = tb < -hlen ? -hlen : hlen;
    ta = tb * ab + at;
    if (ta < -hlen)
      ta = -hlen;
    else if (ta > hlen)
      ta = hlen;
  }
  const btVector3 offset_a = edge_a * ta;
  const btVector3 offset_b = edge_b * tb;
  btVector3 gap = translation - offset_a + offset_b;
  const btScalar gap2 = gap.length2();
  if (!(gap2 > SIMD_EPSILON)) return;
  const btScalar length = btSqrt(gap2);
  gap *= 1.f / length;
  if (gap.dot(centres) < 0.f) gap *= -1.f;
  out.addContactPoint(gap, o.witness_b + offset_b, -length);
}

}  // namespace

void PlacedHull::place(const btConvexPolyhedron& hull, const btTransform& frame) {
  hull_ = &hull;
  frame_ = &frame;
  const int n = hull.m_vertices.size();
  const int padded = (n + 3) / 4 * 4;
  xs_.resize(padded);
  ys_.resize(padded);
  zs_.resize(padded);
  for (int i = 0; i < n; ++i) {
    const btVector3 p = frame * hull.m_vertices[i];
    xs_[i] = p.x();
    ys_[i] = p.y();
    zs_[i] = p.z();
  }
  // NaN in the padding: every comparison with it is false, so project() never picks it.
  const btScalar nan = std::numeric_limits<btScalar>::quiet_NaN();
  for (int i = n; i < padded; ++i) xs_[i] = ys_[i] = zs_[i] = nan;
}

btVector3 PlacedHull::point(int i) const {
  return btVector3(xs_[i], ys_[i], zs_[i]);
}

namespace {

// Lane-wise select: where `take` is set, a; elsewhere b.
__m128 pick(__m128 take, __m128 a, __m128 b) {
  return _mm_or_ps(_mm_and_ps(take, a), _mm_andnot_ps(take, b));
}

// The lane holding the smallest (sign -1) or largest (sign +1) value; between equal values the
// lowest vertex index wins, which is the vertex Bullet's scan keeps.
int extremeLane(const float value[4], const float index[4], float sign) {
  int best = -1;
  for (int k = 0; k < 4; ++k) {
    if (index[k] < 0) continue;
    if (best < 0 || sign * value[k] > sign * value[best] ||
        (value[k] == value[best] && index[k] < index[best]))
      best = k;
  }
  return best;
}

}  // namespace

void PlacedHull::project(const btVector3& axis, btScalar& lo, btScalar& hi, btVector3& at_lo,
                         btVector3& at_hi, int* lo_index, int* hi_index) const {
  // Bullet keeps the first vertex that is strictly lower (higher) than every one before it. Each
  // lane keeps that for its own vertices (every fourth one); the lanes are then compared.
  const __m128 ax = _mm_set1_ps(axis.x()), ay = _mm_set1_ps(axis.y()), az = _mm_set1_ps(axis.z());
  __m128 low = _mm_set1_ps(FLT_MAX), high = _mm_set1_ps(-FLT_MAX);
  __m128 low_at = _mm_set1_ps(-1.f), high_at = _mm_set1_ps(-1.f);  // vertex index, -1 = none
  __m128 index = _mm_set_ps(3.f, 2.f, 1.f, 0.f);
  const __m128 four = _mm_set1_ps(4.f);
  for (int i = 0; i < xs_.size(); i += 4) {
    // btVector3::dot's sum, (x ax + y ay) + z az, one vertex per lane.
    const __m128 xy =
        _mm_add_ps(_mm_mul_ps(_mm_loadu_ps(&xs_[i]), ax), _mm_mul_ps(_mm_loadu_ps(&ys_[i]), ay));
    const __m128 dot = _mm_add_ps(xy, _mm_mul_ps(_mm_loadu_ps(&zs_[i]), az));
    // Strict comparisons are false for NaN, so the padding is never kept.
    const __m128 lower = _mm_cmplt_ps(dot, low);
    const __m128 higher = _mm_cmpgt_ps(dot, high);
    low = pick(lower, dot, low);
    low_at = pick(lower, index, low_at);
    high = pick(higher, dot, high);
    high_at = pick(higher, index, high_at);
    index = _mm_add_ps(index, four);
  }
  alignas(16) float lows[4], lows_at[4], highs[4], highs_at[4];
  _mm_store_ps(lows, low);
  _mm_store_ps(lows_at, low_at);
  _mm_store_ps(highs, high);
  _mm_store_ps(highs_at, high_at);
  const int k_lo = extremeLane(lows, lows_at, -1.f);
  const int k_hi = extremeLane(highs, highs_at, 1.f);
  lo = FLT_MAX;
  hi = -FLT_MAX;
  int i_lo = -1, i_hi = -1;
  if (k_lo >= 0) {
    lo = lows[k_lo];
    i_lo = static_cast<int>(lows_at[k_lo]);
    at_lo = point(i_lo);
  }
  if (k_hi >= 0) {
    hi = highs[k_hi];
    i_hi = static_cast<int>(highs_at[k_hi]);
    at_hi = point(i_hi);
  }
  if (lo > hi) {
    btSwap(lo, hi);
    btSwap(at_lo, at_hi);
    btSwap(i_lo, i_hi);
  }
  if (lo_index != nullptr) *lo_index = i_lo;
  if (hi_index != nullptr) *hi_index = i_hi;
}

bool findSeparatingAxis(const PlacedHull& a, const PlacedHull& b, btVector3& sep, Result& out) {
  const btVector3 centre_a = a.frame() * a.hull().m_localCenter;
  const btVector3 centre_b = b.frame() * b.hull().m_localCenter;
  Search s{a, b, centre_a - centre_b, FLT_MAX, sep, Extremes{}};
  if (!s.faceNormalsOf(a) || !s.faceNormalsOf(b)) return false;

  const btAlignedObjectArray<btVector3>& edges_a = a.hull().m_uniqueEdges;
  const btAlignedObjectArray<btVector3>& edges_b = b.hull().m_uniqueEdges;
  bool edge_pair_kept = false;
  btVector3 kept_edge_a, kept_edge_b;
  AxisOverlap kept;
  for (int i = 0; i < edges_a.size(); ++i) {
    const btVector3 edge_a = a.frame().getBasis() * edges_a[i];
    for (int j = 0; j < edges_b.size(); ++j) {
      const btVector3 edge_b = b.frame().getBasis() * edges_b[j];
      btVector3 cross = edge_a.cross(edge_b);
      if (nearlyZero(cross)) continue;
      cross.normalize();
      const btScalar best_before = s.best;
      if (!s.tryAxis(cross, &kept)) return false;
      if (s.best < best_before) {
        edge_pair_kept = true;
        kept_edge_a = edge_a;
        kept_edge_b = edge_b;
      }
    }
  }
  if (edge_pair_kept) addEdgeContact(kept, kept_edge_a, kept_edge_b, s.centres, out);
  if (s.centres.dot(sep) < 0.0f) sep = -sep;
  return true;
}

}  // namespace zt::phys
