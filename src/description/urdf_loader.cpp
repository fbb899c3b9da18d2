// URDF (urdfdom) -> BodyDescription: fixed-joint merge, shapes, visuals, frames, combined inertia
// and the per-role checks listed in urdf_loader.hpp.
#include "description/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <utility>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "description/detail/file_cache.hpp"
#include "description/detail/key_table.hpp"
#include "description/detail/primitives.hpp"
#include "description/detail/screen.hpp"

namespace zt::desc {
namespace {

namespace fs = std::filesystem;

Iso3 toIso(const urdf::Pose& p) {
  Iso3 t = Iso3::Identity();
  t.translate(Vec3(p.position.x, p.position.y, p.position.z));
  t.rotate(Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized());
  return t;
}

std::string num(double v) {
  return detail::formatNumber(v);
}

// urdfdom reports through console_bridge; collect its messages for the error instead of stderr.
// console_bridge's handler is process-wide, so parses are serialised.
class Capture final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(detail::oneLine(text));
  }
  std::vector<std::string> messages;
};

// The file is read here, not by urdf::parseURDFFile: that logs a missing file with its path as
// console_bridge's printf format, so a path holding `%s` read stray memory (a fuzzer finding).
urdf::ModelInterfaceSharedPtr parseUrdf(const fs::path& path) {
  const std::optional<std::string> xml = detail::fileBytes(path);
  if (!xml) throw InputError(path.string(), "urdf", "a readable URDF file");
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  Capture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(*xml);
  } catch (const std::exception& e) {
    thrown = detail::oneLine(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string why = thrown;
    for (const std::string& m : capture.messages) why += (why.empty() ? "" : "; ") + m;
    if (why.empty()) why = "no model";
    throw InputError(path.string(), "urdf", "a well-formed URDF (urdfdom: " + why + ")");
  }
  return model;
}

class Builder {
 public:
  Builder(const fs::path& urdf_path, BodyRole role)
      : path_(urdf_path), file_(urdf_path.string()), role_(role) {}

  BodyDescription build() {
    const urdf::ModelInterfaceSharedPtr model = parseUrdf(path_);
    model_ = model.get();
    body_.source_file = file_;
    body_.name = model->getName();
    const urdf::LinkConstSharedPtr root = model->getRoot();
    if (!root) throw InputError(file_, "urdf", "a well-formed URDF (urdfdom: no root link)");
    visit(*root, Iso3::Identity());
    combineInertia();
    checkRole(root->name);
    return std::move(body_);
  }

 private:
  struct Part {
    double mass;
    Vec3 com;                 // root frame
    Eigen::Matrix3d inertia;  // about its own COM, root axes
  };

  void visit(const urdf::Link& link, const Iso3& pose) {
    body_.frames.push_back(Frame{link.name, pose});
    if (link.inertial) addInertial(link, pose);
    for (const urdf::CollisionSharedPtr& c : link.collision_array) {
      if (c && c->geometry) addCollision(link.name, *c, pose);
    }
    for (const urdf::VisualSharedPtr& v : link.visual_array) {
      if (v && v->geometry) addVisual(link.name, *v, pose);
    }
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      if (joint->type != urdf::Joint::FIXED) {
        throw InputError(file_, "joint " + joint->name,
                         "type fixed (links are merged into one rigid body)");
      }
      const urdf::LinkConstSharedPtr child = model_->getLink(joint->child_link_name);
      if (!child) {
        throw InputError(file_, "joint " + joint->name,
                         "a child link that exists (" + joint->child_link_name + ")");
      }
      visit(*child, pose * toIso(joint->parent_to_joint_origin_transform));
    }
  }

  void addInertial(const urdf::Link& link, const Iso3& link_pose) {
    const urdf::Inertial& in = *link.inertial;
    if (!std::isfinite(in.mass) || in.mass < 0.0) {
      throw InputError(file_, "link " + link.name + " inertial",
                       "a mass >= 0 kg, got " + num(in.mass));
    }
    const Iso3 frame = link_pose * toIso(in.origin);
    Eigen::Matrix3d local;
    local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!local.allFinite()) {
      throw InputError(file_, "link " + link.name + " inertial", "finite inertia values ixx..izz");
    }
    const Eigen::Matrix3d r = frame.linear();
    parts_.push_back(Part{in.mass, frame.translation(), r * local * r.transpose()});
  }

  void combineInertia() {
    double mass = 0.0;
    Vec3 weighted = Vec3::Zero();
    for (const Part& p : parts_) {
      mass += p.mass;
      weighted += p.mass * p.com;
    }
    body_.mass = mass;
    if (mass <= 0.0) return;  // static body: no centre of mass, no inertia
    body_.com = weighted / mass;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const Part& p : parts_) {
      const Vec3 d = p.com - body_.com;  // parallel-axis theorem
      inertia +=
          p.inertia + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    body_.inertia = inertia;
  }

  fs::path resolveMesh(const std::string& ref, const std::string& field) const {
    static constexpr std::string_view kPackage = "package://";
    static constexpr std::string_view kFile = "file://";
    if (ref.starts_with(kPackage)) {
      const std::string rest = ref.substr(kPackage.size());
      const auto slash = rest.find('/');
      if (slash == std::string::npos || slash + 1 == rest.size()) {
        throw InputError(file_, field, "a mesh path package://<package>/<path>, got " + ref);
      }
      return sourceRoot() / rest.substr(slash + 1);  // the project is the only package
    }
    if (ref.starts_with(kFile)) return fs::path(ref.substr(kFile.size()));
    return resolvePath(ref, path_);
  }

  const Mesh& mesh(const urdf::Mesh& m, const std::string& field, std::string* resolved) {
    const fs::path p = resolveMesh(m.filename, field);
    const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
    *resolved = p.string();
    const auto key =
        std::make_pair(*resolved, std::array<double, 3>{scale.x(), scale.y(), scale.z()});
    auto it = meshes_.find(key);
    if (it != meshes_.end()) return it->second;
    try {
      return meshes_.emplace(key, loadMesh(p, scale)).first->second;
    } catch (const InputError& e) {
      throw InputError(e.file(), field, e.expected());
    }
  }

  void positive(double v, const std::string& field, const std::string& what) const {
    if (!(std::isfinite(v) && v > 0.0))
      throw InputError(file_, field, what + " > 0 m, got " + num(v));
  }

  void addCollision(const std::string& link, const urdf::Collision& c, const Iso3& link_pose) {
    CollisionShape s;
    s.link = link;
    s.pose = link_pose * toIso(c.origin);
    const std::string field = "link " + link + " collision";
    const urdf::Geometry& g = *c.geometry;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.kind = ShapeKind::Box;
        s.box_size = Vec3(b.dim.x, b.dim.y, b.dim.z);
        for (int i = 0; i < 3; ++i) positive(s.box_size[i], field, "box sizes");
        break;
      }
      case urdf::Geometry::SPHERE: {
        s.kind = ShapeKind::Sphere;
        s.radius = static_cast<const urdf::Sphere&>(g).radius;
        positive(s.radius, field, "a sphere radius");
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(g);
        s.kind = ShapeKind::Cylinder;
        s.radius = cy.radius;
        s.length = cy.length;
        positive(s.radius, field, "a cylinder radius");
        positive(s.length, field, "a cylinder length");
        break;
      }
      case urdf::Geometry::MESH: {
        s.kind = ShapeKind::ConvexHull;
        std::string resolved;
        const Mesh& m = mesh(static_cast<const urdf::Mesh&>(g), field + " mesh", &resolved);
        s.hull_points = hullPoints(m);
        break;
      }
    }
    body_.shapes.push_back(std::move(s));
  }

  static std::vector<Vec3> hullPoints(const Mesh& m) {
    // Distinct vertex positions (vertices split for normals or uv repeat a point), in sorted order.
    std::vector<std::array<float, 3>> points;
    for (std::size_t i = 0; i + 2 < m.positions.size(); i += 3) {
      points.push_back({m.positions[i], m.positions[i + 1], m.positions[i + 2]});
    }
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    std::vector<Vec3> out;
    out.reserve(points.size());
    for (const auto& p : points) out.emplace_back(p[0], p[1], p[2]);
    return out;
  }

  void addVisual(const std::string& link, const urdf::Visual& v, const Iso3& link_pose) {
    Visual out;
    out.link = link;
    out.pose = link_pose * toIso(v.origin);
    const std::string field = "link " + link + " visual";
    const urdf::Geometry& g = *v.geometry;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        const Vec3 size(b.dim.x, b.dim.y, b.dim.z);
        for (int i = 0; i < 3; ++i) positive(size[i], field, "box sizes");
        out.mesh = detail::boxMesh(size);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const double r = static_cast<const urdf::Sphere&>(g).radius;
        positive(r, field, "a sphere radius");
        out.mesh = detail::sphereMesh(r);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(g);
        positive(cy.radius, field, "a cylinder radius");
        positive(cy.length, field, "a cylinder length");
        out.mesh = detail::cylinderMesh(cy.radius, cy.length);
        break;
      }
      case urdf::Geometry::MESH:
        out.mesh = mesh(static_cast<const urdf::Mesh&>(g), field + " mesh", &out.mesh_file);
        break;
    }
    if (v.material) {
      out.material = v.material->name;
      out.rgba = {v.material->color.r, v.material->color.g, v.material->color.b,
                  v.material->color.a};
    } else {
      out.material = v.material_name;
    }
    body_.visuals.push_back(std::move(out));
  }

  void requireLink(const std::string& name, const std::string& what) const {
    if (body_.findFrame(name) == nullptr) {
      throw InputError(file_, "link " + name, "a link named " + name + " (" + what + ")");
    }
  }

  int countShapes(const std::string& link, ShapeKind kind) const {
    int n = 0;
    for (const CollisionShape& s : body_.shapes) n += (s.link == link && s.kind == kind) ? 1 : 0;
    return n;
  }

  void checkRole(const std::string& root) const {
    switch (role_) {
      case BodyRole::Robot: {
        for (const char* track : {"left_track", "right_track"}) {
          const std::string side = std::string(track).substr(0, std::string(track).find('_'));
          requireLink(track, side + " track, the belt's contact spheres");
          const int spheres = countShapes(track, ShapeKind::Sphere);
          if (spheres < 2) {
            throw InputError(file_, std::string("link ") + track,
                             "at least 2 sphere collisions (the belt's contact points), got " +
                                 std::to_string(spheres));
          }
        }
        requireLink("skirt", "the foam skirt that pushes pucks");
        requireLink("pixy", "Pixy camera body");
        requireLink("pixy_optical", "Pixy camera optical frame");
        requireLink("marker", "colour marker other robots' Pixy cameras see");
        requireLink("proximity_front", "front proximity sensor frame");
        for (int i = 1; i <= 5; ++i)
          requireLink("line_sensor_dn" + std::to_string(i), "front line sensor frame");
        if (!(body_.mass > 0.0)) {
          throw InputError(
              file_, "link " + root,
              "a total <inertial> mass > 0 kg (a robot is a dynamic body), got " + num(body_.mass));
        }
        break;
      }
      case BodyRole::Puck:
        if (!(body_.mass > 0.0)) {
          throw InputError(
              file_, "link " + root,
              "a total <inertial> mass > 0 kg (a puck is a dynamic body), got " + num(body_.mass));
        }
        if (body_.shapes.empty()) {
          throw InputError(file_, "link " + root,
                           "at least one <collision> (a puck must be pushable)");
        }
        break;
      case BodyRole::Arena: {
        if (body_.mass != 0.0) {
          throw InputError(
              file_, "link " + root,
              "a total <inertial> mass of 0 kg (the arena is static), got " + num(body_.mass));
        }
        requireLink("screen", "the TV's active screen area");
        const detail::ScreenArea area = detail::screenArea(body_);
        if (!area.ok) throw InputError(file_, "link screen", area.problem);
        break;
      }
    }
  }

  fs::path path_;
  std::string file_;
  BodyRole role_;
  const urdf::ModelInterface* model_ = nullptr;
  BodyDescription body_;
  std::vector<Part> parts_;
  std::map<std::pair<std::string, std::array<double, 3>>, Mesh> meshes_;
};

}  // namespace

BodyDescription loadBody(const std::filesystem::path& urdf_path, BodyRole role) {
  return Builder(urdf_path, role).build();
}

namespace detail {

ScreenArea screenArea(const BodyDescription& arena) {
  ScreenArea area;
  const CollisionShape* box = nullptr;
  int count = 0;
  for (const CollisionShape& s : arena.shapes) {
    if (s.link != "screen") continue;
    ++count;
    box = &s;
  }
  if (count != 1 || box->kind != ShapeKind::Box) {
    area.problem = "exactly one box collision (the TV's active area), got " +
                   std::to_string(count) + (count == 1 ? " non-box collision" : " collisions");
    return area;
  }
  const Eigen::Matrix3d r = box->pose.linear();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double a = std::abs(r(i, j));
      if (std::abs(a) > 1e-9 && std::abs(a - 1.0) > 1e-9) {
        area.problem = "a screen box aligned with the root frame's axes";
        return area;
      }
    }
  }
  const Vec3 half = (r.cwiseAbs() * box->box_size) / 2.0;  // axis aligned: extents permute
  const Vec3 lo = box->pose.translation() - half;
  const Vec3 hi = box->pose.translation() + half;
  if (std::abs(hi.z()) > kScreenTolerance || std::abs(lo.x()) > kScreenTolerance ||
      std::abs(lo.y()) > kScreenTolerance) {
    area.problem =
        "one box collision with its top face at z = 0 and its footprint [0, W] x [0, H] in the "
        "root frame, got x [" +
        formatNumber(lo.x()) + ", " + formatNumber(hi.x()) + "], y [" + formatNumber(lo.y()) +
        ", " + formatNumber(hi.y()) + "], top z = " + formatNumber(hi.z());
    return area;
  }
  area.ok = true;
  area.width = hi.x();
  area.height = hi.y();
  return area;
}

}  // namespace detail
}  // namespace zt::desc
