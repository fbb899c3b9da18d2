#include "sensors/pixy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

#include "sensors/robot_solid.hpp"

namespace zt::sensors {
namespace {

constexpr double kTimeEps = 1e-9;  // s, frame times are sums of periods; ticks are exact multiples
constexpr std::uint16_t kEmpty = 0;

// Unit directions: a Fibonacci sphere of 48 plus the 6 axes. Support points in these directions
// outline a mesh's silhouette to within a few percent of its size from any viewpoint.
std::vector<Vec3> supportDirections() {
  std::vector<Vec3> dirs = {Vec3::UnitX(),  -Vec3::UnitX(), Vec3::UnitY(),
                            -Vec3::UnitY(), Vec3::UnitZ(),  -Vec3::UnitZ()};
  constexpr int kSpiral = 48;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kSpiral; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kSpiral;
    const double r = std::sqrt(1.0 - z * z);
    dirs.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return dirs;
}

// An object's drawable outline in its body frame: support points and the box around its mesh.
struct Outline {
  std::vector<Vec3> points;  // m, body frame
  Vec3 lo = Vec3::Zero();    // m, box of every visual vertex, body frame
  Vec3 hi = Vec3::Zero();
  Vec3 centre() const { return 0.5 * (lo + hi); }
  double radius() const { return 0.5 * (hi - lo).norm(); }
  bool empty() const { return points.empty(); }
};

// Outline of the body's visuals on `link` ("" = every visual).
Outline outlineOf(const desc::BodyDescription& body, const std::string& link) {
  std::vector<Vec3> verts;
  for (const desc::Visual& v : body.visuals) {
    if (!link.empty() && v.link != link) continue;
    const auto& p = v.mesh.positions;
    for (std::size_t k = 0; k + 2 < p.size(); k += 3)
      verts.push_back(v.pose * Vec3(p[k], p[k + 1], p[k + 2]));
  }
  Outline o;
  if (verts.empty()) return o;
  o.lo = o.hi = verts.front();
  for (const Vec3& v : verts) {
    o.lo = o.lo.cwiseMin(v);
    o.hi = o.hi.cwiseMax(v);
  }
  std::set<std::size_t> chosen;
  for (const Vec3& d : supportDirections()) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < verts.size(); ++k) {
      if (verts[k].dot(d) > verts[best].dot(d)) best = k;
    }
    chosen.insert(best);
  }
  for (std::size_t k : chosen) o.points.push_back(verts[k]);
  return o;
}

// Corners of a box bounding each collision shape, in the body frame.
std::vector<Vec3> shapeCorners(const desc::CollisionShape& s) {
  if (s.kind == desc::ShapeKind::ConvexHull) {
    std::vector<Vec3> out;
    for (const Vec3& p : s.hull_points) out.push_back(s.pose * p);
    return out;
  }
  Vec3 half;
  if (s.kind == desc::ShapeKind::Box)
    half = 0.5 * s.box_size;
  else if (s.kind == desc::ShapeKind::Sphere)
    half = Vec3::Constant(s.radius);
  else
    half = Vec3(s.radius, s.radius, 0.5 * s.length);
  std::vector<Vec3> out;
  for (int c = 0; c < 8; ++c) {
    out.push_back(s.pose * Vec3((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(),
                                (c & 4) ? half.z() : -half.z()));
  }
  return out;
}

// The triangles of one visual, in the body frame, with the box around them (a ray that misses
// the box cannot hit one of them).
struct Cap {
  std::vector<std::array<Vec3, 3>> triangles;
  Vec3 lo = Vec3::Zero();  // m
  Vec3 hi = Vec3::Zero();  // m
};

// Whether the ray (o, d) passes through the box [lo, hi], padded by 1 um so that a triangle on
// its face is never missed by rounding, at a distance in [0, limit] (slab test).
bool rayMeetsBox(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi, double limit) {
  constexpr double kPad = 1e-6;  // m
  double t0 = 0.0, t1 = limit;
  for (int k = 0; k < 3; ++k) {
    const double a = lo[k] - kPad, b = hi[k] + kPad;
    if (d[k] == 0.0) {
      if (o[k] < a || o[k] > b) return false;
      continue;
    }
    double ta = (a - o[k]) / d[k], tb = (b - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

// The robot's visuals (not the marker) reaching above the marker's bottom, in the body frame:
// on the Zumo the Pixy and its post, which hide the marker's top seen from the front. Visual
// meshes, not collision boxes, so that the hidden part matches the renderer's.
std::vector<Cap> capsOf(const desc::BodyDescription& body, double marker_bottom) {
  std::vector<Cap> out;
  for (const desc::Visual& v : body.visuals) {
    if (v.link == "marker" || v.rgba[3] < 1.0f) continue;
    const auto& p = v.mesh.positions;
    const auto vert = [&](std::uint32_t i) {
      return v.pose * Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    };
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 2 < p.size(); k += 3)
      top = std::max(top, vert(static_cast<std::uint32_t>(k / 3)).z());
    if (top <= marker_bottom) continue;
    Cap cap;
    const auto& idx = v.mesh.indices;
    for (std::size_t k = 0; k + 2 < idx.size(); k += 3)
      cap.triangles.push_back({vert(idx[k]), vert(idx[k + 1]), vert(idx[k + 2])});
    if (cap.triangles.empty()) continue;
    cap.lo = cap.hi = cap.triangles.front()[0];
    for (const auto& tri : cap.triangles) {
      for (const Vec3& p : tri) {
        cap.lo = cap.lo.cwiseMin(p);
        cap.hi = cap.hi.cwiseMax(p);
      }
    }
    out.push_back(std::move(cap));
  }
  return out;
}

// Möller-Trumbore: distance along the ray (o, d) to the triangle, if it is hit in front.
std::optional<double> triangleHit(const Vec3& o, const Vec3& d, const std::array<Vec3, 3>& t) {
  const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
  const Vec3 pv = d.cross(e2);
  const double det = e1.dot(pv);
  if (std::abs(det) < 1e-15) return std::nullopt;
  const double inv = 1.0 / det;
  const Vec3 tv = o - t[0];
  const double u = tv.dot(pv) * inv;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 qv = tv.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double dist = e2.dot(qv) * inv;
  if (dist < 0) return std::nullopt;
  return dist;
}

struct Sphere {
  Vec3 centre = Vec3::Zero();  // m, body frame
  double radius = 0.0;         // m
};

Sphere boundingSphere(const desc::BodyDescription& body) {
  std::vector<Vec3> pts;
  for (const auto& s : body.shapes) {
    const auto c = shapeCorners(s);
    pts.insert(pts.end(), c.begin(), c.end());
  }
  Sphere sp;
  if (pts.empty()) return sp;
  Vec3 lo = pts.front(), hi = pts.front();
  for (const Vec3& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  sp.centre = 0.5 * (lo + hi);
  for (const Vec3& p : pts) sp.radius = std::max(sp.radius, (p - sp.centre).norm());
  return sp;
}

// A vertical cylinder in a body frame, z from 0 to top: a cheap bound of some of its parts.
struct Column {
  double x = 0.0;       // m, axis
  double y = 0.0;       // m
  double radius = 0.0;  // m
  double top = 0.0;     // m
  // Whether the segment a-b (body frame), fattened by `margin`, passes through the column.
  bool crossedBy(const Vec3& a, const Vec3& b, double margin) const {
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double ox = a.x() - x, oy = a.y() - y;
    const double r = radius + margin;
    const double qa = dx * dx + dy * dy, qb = 2 * (ox * dx + oy * dy),
                 qc = ox * ox + oy * oy - r * r;
    double s0 = 0.0, s1 = 1.0;
    if (qa < 1e-18) {
      if (qc > 0) return false;
    } else {
      const double disc = qb * qb - 4 * qa * qc;
      if (disc < 0) return false;
      const double root = std::sqrt(disc);
      s0 = std::max(0.0, (-qb - root) / (2 * qa));
      s1 = std::min(1.0, (-qb + root) / (2 * qa));
      if (s0 > s1) return false;
    }
    const double z0 = a.z() + s0 * (b.z() - a.z()), z1 = a.z() + s1 * (b.z() - a.z());
    return std::min(z0, z1) <= top + margin;
  }
};

// Two columns around a robot's collision shapes: those wholly below `split` (skirt, chassis,
// tracks) and the rest (marker, post, Pixy).
std::vector<Column> columnsOf(const desc::BodyDescription& body, double split) {
  std::vector<Column> out;
  for (bool low : {true, false}) {
    std::vector<Vec3> pts;
    for (const auto& s : body.shapes) {
      const auto c = shapeCorners(s);
      double top = -std::numeric_limits<double>::infinity();
      for (const Vec3& p : c) top = std::max(top, p.z());
      if ((top <= split) == low) pts.insert(pts.end(), c.begin(), c.end());
    }
    if (pts.empty()) continue;
    double x0 = pts[0].x(), x1 = x0, y0 = pts[0].y(), y1 = y0, top = pts[0].z();
    for (const Vec3& p : pts) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
      top = std::max(top, p.z());
    }
    Column col{0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0, top};
    for (const Vec3& p : pts)
      col.radius = std::max(col.radius, std::hypot(p.x() - col.x, p.y() - col.y));
    out.push_back(col);
  }
  return out;
}

constexpr double kNoLimit = std::numeric_limits<double>::infinity();  // m, an unbounded ray

// Entry distance of the ray (o, unit d) into the upright cylinder inscribed in the box [lo, hi]
// (the marker collar); nullopt when it misses.
std::optional<double> collarEntry(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi) {
  return uprightCylinderEntry(o, d, 0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()),
                              0.25 * ((hi.x() - lo.x()) + (hi.y() - lo.y())), lo.z(), hi.z(),
                              kNoLimit);
}

struct P2 {
  double x = 0.0;
  double y = 0.0;
};

double cross(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain; pts is reordered. Returns the hull, no repeated end point.
std::vector<P2> convexHull(std::vector<P2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return pts;
  std::vector<P2> h(2 * pts.size());
  std::size_t k = 0;
  for (const P2& p : pts) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
    h[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

struct PixelBox {
  int x0 = std::numeric_limits<int>::max();
  int y0 = std::numeric_limits<int>::max();
  int x1 = -1;  // inclusive
  int y1 = -1;
  bool empty() const { return x1 < x0; }
  void add(int x, int y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  void add(const PixelBox& b) {
    if (b.empty()) return;
    add(b.x0, b.y0);
    add(b.x1, b.y1);
  }
};

}  // namespace

// --- GeometricPixy -----------------------------------------------------------------------------

struct GeometricPixy::Impl {
  desc::CameraDef def;
  Lens lens;
  int width = 0;
  int height = 0;
  Iso3 camera_in_body = Iso3::Identity();
  Outline puck;    // puck body frame
  Outline marker;  // robot body frame
  Sphere robot_bound;
  std::vector<Cap> caps;              // robot body frame, see capsOf
  std::vector<Column> robot_columns;  // body frame: low body (skirt, chassis) and the parts above
  RobotSolid robot_solid;             // body frame: the collision shapes, for exact sight lines
  std::vector<std::uint8_t> own;      // 1 where the robot sees its own body
  // Per row, the own body's columns when they form one interval (left > right: none).
  struct OwnSpan {
    bool single = true;
    int left = 0;
    int right = -1;
  };
  std::vector<OwnSpan> own_spans;
  std::vector<std::uint16_t> labels;
  std::vector<double> row_left, row_right;  // px, draw's scratch: hull crossings per row
  vision::SignatureHits hits;
  int rays = 0;

  enum class Kind { Puck, Marker };
  struct Object {
    std::uint16_t label = 0;
    Kind kind = Kind::Puck;
    const Outline* outline = nullptr;
    int index = 0;    // puck or robot index
    Iso3 pose;        // body frame in the arena
    double distance;  // m, lens to outline centre
    PixelBox box;
  };
  std::vector<Object> objects;
  std::vector<Iso3> robot_to_body;  // this frame's arena-to-body transform of every robot

  Impl(const desc::WorldDescription& w)
      : def(w.camera),
        lens(w.camera.lens),
        width(w.camera.lens.width),
        height(w.camera.lens.height),
        robot_solid(w.robots.body) {
    const desc::Frame* cam = w.robots.body.findFrame("pixy_optical");
    if (cam == nullptr)
      throw std::invalid_argument("GeometricPixy: the robot URDF has no pixy_optical link");
    camera_in_body = cam->pose;
    puck = outlineOf(w.pucks.body, "");
    marker = outlineOf(w.robots.body, "marker");
    robot_bound = boundingSphere(w.robots.body);
    caps = capsOf(w.robots.body, marker.empty() ? 0.0 : marker.lo.z());
    robot_columns = columnsOf(w.robots.body, marker.empty() ? 0.0 : marker.lo.z());
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    labels.assign(n, kEmpty);
    hits.width = width;
    hits.height = height;
    hits.sig.assign(n, 0);
    hits.row_spans.assign(static_cast<std::size_t>(height), noSpan());
    own = ownBodyMask(w);
    maskTranslucentParts(w.robots.body);
    own_spans = ownSpans();
  }

  // The renderer blends translucent visuals (alpha < 1: the Zumo's clear acrylic plate) over
  // what lies behind them, which tints a puck seen through the plate out of its signature: so
  // the own robot's translucent parts hide what is behind them too. Each is taken as a flat
  // sheet at its top height with its convex outline (a horizontal plate).
  void maskTranslucentParts(const desc::BodyDescription& body) {
    for (const desc::Visual& v : body.visuals) {
      if (v.rgba[3] >= 1.0f || v.mesh.positions.empty()) continue;
      std::vector<P2> xy;
      double top = -std::numeric_limits<double>::infinity();
      const auto& p = v.mesh.positions;
      for (std::size_t k = 0; k + 2 < p.size(); k += 3) {
        const Vec3 q = v.pose * Vec3(p[k], p[k + 1], p[k + 2]);
        xy.push_back(P2{q.x(), q.y()});
        top = std::max(top, q.z());
      }
      const std::vector<P2> outline = convexHull(std::move(xy));
      const Vec3 o = camera_in_body.translation();
      if (outline.size() < 3 || !(o.z() > top)) continue;
      for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
          const Vec3 d = camera_in_body.linear() * lens.unproject(x + 0.5, y + 0.5);
          if (!(d.z() < 0)) continue;
          const double t = (top - o.z()) / d.z();
          const P2 hit{o.x() + t * d.x(), o.y() + t * d.y()};
          bool inside = true;  // counter-clockwise hull: inside = left of every edge
          for (std::size_t k = 0; k < outline.size() && inside; ++k)
            inside = cross(outline[k], outline[(k + 1) % outline.size()], hit) >= 0;
          if (inside) own[at(x, y)] = 1;
        }
      }
    }
  }

  // Rays from the lens of a lone robot standing in the arena's middle: the pixels where it sees
  // itself. The lens sits inside the outline of the robot's low body (skirt, chassis) and looks
  // forward and down, so in each image column the own body is one run of rows reaching up from
  // the bottom edge: a bisection per column finds its top (about 9 rays per column).
  std::vector<std::uint8_t> ownBodyMask(const desc::WorldDescription& w) const {
    std::vector<std::uint8_t> mask(
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
    phys::PhysicsWorld lone(w.physics, w.arena.body);
    const int id = lone.addRobot(w.robots.body, w.robots.drive,
                                 Pose2{w.arena.width / 2, w.arena.height / 2, 0.0});
    const Iso3 cam = lone.robotPose(id) * camera_in_body;
    const double reach = robot_bound.radius * 2.0 + 0.05;  // m, farther than any own part
    const auto seesSelf = [&](int x, int y) {
      const Vec3 d = cam.linear() * lens.unproject(x + 0.5, y + 0.5);
      const auto hit = lone.rayCast(cam.translation(), cam.translation() + reach * d);
      return hit && hit->body.kind == phys::BodyKind::Robot;
    };
    for (int x = 0; x < width; ++x) {
      if (!seesSelf(x, height - 1)) continue;
      int lo = -1,
          hi = height - 1;  // row lo does not see the body (or is above the image), hi does
      while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        (seesSelf(x, mid) ? hi : lo) = mid;
      }
      for (int y = hi; y < height; ++y) mask[at(x, y)] = 1;
    }
    return mask;
  }

  std::vector<OwnSpan> ownSpans() const {
    std::vector<OwnSpan> spans(static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
      OwnSpan& sp = spans[static_cast<std::size_t>(y)];
      int runs = 0;
      for (int x = 0; x < width; ++x) {
        if (!own[at(x, y)]) continue;
        if (x == 0 || !own[at(x - 1, y)]) ++runs;
        if (sp.right < sp.left) sp.left = x;
        sp.right = x;
      }
      sp.single = runs <= 1;
    }
    return spans;
  }

  vision::SignatureHits::Span noSpan() const { return {width, 0}; }
  // Row y now holds hits in columns [a, b] too.
  void widenSpan(int y, int a, int b) {
    vision::SignatureHits::Span& s = hits.row_spans[static_cast<std::size_t>(y)];
    s.begin = std::min(s.begin, a);
    s.end = std::max(s.end, b + 1);
  }

  std::size_t at(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x;
  }

  // Empties what the last frame drew (only its objects' boxes: most of the image stays empty).
  void clear() {
    for (const Object& obj : objects) {
      if (obj.box.empty()) continue;
      for (int y = obj.box.y0; y <= obj.box.y1; ++y) {
        const auto a = static_cast<std::ptrdiff_t>(at(obj.box.x0, y));
        const auto b = static_cast<std::ptrdiff_t>(at(obj.box.x1, y)) + 1;
        std::fill(labels.begin() + a, labels.begin() + b, kEmpty);
        std::fill(hits.sig.begin() + a, hits.sig.begin() + b, std::uint8_t{0});
        hits.row_spans[static_cast<std::size_t>(y)] = noSpan();
      }
    }
    objects.clear();
    rays = 0;
  }

  // Step 1: the objects worth drawing, far first.
  void collect(const phys::PhysicsWorld& ph, int robot, const Iso3& cam_inv, const Vec3& robot_xy) {
    const double max_angle = lens.maxFieldAngle();
    const auto consider = [&](Kind kind, int index, const Iso3& pose, const Outline& o,
                              double range) {
      if (o.empty()) return;
      const Vec3 c = pose * o.centre();
      if (std::hypot(c.x() - robot_xy.x(), c.y() - robot_xy.y()) > range + kCullMargin) return;
      const Vec3 cc = cam_inv * c;
      const double dist = cc.norm();
      const double r = o.radius();
      if (dist > r) {
        const double off_axis = std::acos(std::clamp(cc.z() / dist, -1.0, 1.0));
        if (off_axis > max_angle + std::asin(r / dist)) return;
      }
      const auto label =
          static_cast<std::uint16_t>(1 + (kind == Kind::Puck ? index : ph.puckCount() + index));
      objects.push_back(Object{label, kind, &o, index, pose, dist, {}});
    };
    for (int i = 0; i < ph.puckCount(); ++i)
      consider(Kind::Puck, i, ph.puckPose(i), puck, def.puck_range);
    for (int j = 0; j < ph.robotCount(); ++j) {
      if (j == robot) continue;
      const Iso3 pose = ph.robotPose(j);
      consider(Kind::Marker, j, pose, marker, def.robot_range);
    }
    std::stable_sort(objects.begin(), objects.end(),
                     [](const Object& a, const Object& b) { return a.distance > b.distance; });
  }

  // For rows y0..y1, the leftmost and rightmost x where the hull's edges cross the row's pixel
  // centre line (half-open in y, so a vertex on the line counts once): each edge visits only the
  // rows its y span covers, a convex hull's two crossings per row instead of every edge per row.
  void rowCrossings(const std::vector<P2>& hull, int y0, int y1) {
    const auto rows = static_cast<std::size_t>(y1 - y0 + 1);
    row_left.assign(rows, std::numeric_limits<double>::infinity());
    row_right.assign(rows, -std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const P2& a = hull[k];
      const P2& b = hull[(k + 1) % hull.size()];
      // A row or so either side of the span; the exact test below decides.
      const int r0 = std::max(y0, static_cast<int>(std::floor(std::min(a.y, b.y) - 0.5)));
      const int r1 = std::min(y1, static_cast<int>(std::ceil(std::max(a.y, b.y) - 0.5)));
      for (int y = r0; y <= r1; ++y) {
        const double yc = y + 0.5;
        if ((a.y <= yc && yc < b.y) || (b.y <= yc && yc < a.y)) {
          const double x = a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y);
          const auto i = static_cast<std::size_t>(y - y0);
          row_left[i] = std::min(row_left[i], x);
          row_right[i] = std::max(row_right[i], x);
        }
      }
    }
  }

  // Step 2: fills the hull of the projected support points; the own body's pixels stay free.
  void draw(Object& obj, const Iso3& cam_inv) {
    const Outline& o = *obj.outline;
    const auto sig = static_cast<std::uint8_t>(obj.kind == Kind::Puck ? def.puck_signature
                                                                      : def.robot_signature);
    std::vector<P2> pts;
    pts.reserve(o.points.size());
    const Iso3 to_cam = cam_inv * obj.pose;
    for (const Vec3& p : o.points) {
      if (const auto px = lens.projectUnclipped(to_cam * p)) pts.push_back(P2{px->x, px->y});
    }
    const std::vector<P2> hull = convexHull(std::move(pts));
    if (hull.size() < 3) return;
    double ymin = hull[0].y, ymax = hull[0].y;
    for (const P2& p : hull) {
      ymin = std::min(ymin, p.y);
      ymax = std::max(ymax, p.y);
    }
    const int y0 = std::max(0, static_cast<int>(std::ceil(ymin - 0.5)));
    const int y1 = std::min(height - 1, static_cast<int>(std::floor(ymax - 0.5)));
    if (y0 > y1) return;
    rowCrossings(hull, y0, y1);
    for (int y = y0; y <= y1; ++y) {
      const double xl = row_left[static_cast<std::size_t>(y - y0)];
      const double xr = row_right[static_cast<std::size_t>(y - y0)];
      if (!(xl <= xr)) continue;
      const int x0 = std::max(0, static_cast<int>(std::ceil(xl - 0.5)));
      const int x1 = std::min(width - 1, static_cast<int>(std::floor(xr - 0.5)));
      if (x0 > x1) continue;
      const auto fill = [&](int a, int b) {  // columns [a, b] of row y, none of them own
        if (a > b) return;
        std::fill(labels.begin() + static_cast<std::ptrdiff_t>(at(a, y)),
                  labels.begin() + static_cast<std::ptrdiff_t>(at(b, y)) + 1, obj.label);
        std::fill(hits.sig.begin() + static_cast<std::ptrdiff_t>(at(a, y)),
                  hits.sig.begin() + static_cast<std::ptrdiff_t>(at(b, y)) + 1, sig);
        obj.box.add(a, y);
        obj.box.add(b, y);
        widenSpan(y, a, b);
      };
      const OwnSpan& os = own_spans[static_cast<std::size_t>(y)];
      if (os.single) {  // the row's own pixels are the columns [os.left, os.right] (maybe none)
        fill(x0, std::min(x1, os.left - 1));
        fill(std::max(x0, os.right + 1), x1);
        continue;
      }
      for (int x = x0; x <= x1; ++x) {
        const std::size_t i = at(x, y);
        if (own[i]) continue;
        labels[i] = obj.label;
        hits.sig[i] = sig;
        obj.box.add(x, y);
        widenSpan(y, x, x);
      }
    }
  }

  // Step 4: the robots that may stand between the lens and obj: every robot other than the
  // viewer (and, for a marker, other than its own robot, whose parts the caps handle) with a
  // bounding column that the line of sight crosses. Indices into robot_to_body.
  std::vector<int> robotsNear(int robot, const Object& obj, const Vec3& lens_pos) const {
    std::vector<int> out;
    const Vec3 c = obj.pose * obj.outline->centre();
    for (int k = 0; k < static_cast<int>(robot_to_body.size()); ++k) {
      if (k == robot || (obj.kind == Kind::Marker && k == obj.index)) continue;
      const Iso3& to_body = robot_to_body[static_cast<std::size_t>(k)];
      const Vec3 a = to_body * lens_pos, b = to_body * c;
      if (std::any_of(robot_columns.begin(), robot_columns.end(), [&](const Column& col) {
            return col.crossedBy(a, b, obj.outline->radius());
          }))
        out.push_back(k);
    }
    return out;
  }

  // One cell of an object's footprint: its pixel rectangle and the sample pixel for its ray.
  struct Cell {
    int xa = 0, xb = 0, ya = 0, yb = 0;  // columns [xa, xb), rows [ya, yb)
    int sx = -1, sy = -1;                // the object's pixel nearest the cell centre; -1 = none
  };

  Cell cellOf(const Object& obj, int cx, int cy, int nx, int ny) const {
    const int w = obj.box.x1 - obj.box.x0 + 1, h = obj.box.y1 - obj.box.y0 + 1;
    Cell c{obj.box.x0 + cx * w / nx, obj.box.x0 + (cx + 1) * w / nx, obj.box.y0 + cy * h / ny,
           obj.box.y0 + (cy + 1) * h / ny};
    const double mx = 0.5 * (c.xa + c.xb), my = 0.5 * (c.ya + c.yb);
    double best = std::numeric_limits<double>::infinity();
    for (int y = c.ya; y < c.yb; ++y) {
      for (int x = c.xa; x < c.xb; ++x) {
        if (labels[at(x, y)] != obj.label) continue;
        const double d2 = (x + 0.5 - mx) * (x + 0.5 - mx) + (y + 0.5 - my) * (y + 0.5 - my);
        if (d2 < best) {
          best = d2;
          c.sx = x;
          c.sy = y;
        }
      }
    }
    return c;
  }

  // Whether a robot body stands between the lens and the object along the cell's sample ray.
  bool blocked(const std::vector<int>& occluders, const Object& obj, const Cell& c,
               const Iso3& cam) {
    const Outline& o = *obj.outline;
    const Vec3 dir = cam.linear() * lens.unproject(c.sx + 0.5, c.sy + 0.5);
    const Vec3 from = cam.translation();
    const Iso3 to_body = obj.pose.inverse();
    const Vec3 bo = to_body * from, bd = to_body.linear() * dir;
    const bool is_marker = obj.kind == Kind::Marker;
    const double entry =
        (is_marker ? collarEntry(bo, bd, o.lo, o.hi) : boxEntry(bo, bd, o.lo, o.hi, kNoLimit))
            .value_or((obj.pose * o.centre() - from).norm());
    // The marker's own robot's parts above it: exact ray-triangle tests in the body frame.
    if (is_marker) {
      for (const Cap& cap : caps) {
        if (!rayMeetsBox(bo, bd, cap.lo, cap.hi, entry)) continue;
        for (const auto& tri : cap.triangles) {
          const auto t = triangleHit(bo, bd, tri);
          if (t && *t < entry) return true;
        }
      }
    }
    if (occluders.empty()) return false;
    ++rays;
    return std::any_of(occluders.begin(), occluders.end(), [&](int k) {
      const Iso3& to_body = robot_to_body[static_cast<std::size_t>(k)];
      return robot_solid.entry(to_body * from, to_body.linear() * dir, entry).has_value();
    });
  }

  void hide(const Object& obj, const Cell& c) {
    for (int y = c.ya; y < c.yb; ++y) {
      for (int x = c.xa; x < c.xb; ++x) {
        if (labels[at(x, y)] != obj.label) continue;
        labels[at(x, y)] = kEmpty;
        hits.sig[at(x, y)] = 0;
      }
    }
  }

  // Clears every pixel of obj (its whole box: the cells of resolveOcclusion tile it).
  void hideAll(const Object& obj) {
    hide(obj, Cell{obj.box.x0, obj.box.x1 + 1, obj.box.y0, obj.box.y1 + 1});
  }

  // Step 4 on a grid of up to kRayGrid x kRayGrid cells. The four corner cells and the centre
  // one are probed first; when they agree the whole footprint takes their verdict (an object
  // wholly in sight or wholly hidden, the common cases), else every cell casts its own ray.
  // Only the probed cells are measured out (a scan of their pixels) until the probes disagree.
  void resolveOcclusion(const Object& obj, const std::vector<int>& occluders, const Iso3& cam) {
    const int nx = std::min(kRayGrid, obj.box.x1 - obj.box.x0 + 1);
    const int ny = std::min(kRayGrid, obj.box.y1 - obj.box.y0 + 1);
    const std::size_t count = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    std::vector<std::optional<Cell>> cells(count);
    const auto cell = [&](std::size_t k) -> const Cell& {
      if (!cells[k]) {
        const int i = static_cast<int>(k);
        cells[k] = cellOf(obj, i % nx, i / nx, nx, ny);
      }
      return *cells[k];
    };
    std::vector<int> verdict(count, -1);  // -1 = not cast, 0 = in sight, 1 = hidden
    const auto cast = [&](std::size_t k) {
      if (verdict[k] < 0 && cell(k).sx >= 0) verdict[k] = blocked(occluders, obj, cell(k), cam);
      return verdict[k];
    };
    const std::size_t last = count - 1;
    const std::size_t probes[] = {0, static_cast<std::size_t>(nx - 1),
                                  last - static_cast<std::size_t>(nx - 1), last,
                                  static_cast<std::size_t>((ny / 2) * nx + nx / 2)};
    int seen = -1;
    bool agree = true;
    for (std::size_t k : probes) {
      const int v = cast(k);
      if (v < 0) continue;
      if (seen >= 0 && v != seen) agree = false;
      seen = v;
    }
    if (agree) {
      if (seen == 1) hideAll(obj);
      return;
    }
    for (std::size_t k = 0; k < count; ++k) cell(k);  // measured before any cell is cleared
    for (std::size_t k = 0; k < count; ++k) {
      if (cast(k) == 1) hide(obj, *cells[k]);
    }
  }
};

GeometricPixy::GeometricPixy(const desc::WorldDescription& world)
    : impl_(std::make_unique<Impl>(world)) {}
GeometricPixy::~GeometricPixy() = default;

std::vector<vision::Block> GeometricPixy::frame(const WorldView& view, int robot) {
  Impl& m = *impl_;
  const phys::PhysicsWorld& ph = view.physics;
  m.clear();
  const Iso3 body = ph.robotPose(robot);
  const Iso3 cam = body * m.camera_in_body;
  const Iso3 cam_inv = cam.inverse();
  m.robot_to_body.clear();
  for (int k = 0; k < ph.robotCount(); ++k) m.robot_to_body.push_back(ph.robotPose(k).inverse());
  m.collect(ph, robot, cam_inv, body.translation());
  for (auto& obj : m.objects) m.draw(obj, cam_inv);
  for (const auto& obj : m.objects) {
    if (obj.box.empty()) continue;
    const std::vector<int> occluders = m.robotsNear(robot, obj, cam.translation());
    const bool own_caps = obj.kind == Impl::Kind::Marker && !m.caps.empty();  // its own Pixy
    if (own_caps || !occluders.empty()) m.resolveOcclusion(obj, occluders, cam);
  }
  m.hits.first_row = m.height;  // the rows the objects' boxes span; none when nothing was drawn
  m.hits.last_row = -1;
  for (const auto& obj : m.objects) {
    if (obj.box.empty()) continue;
    m.hits.first_row = std::min(m.hits.first_row, obj.box.y0);
    m.hits.last_row = std::max(m.hits.last_row, obj.box.y1);
  }
  return vision::detectBlocksInHits(m.hits, m.def.ccc);
}

const std::vector<std::uint16_t>& GeometricPixy::lastLabels() const {
  return impl_->labels;
}
int GeometricPixy::lastRayCount() const {
  return impl_->rays;
}
const std::vector<std::uint8_t>& GeometricPixy::ownBodyMask() const {
  return impl_->own;
}

// --- range, transfer, latency -------------------------------------------------------------------

PixyRange::PixyRange(const desc::WorldDescription& world) : lens_(world.camera.lens) {
  const desc::Frame* cam = world.robots.body.findFrame("pixy_optical");
  const desc::Frame* marker = world.robots.body.findFrame("marker");
  if (cam == nullptr || marker == nullptr)
    throw std::invalid_argument("PixyRange: robot URDF lacks pixy_optical or marker");
  camera_in_body_ = cam->pose;
  marker_height_ = marker->pose.translation().z();
}

double PixyRange::rangeAt(double px, double py, double height) const {
  const Vec3 d = camera_in_body_.linear() * lens_.unproject(px, py);
  const Vec3 o = camera_in_body_.translation();
  if (!(d.z() < 0.0) || o.z() <= height) return std::numeric_limits<double>::infinity();
  const double t = (height - o.z()) / d.z();
  const Vec3 p = o + t * d;
  return std::hypot(p.x(), p.y());
}

// Block fields are the firmware's inclusive-edge ones: left = x - width / 2 (integer division, as
// x = left + width / 2), right = left + width, top and bottom likewise.
double PixyRange::puck(const vision::Block& b) const {
  const int left = b.x - b.width / 2;
  const int top = b.y - b.height / 2;
  return rangeAt(left + 0.5 * (b.width + 1), top + b.height + 0.5, 0.0);
}

double PixyRange::robot(const vision::Block& b) const {
  const int left = b.x - b.width / 2;
  const int top = b.y - b.height / 2;
  return rangeAt(left + 0.5 * (b.width + 1), top + 0.5 * (b.height + 1), marker_height_);
}

PixyFrame receive(const std::vector<vision::Block>& all, double capture_time,
                  const desc::CameraDef& def, const PixyRange& range) {
  PixyFrame f;
  f.capture_time = capture_time;
  const std::size_t sent =
      std::min(all.size(), static_cast<std::size_t>(std::max(def.max_blocks_sent, 0)));
  for (std::size_t k = 0; k < sent; ++k) {
    const vision::Block& b = all[k];
    if (b.signature == def.puck_signature && range.puck(b) > def.puck_range) continue;
    if (b.signature == def.robot_signature && range.robot(b) > def.robot_range) continue;
    f.blocks.push_back(b);
  }
  f.flags = vision::sideFlags(f.blocks, def.puck_signature, def.robot_signature, def.lens.width);
  return f;
}

PixyFeed::PixyFeed(const desc::CameraDef& def)
    : period_(1.0 / def.frame_rate), latency_(def.latency) {}

bool PixyFeed::frameDue(double t) const {
  return t + kTimeEps >= static_cast<double>(frames_) * period_;
}

void PixyFeed::push(PixyFrame frame) {
  while (static_cast<double>(frames_) * period_ <= frame.capture_time + kTimeEps) ++frames_;
  queue_.push_back(std::move(frame));
}

const PixyFrame& PixyFeed::current(double t) {
  const double seen_before = t - latency_ + kTimeEps;
  // Drop frames a newer deliverable frame has replaced.
  while (queue_.size() >= 2 && queue_[1].capture_time <= seen_before) queue_.pop_front();
  if (queue_.empty() || queue_.front().capture_time > seen_before) return none_;
  return queue_.front();
}

}  // namespace zt::sensors
