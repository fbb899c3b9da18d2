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

#include "core/geometry.hpp"
#include "sensors/pixy_geometry.hpp"
#include "sensors/robot_solid.hpp"

namespace zt::sensors {
namespace {

constexpr std::uint16_t kEmpty = 0;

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
  double max_field_angle = 0.0;  // rad, lens.maxFieldAngle(), computed once: the lens is fixed
  int width = 0;
  int height = 0;
  Iso3 camera_in_body = Iso3::Identity();
  Outline puck;                       // puck body frame
  Outline marker;                     // robot body frame
  Sphere robot_bound;                 // robot body frame, around the collision shapes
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
        max_field_angle(lens.maxFieldAngle()),
        width(w.camera.lens.width),
        height(w.camera.lens.height),
        robot_solid(w.robots.body) {
    const desc::Frame* cam = w.robots.body.findFrame("pixy_optical");
    if (cam == nullptr)
      throw std::invalid_argument("GeometricPixy: the robot URDF has no pixy_optical link");
    camera_in_body = cam->pose;
    puck = outlineOf(w.pucks.body, "");
    marker = outlineOf(w.robots.body, "marker");
    robot_bound = collisionBound(w.robots.body);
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
      std::vector<Vec2> xy;
      double top = -std::numeric_limits<double>::infinity();
      const auto& p = v.mesh.positions;
      for (std::size_t k = 0; k + 2 < p.size(); k += 3) {
        const Vec3 q = v.pose * Vec3(p[k], p[k + 1], p[k + 2]);
        xy.emplace_back(q.x(), q.y());
        top = std::max(top, q.z());
      }
      const std::vector<Vec2> outline = convexHull(std::move(xy));
      const Vec3 o = camera_in_body.translation();
      if (outline.size() < 3 || !(o.z() > top)) continue;
      for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
          const Vec3 d = camera_in_body.linear() * lens.unproject(x + 0.5, y + 0.5);
          if (!(d.z() < 0)) continue;
          const double t = (top - o.z()) / d.z();
          const Vec2 hit(o.x() + t * d.x(), o.y() + t * d.y());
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
        if (off_axis > max_field_angle + std::asin(r / dist)) return;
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
  void rowCrossings(const std::vector<Vec2>& hull, int y0, int y1) {
    const auto rows = static_cast<std::size_t>(y1 - y0 + 1);
    row_left.assign(rows, std::numeric_limits<double>::infinity());
    row_right.assign(rows, -std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < hull.size(); ++k) {
      const Vec2& a = hull[k];
      const Vec2& b = hull[(k + 1) % hull.size()];
      // A row or so either side of the span; the exact test below decides.
      const int r0 = std::max(y0, static_cast<int>(std::floor(std::min(a.y(), b.y()) - 0.5)));
      const int r1 = std::min(y1, static_cast<int>(std::ceil(std::max(a.y(), b.y()) - 0.5)));
      for (int y = r0; y <= r1; ++y) {
        const double yc = y + 0.5;
        if ((a.y() <= yc && yc < b.y()) || (b.y() <= yc && yc < a.y())) {
          const double x = a.x() + (yc - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
          const auto i = static_cast<std::size_t>(y - y0);
          row_left[i] = std::min(row_left[i], x);
          row_right[i] = std::max(row_right[i], x);
        }
      }
    }
  }

  // The 2-D hull of the object's support points projected into the image (px).
  std::vector<Vec2> projectedHull(const Object& obj, const Iso3& cam_inv) const {
    const Outline& o = *obj.outline;
    std::vector<Vec2> pts;
    pts.reserve(o.points.size());
    const Iso3 to_cam = cam_inv * obj.pose;
    for (const Vec3& p : o.points) {
      if (const auto px = lens.projectUnclipped(to_cam * p)) pts.emplace_back(px->x, px->y);
    }
    return convexHull(std::move(pts));
  }

  // Columns [a, b] of row y, none of them own, take obj's label and signature.
  void fillRun(Object& obj, std::uint8_t sig, int y, int a, int b) {
    if (a > b) return;
    std::fill(labels.begin() + static_cast<std::ptrdiff_t>(at(a, y)),
              labels.begin() + static_cast<std::ptrdiff_t>(at(b, y)) + 1, obj.label);
    std::fill(hits.sig.begin() + static_cast<std::ptrdiff_t>(at(a, y)),
              hits.sig.begin() + static_cast<std::ptrdiff_t>(at(b, y)) + 1, sig);
    obj.box.add(a, y);
    obj.box.add(b, y);
    widenSpan(y, a, b);
  }

  // Columns [x0, x1] of row y take obj, except where the robot sees its own body.
  void fillRowAroundOwnBody(Object& obj, std::uint8_t sig, int y, int x0, int x1) {
    const OwnSpan& os = own_spans[static_cast<std::size_t>(y)];
    if (os.single) {  // the row's own pixels are the columns [os.left, os.right] (maybe none)
      fillRun(obj, sig, y, x0, std::min(x1, os.left - 1));
      fillRun(obj, sig, y, std::max(x0, os.right + 1), x1);
      return;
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

  // Step 2: fills the hull of the projected support points (pixel centres inside); the own
  // body's pixels stay free.
  void draw(Object& obj, const Iso3& cam_inv) {
    const auto sig = static_cast<std::uint8_t>(obj.kind == Kind::Puck ? def.puck_signature
                                                                      : def.robot_signature);
    const std::vector<Vec2> hull = projectedHull(obj, cam_inv);
    if (hull.size() < 3) return;
    double ymin = hull[0].y(), ymax = hull[0].y();
    for (const Vec2& p : hull) {
      ymin = std::min(ymin, p.y());
      ymax = std::max(ymax, p.y());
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
      if (x0 <= x1) fillRowAroundOwnBody(obj, sig, y, x0, x1);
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
    // The first of the object's pixels in raster order at the least distance from the centre.
    // Distances are exact here (sums of squares of small half-integers), so each row's candidate
    // is its pixel nearest mx (the left one of a tie, as a raster scan keeps it), and a row whose
    // vertical distance alone reaches the best so far cannot improve on it.
    const double mx = 0.5 * (c.xa + c.xb), my = 0.5 * (c.ya + c.yb);
    double best = std::numeric_limits<double>::infinity();
    for (int y = c.ya; y < c.yb; ++y) {
      if (!((y + 0.5 - my) * (y + 0.5 - my) < best)) continue;
      const int x = nearestColumnWith(labels.data() + at(0, y), c.xa, c.xb, obj.label);
      if (x < 0) continue;
      const double d2 = (x + 0.5 - mx) * (x + 0.5 - mx) + (y + 0.5 - my) * (y + 0.5 - my);
      if (d2 < best) {
        best = d2;
        c.sx = x;
        c.sy = y;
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
        (is_marker ? collarEntry(bo, bd, o.lo, o.hi) : rayBoxEntry(bo, bd, o.lo, o.hi, kNoLimit))
            .value_or((obj.pose * o.centre() - from).norm());
    // The marker's own robot's parts above it: exact ray-triangle tests in the body frame.
    if (is_marker) {
      for (const Cap& cap : caps) {
        if (!rayMeetsBox(bo, bd, cap.lo, cap.hi, entry)) continue;
        for (const auto& tri : cap.triangles) {
          const auto t = rayTriangleHit(bo, bd, tri);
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

  // resolveOcclusion's per-object scratch, kept so that it is allocated once, not per object.
  std::vector<std::optional<Cell>> cells;
  std::vector<int> verdicts;  // per cell: -1 = not cast, 0 = in sight, 1 = hidden

  // Step 4 on a grid of up to kRayGrid x kRayGrid cells. The four corner cells and the centre
  // one are probed first; when they agree the whole footprint takes their verdict (an object
  // wholly in sight or wholly hidden, the common cases), else every cell casts its own ray.
  // Only the probed cells are measured out (a scan of their pixels) until the probes disagree.
  void resolveOcclusion(const Object& obj, const std::vector<int>& occluders, const Iso3& cam) {
    const int nx = std::min(kRayGrid, obj.box.x1 - obj.box.x0 + 1);
    const int ny = std::min(kRayGrid, obj.box.y1 - obj.box.y0 + 1);
    const std::size_t count = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    cells.assign(count, std::nullopt);
    const auto cell = [&](std::size_t k) -> const Cell& {
      if (!cells[k]) {
        const int i = static_cast<int>(k);
        cells[k] = cellOf(obj, i % nx, i / nx, nx, ny);
      }
      return *cells[k];
    };
    verdicts.assign(count, -1);
    const auto cast = [&](std::size_t k) {
      if (verdicts[k] < 0 && cell(k).sx >= 0) verdicts[k] = blocked(occluders, obj, cell(k), cam);
      return verdicts[k];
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

}  // namespace zt::sensors
