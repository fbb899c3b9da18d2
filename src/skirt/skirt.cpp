// The outline is the convex hull of the circle and the style's corner points: each corner joins
// the circle along its two tangent lines, and two neighbouring corners join by a straight edge when
// that edge clears the circle. Every style the brief asks for is such a hull, so one construction
// serves all of them, and the outline is convex by construction (one convex collision piece in
// front of the circle suffices).
#include "skirt/skirt.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace zt::skirt {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}
double angleOf(const Vec2& p) {
  return std::atan2(p.y(), p.x());
}
Vec2 onCircle(double r, double a) {
  return {r * std::cos(a), r * std::sin(a)};
}
Vec2 leftNormal(const Vec2& e) {
  return Vec2(-e.y(), e.x()).normalized();
}

std::string metres(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g m", v);
  return buf;
}

// Tangent wedge with apex distance L: tangent points at x = r^2 / L, y = +-r sqrt(L^2 - r^2) / L.
struct TangentWedge {
  double xt;
  double yt;
};
TangentWedge tangentWedge(double r, double big_l) {
  return {r * r / big_l, r * std::sqrt(big_l * big_l - r * r) / big_l};
}

// Corner points of the front shape, counter-clockwise (increasing polar angle in (-pi, pi)).
std::vector<Vec2> cornersOf(const SkirtDef& d) {
  switch (d.style) {
    case WedgeStyle::Tangent:
      return {Vec2(d.apex_distance, 0.0)};
    case WedgeStyle::Wide:
      return {Vec2(d.radius / std::sin(d.apex_half_angle), 0.0)};
    case WedgeStyle::Asymmetric:
      return {Vec2(d.apex_distance, d.apex_offset)};
    case WedgeStyle::Blunt: {
      const TangentWedge w = tangentWedge(d.radius, d.apex_distance);
      // The flat cuts the two tangent sides where the wedge is nose_width wide.
      const double x = d.apex_distance - 0.5 * d.nose_width * (d.apex_distance - w.xt) / w.yt;
      return {Vec2(x, -0.5 * d.nose_width), Vec2(x, 0.5 * d.nose_width)};
    }
    case WedgeStyle::Plough:
      return {Vec2(d.blade_distance, -0.5 * d.blade_width),
              Vec2(d.blade_distance, 0.5 * d.blade_width)};
    case WedgeStyle::None:
      return {};
  }
  return {};
}

struct Arc {
  double from;  // rad, counter-clockwise to `to`
  double to;
};

// Straight edge from p to q (counter-clockwise) when it keeps the circle on its left, clear of it.
bool straightEdge(const Vec2& p, const Vec2& q, double r) {
  const Vec2 e = q - p;
  const double side = cross(e, -p);  // > 0: the centre lies left of p -> q
  return side > 0.0 && side / e.norm() >= r;
}

void appendArc(Outline& o, double r, const Arc& a, int segments) {
  for (int k = 0; k <= segments; ++k) {
    o.points.push_back(onCircle(r, a.from + (a.to - a.from) * k / segments));
    o.on_arc.push_back(true);
  }
}

Outline outlineOf(const SkirtDef& d, const std::vector<Vec2>& corners) {
  Outline o;
  const double r = d.radius;
  if (corners.empty()) {
    for (int k = 0; k < d.arc_segments; ++k) {
      o.points.push_back(onCircle(r, kTwoPi * k / d.arc_segments));
      o.on_arc.push_back(true);
    }
    return o;
  }
  const std::size_t n = corners.size();
  std::vector<std::optional<Arc>> arcs(n);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = corners[i];
    const Vec2& q = corners[(i + 1) % n];
    if (n > 1 && straightEdge(p, q, r)) continue;
    const double from = angleOf(p) + std::acos(r / p.norm());
    double to = angleOf(q) - std::acos(r / q.norm());
    while (to <= from) to += kTwoPi;
    arcs[i] = Arc{from, to};
    total += to - from;
  }
  for (std::size_t i = 0; i < n; ++i) {
    o.points.push_back(corners[i]);
    o.on_arc.push_back(false);
    if (!arcs[i]) continue;
    const double share = (arcs[i]->to - arcs[i]->from) / total;
    appendArc(o, r, *arcs[i], std::max(1, static_cast<int>(std::lround(d.arc_segments * share))));
  }
  return o;
}

// Each vertex moved inward so that both adjacent edges move by t (a miter offset of the polygon).
Outline offsetInward(const Outline& o, double t) {
  Outline in = o;
  const std::size_t n = o.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = o.points[(i + n - 1) % n];
    const Vec2& p = o.points[i];
    const Vec2& next = o.points[(i + 1) % n];
    const Vec2 n0 = leftNormal(p - prev);
    const Vec2 n1 = leftNormal(next - p);
    in.points[i] = p + t * (n0 + n1) / (1.0 + n0.dot(n1));
  }
  return in;
}

bool convexCcw(const std::vector<Vec2>& pts) {
  const std::size_t n = pts.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = pts[(i + 1) % n] - pts[i];
    const Vec2 e1 = pts[(i + 2) % n] - pts[(i + 1) % n];
    if (cross(e0, e1) < -1e-12) return false;
  }
  return true;
}

// The part of the outline outside the circle: corners and the ends of each arc (the arcs' chords
// cut through the circle, so circle + this polygon = the outline). Convex: a subset of the hull.
std::vector<Vec2> frontPolygon(const Outline& o) {
  std::vector<Vec2> poly;
  const std::size_t n = o.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool arc_inside = o.on_arc[i] && o.on_arc[(i + n - 1) % n] && o.on_arc[(i + 1) % n];
    if (!arc_inside) poly.push_back(o.points[i]);
  }
  return poly;
}

struct MeshBuilder {
  TriMesh m;
  int position(const Vec3& p) {
    m.positions.push_back(p);
    return static_cast<int>(m.positions.size()) - 1;
  }
  int normal(const Vec3& n) {
    m.normals.push_back(n.normalized());
    return static_cast<int>(m.normals.size()) - 1;
  }
  void tri(int a, int na, int b, int nb, int c, int nc) {
    m.triangles.push_back({TriMesh::Corner{a, na}, TriMesh::Corner{b, nb}, TriMesh::Corner{c, nc}});
  }
  void quad(const std::array<Vec3, 4>& p, const std::array<Vec3, 4>& n) {
    int v[4], k[4];
    for (int i = 0; i < 4; ++i) {
      v[i] = position(p[static_cast<std::size_t>(i)]);
      k[i] = normal(n[static_cast<std::size_t>(i)]);
    }
    tri(v[0], k[0], v[1], k[1], v[2], k[2]);
    tri(v[0], k[0], v[2], k[2], v[3], k[3]);
  }

  // Vertical wall along a CCW outline, facing out (or in). Arc vertices get radial normals, so the
  // circle shades smoothly; at a corner the wall's own normal.
  void wall(const Outline& o, double z0, double z1, bool inward) {
    const std::size_t n = o.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      const Vec2 &a = o.points[i], &b = o.points[j];
      const Vec2 face = -leftNormal(b - a);  // outward
      const Vec2 na = o.on_arc[i] && o.on_arc[j] ? a.normalized() : face;
      const Vec2 nb = o.on_arc[i] && o.on_arc[j] ? b.normalized() : face;
      const double s = inward ? -1.0 : 1.0;
      const Vec3 nA(s * na.x(), s * na.y(), 0.0), nB(s * nb.x(), s * nb.y(), 0.0);
      const Vec3 a0(a.x(), a.y(), z0), a1(a.x(), a.y(), z1), b0(b.x(), b.y(), z0),
          b1(b.x(), b.y(), z1);
      if (inward) {
        quad({b0, a0, a1, b1}, {nB, nA, nA, nB});
      } else {
        quad({a0, b0, b1, a1}, {nA, nB, nB, nA});
      }
    }
  }

  // Flat fan over a convex CCW polygon at height z, facing up or down.
  void cap(const std::vector<Vec2>& poly, double z, bool up) {
    const int nz = normal(Vec3(0, 0, up ? 1.0 : -1.0));
    std::vector<int> v;
    for (const Vec2& p : poly) v.push_back(position(Vec3(p.x(), p.y(), z)));
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      if (up) {
        tri(v[0], nz, v[k], nz, v[k + 1], nz);
      } else {
        tri(v[0], nz, v[k + 1], nz, v[k], nz);
      }
    }
  }

  // Flat ring between two outlines with the same vertex count (inner[i] faces outer[i]).
  void ring(const Outline& outer, const Outline& inner, double z, bool up) {
    const Vec3 nz(0, 0, up ? 1.0 : -1.0);
    const std::size_t n = outer.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      const auto at = [z](const Vec2& p) { return Vec3(p.x(), p.y(), z); };
      std::array<Vec3, 4> q{at(outer.points[i]), at(outer.points[j]), at(inner.points[j]),
                            at(inner.points[i])};
      if (!up) std::reverse(q.begin(), q.end());
      quad(q, {nz, nz, nz, nz});
    }
  }
};

}  // namespace

const std::vector<std::string>& styleNames() {
  static const std::vector<std::string> names{"tangent",    "blunt",  "wide",
                                              "asymmetric", "plough", "none"};
  return names;
}

const char* styleName(WedgeStyle s) {
  return styleNames()[static_cast<std::size_t>(s)].c_str();
}

std::vector<Problem> problems(const SkirtDef& d) {
  std::vector<Problem> out;
  const auto need = [&out](bool ok, const char* field, std::string expected) {
    if (!ok) out.push_back({field, std::move(expected)});
  };
  need(d.radius > 0.0, "radius", "a number > 0 m");
  need(d.height > 0.0, "height", "a number > 0 m");
  need(d.clearance >= 0.0, "clearance", "a number >= 0 m");
  need(d.clearance < d.height, "clearance",
       "a number below height (" + metres(d.height) + "): the band must reach below its top");
  need(d.thickness > 0.0 && d.thickness < 0.5 * d.radius, "thickness",
       "a number in (0, radius / 2) m");
  need(d.friction >= 0.0, "friction", "a number >= 0");
  need(d.plate_bottom >= 0.0, "plate_bottom", "a number >= 0 m");
  need(d.plate_thickness > 0.0, "plate_thickness", "a number > 0 m");
  need(d.arc_segments >= 8 && d.arc_segments <= 4096, "arc_segments", "an integer in [8, 4096]");
  if (!(d.radius > 0.0)) return out;
  const std::string outside =
      "a number > radius (" + metres(d.radius) + "): the apex must lie outside the circle";
  switch (d.style) {
    case WedgeStyle::Tangent:
      need(d.apex_distance > d.radius, "apex_distance", outside);
      break;
    case WedgeStyle::Wide:
      need(d.apex_half_angle > 0.0 && d.apex_half_angle < 0.5 * std::numbers::pi, "apex_half_angle",
           "a number in (0, pi/2) rad");
      break;
    case WedgeStyle::Asymmetric:
      need(d.apex_distance > 0.0 && std::hypot(d.apex_distance, d.apex_offset) > d.radius,
           "apex_distance",
           "a number > 0 m with the apex (apex_distance, apex_offset) outside "
           "the circle of radius " +
               metres(d.radius));
      break;
    case WedgeStyle::Blunt: {
      need(d.apex_distance > d.radius, "apex_distance", outside);
      if (d.apex_distance > d.radius) {
        const TangentWedge w = tangentWedge(d.radius, d.apex_distance);
        need(d.nose_width > 0.0 && d.nose_width < 2.0 * w.yt, "nose_width",
             "a number in (0, " + metres(2.0 * w.yt) +
                 ") m: narrower than the wedge where its sides meet the circle");
      }
      break;
    }
    case WedgeStyle::Plough:
      need(d.blade_distance > d.radius, "blade_distance",
           "a number > radius (" + metres(d.radius) + "): the blade must lie outside the circle");
      need(d.blade_width > 0.0, "blade_width", "a number > 0 m");
      break;
    case WedgeStyle::None:
      break;
  }
  if (!out.empty()) return out;
  // What the bounds of each key cannot see (fuzz finding, fuzz/README.md): a wedge so long and
  // thin, or a nose so narrow, that its outline or the band's inner side (offset by the
  // thickness) is no longer convex, which buildSkirt cannot build.
  const Outline outline = outlineOf(d, cornersOf(d));
  if (!convexCcw(outline.points)) {
    need(false, "style",
         std::string("a ") + styleName(d.style) +
             " wedge whose outline is convex with these parameters");
  } else if (!convexCcw(offsetInward(outline, d.thickness).points)) {
    need(false, "thickness",
         "a number small enough that the band's inner side stays convex (" + metres(d.thickness) +
             " is too thick for this nose)");
  }
  return out;
}

std::vector<Vec3> Prism::points() const {
  std::vector<Vec3> pts;
  for (double z : {z0, z1})
    for (const Vec2& p : polygon) pts.emplace_back(p.x(), p.y(), z);
  return pts;
}

SkirtGeometry buildSkirt(const SkirtDef& def) {
  const std::vector<Problem> bad = problems(def);
  if (!bad.empty())
    throw std::invalid_argument("skirt: " + bad.front().field + ": " + bad.front().expected);
  SkirtGeometry g;
  g.def = def;
  g.corners = cornersOf(def);
  g.outline = outlineOf(def, g.corners);
  g.inner = offsetInward(g.outline, def.thickness);
  if (!convexCcw(g.outline.points) || !convexCcw(g.inner.points)) {
    throw std::invalid_argument("skirt: the parameters give no convex outline");
  }
  const std::size_t n = g.outline.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool ends_arc = g.outline.on_arc[i] &&
                          (!g.outline.on_arc[(i + n - 1) % n] || !g.outline.on_arc[(i + 1) % n]);
    if (ends_arc) g.tangent_points.push_back(g.outline.points[i]);
  }
  if (!g.corners.empty()) g.pieces.push_back(Prism{frontPolygon(g.outline), g.bottom(), g.top()});
  return g;
}

TriMesh bandMesh(const SkirtGeometry& g) {
  MeshBuilder b;
  b.wall(g.outline, g.bottom(), g.top(), false);
  b.wall(g.inner, g.bottom(), g.top(), true);
  b.ring(g.outline, g.inner, g.top(), true);
  b.ring(g.outline, g.inner, g.bottom(), false);
  return b.m;
}

TriMesh plateMesh(const SkirtGeometry& g) {
  MeshBuilder b;
  const double z0 = g.def.plate_bottom, z1 = z0 + g.def.plate_thickness;
  b.wall(g.outline, z0, z1, false);
  b.cap(g.outline.points, z1, true);
  b.cap(g.outline.points, z0, false);
  return b.m;
}

TriMesh prismMesh(const Prism& p) {
  MeshBuilder b;
  const Outline o{p.polygon, std::vector<bool>(p.polygon.size(), false)};
  b.wall(o, p.z0, p.z1, false);
  b.cap(p.polygon, p.z1, true);
  b.cap(p.polygon, p.z0, false);
  return b.m;
}

bool insideOutline(const Outline& o, const Vec2& p) {
  return signedDistance(o, p) < 0.0;
}

double signedDistance(const Outline& o, const Vec2& p) {
  const std::size_t n = o.points.size();
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = o.points[i];
    const Vec2 e = o.points[(i + 1) % n] - a;
    if (cross(e, p - a) < 0.0) inside = false;  // right of a CCW edge: outside the convex outline
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    nearest = std::min(nearest, (a + t * e - p).norm());
  }
  return inside ? -nearest : nearest;
}

}  // namespace zt::skirt
