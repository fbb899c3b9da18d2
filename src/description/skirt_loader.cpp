// SKIRT.yaml -> SkirtDef, and the skirt put on a robot (in memory, or as URDF text).
#include "description/skirt_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "description/detail/key_table.hpp"
#include "description/detail/yaml_file.hpp"

namespace zt::desc {
namespace {

namespace fs = std::filesystem;
using skirt::SkirtDef;

struct SkirtKey {
  SkirtKeyInfo info;
  std::function<void(const YAML::Node&, SkirtDef&, const std::string& file)> apply;
};

using detail::plainScalar;
using detail::shown;

double number(const YAML::Node& n, const std::string& file, const std::string& key) {
  double v = 0.0;
  if (plainScalar(n)) {
    const std::string& s = n.Scalar();
    const char* b = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
    const auto r = std::from_chars(b, s.data() + s.size(), v);
    if (b != s.data() + s.size() && r.ec == std::errc() && r.ptr == s.data() + s.size() &&
        std::isfinite(v))
      return v;
  }
  throw InputError(file, key, "a number, got " + shown(n));
}

SkirtKey numberKey(std::string key, std::string unit, std::string meaning,
                   double SkirtDef::*field) {
  const std::string k = key;
  return {{std::move(key), std::move(unit), std::move(meaning)},
          [k, field](const YAML::Node& n, SkirtDef& d, const std::string& file) {
            d.*field = number(n, file, k);
          }};
}

bool validName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

const std::vector<SkirtKey>& keyTable() {
  static const std::vector<SkirtKey> table = [] {
    std::vector<SkirtKey> t;
    t.push_back(
        {{"name", "-",
          "Skirt name, [A-Za-z0-9_-]; names zumo32u4_<name>.urdf; default: the file's stem"},
         [](const YAML::Node& n, SkirtDef& d, const std::string& file) {
           if (!plainScalar(n) || !validName(n.Scalar()))
             throw InputError(file, "name", "a name of letters, digits, _ and -, got " + shown(n));
           d.name = n.Scalar();
         }});
    t.push_back(
        {{"style", "-",
          "Front shape: tangent (pointed wedge, sides tangent to the circle), blunt (its apex cut "
          "by a flat), wide (wedge given by its apex half-angle), asymmetric (apex off the centre "
          "line), plough (straight blade), none (the circle alone)"},
         [](const YAML::Node& n, SkirtDef& d, const std::string& file) {
           const auto& names = skirt::styleNames();
           const auto it =
               plainScalar(n) ? std::find(names.begin(), names.end(), n.Scalar()) : names.end();
           if (it == names.end()) {
             std::string all;
             for (const std::string& s : names) all += (all.empty() ? "" : ", ") + s;
             throw InputError(file, "style", "one of " + all + ", got " + shown(n));
           }
           d.style = static_cast<skirt::WedgeStyle>(it - names.begin());
         }});
    t.push_back(
        numberKey("radius", "m", "Circle radius around the robot centre", &SkirtDef::radius));
    t.push_back(numberKey("apex_distance", "m",
                          "tangent, blunt, asymmetric: apex ahead of the centre",
                          &SkirtDef::apex_distance));
    t.push_back(numberKey("apex_offset", "m",
                          "asymmetric: apex to the left (+) or right (-) of the centre line",
                          &SkirtDef::apex_offset));
    t.push_back(numberKey("apex_half_angle", "rad",
                          "wide: half the wedge's apex angle (apex at radius / sin)",
                          &SkirtDef::apex_half_angle));
    t.push_back(numberKey("nose_width", "m", "blunt: width of the flat that cuts the apex",
                          &SkirtDef::nose_width));
    t.push_back(numberKey("blade_width", "m", "plough: blade length across the front",
                          &SkirtDef::blade_width));
    t.push_back(numberKey("blade_distance", "m", "plough: blade ahead of the centre",
                          &SkirtDef::blade_distance));
    t.push_back(numberKey("height", "m", "Band height", &SkirtDef::height));
    t.push_back(
        numberKey("clearance", "m",
                  "Band bottom above the floor (below the puck height, or pucks slip under)",
                  &SkirtDef::clearance));
    t.push_back(numberKey("thickness", "m", "Foam board thickness", &SkirtDef::thickness));
    t.push_back(
        numberKey("friction", "-",
                  "Friction of the skirt (and robot shell) on pucks, tracks and other skirts; "
                  "replaces physics.skirt_friction and physics.skirt_skirt_friction in a world "
                  "that names this skirt",
                  &SkirtDef::friction));
    t.push_back(numberKey("plate_bottom", "m", "Acrylic plate underside above the floor (visual)",
                          &SkirtDef::plate_bottom));
    t.push_back(numberKey("plate_thickness", "m", "Acrylic plate thickness (visual)",
                          &SkirtDef::plate_thickness));
    t.push_back({{"arc_segments", "-", "Segments on the circular arc of the outline and meshes"},
                 [](const YAML::Node& n, SkirtDef& d, const std::string& file) {
                   const double v = number(n, file, "arc_segments");
                   if (v != std::floor(v) || std::abs(v) > 1e6)
                     throw InputError(file, "arc_segments", "an integer, got " + shown(n));
                   d.arc_segments = static_cast<int>(v);
                 }});
    return t;
  }();
  return table;
}

Mesh toMesh(const skirt::TriMesh& t) {
  Mesh m;
  for (const auto& tri : t.triangles) {
    for (const skirt::TriMesh::Corner& c : tri) {
      const Vec3& p = t.positions[static_cast<std::size_t>(c.position)];
      const Vec3& n = t.normals[static_cast<std::size_t>(c.normal)];
      m.indices.push_back(static_cast<std::uint32_t>(m.positions.size() / 3));
      for (int k = 0; k < 3; ++k) {
        m.positions.push_back(static_cast<float>(p[k]));
        m.normals.push_back(static_cast<float>(n[k]));
      }
    }
  }
  return m;
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// filename="REF" attributes outside the skirt link, made independent of the URDF's folder.
std::string portableMeshPaths(const std::string& text, const fs::path& stock_urdf) {
  static const std::string kAttr = "filename=\"";
  std::string out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t at = text.find(kAttr, pos);
    if (at == std::string::npos) break;
    const std::size_t start = at + kAttr.size();
    const std::size_t end = text.find('"', start);
    if (end == std::string::npos) break;
    std::string ref = text.substr(start, end - start);
    if (!ref.starts_with("package://") && !fs::path(ref).is_absolute()) {
      const fs::path resolved = fs::weakly_canonical(fs::absolute(resolvePath(ref, stock_urdf)));
      const fs::path root = fs::weakly_canonical(sourceRoot());
      const fs::path rel = resolved.lexically_relative(root);
      ref = !rel.empty() && *rel.begin() != ".." ? "package://zumotwin/" + rel.generic_string()
                                                 : resolved.string();
    }
    out += text.substr(pos, start - pos) + ref;
    pos = end;
  }
  return out + text.substr(pos);
}

std::string skirtLinkText(const skirt::SkirtGeometry& g, const SkirtFiles& files,
                          const std::string& inertial, const std::string& skirt_file) {
  const SkirtDef& d = g.def;
  std::ostringstream s;
  s << "<link name=\"skirt\">\n"
    << "    <!-- Skirt '" << d.name << "' (style " << skirt::styleName(d.style)
    << ") generated by `zumotwin skirt " << skirt_file << "`: radius " << num(d.radius)
    << " m, band z " << num(g.bottom()) << "-" << num(g.top()) << " m, " << num(d.thickness)
    << " m thick. Collision: a cylinder of the radius plus convex prisms -->\n"
    << "    <!-- for the front shape (their union is the outline). Inertial: the stock URDF's. "
       "-->\n"
    << "    <visual>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n"
    << "      <geometry><mesh filename=\"" << files.band << "\"/></geometry>\n"
    << "      <material name=\"skirt_foam\"><color rgba=\"0.95 0.95 0.92 1\"/></material>\n    "
       "</visual>\n"
    << "    <visual>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n"
    << "      <geometry><mesh filename=\"" << files.plate << "\"/></geometry>\n"
    << "      <material name=\"acrylic_clear\"><color rgba=\"0.75 0.8 0.85 0.3\"/></material>\n    "
       "</visual>\n"
    << "    <collision name=\"skirt_circle\">\n      <origin xyz=\"0 0 "
    << num(0.5 * (g.bottom() + g.top()))
    << "\" rpy=\"0 0 0\"/>\n      <geometry><cylinder radius=\"" << num(d.radius) << "\" length=\""
    << num(d.height) << "\"/></geometry>\n    </collision>\n";
  for (std::size_t k = 0; k < files.pieces.size(); ++k) {
    s << "    <collision name=\"skirt_piece_" << k
      << "\">\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n"
      << "      <geometry><mesh filename=\"" << files.pieces[k]
      << "\"/></geometry>\n    </collision>\n";
  }
  s << "    " << inertial << "\n  </link>";
  return s.str();
}

}  // namespace

const std::vector<SkirtKeyInfo>& skirtKeys() {
  static const std::vector<SkirtKeyInfo> keys = [] {
    std::vector<SkirtKeyInfo> out;
    for (const SkirtKey& k : keyTable()) out.push_back(k.info);
    return out;
  }();
  return keys;
}

skirt::SkirtDef loadSkirtFile(const fs::path& file) {
  const std::string name = file.string();
  const YAML::Node root = detail::readYamlFile(file, "SKIRT.yaml file");
  if (!root.IsNull() && !root.IsMap())
    throw InputError(name, "file", "a YAML map of skirt keys (see skirt_loader.hpp)");
  SkirtDef d;
  d.name = file.stem().string();
  if (!validName(d.name)) d.name = "skirt";
  std::set<std::string> seen;
  for (auto it = root.begin(); root.IsMap() && it != root.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
    const auto spec = std::find_if(keyTable().begin(), keyTable().end(),
                                   [&](const SkirtKey& k) { return k.info.key == key; });
    if (spec == keyTable().end()) {
      std::string all;
      for (const SkirtKey& k : keyTable()) all += (all.empty() ? "" : ", ") + k.info.key;
      throw InputError(name, key.empty() ? "file" : key, "a skirt key (" + all + ")");
    }
    if (!seen.insert(key).second) throw InputError(name, key, "a key given once, got it twice");
    spec->apply(it->second, d, name);
  }
  const std::vector<skirt::Problem> bad = skirt::problems(d);
  if (!bad.empty()) throw InputError(name, bad.front().field, bad.front().expected);
  return d;
}

BodyDescription withSkirt(const BodyDescription& robot, const skirt::SkirtGeometry& g) {
  BodyDescription out = robot;
  const Frame* frame = robot.findFrame("skirt");
  const Iso3 link = frame ? frame->pose : Iso3::Identity();
  std::erase_if(out.shapes, [](const CollisionShape& s) { return s.link == "skirt"; });
  std::erase_if(out.visuals, [](const Visual& v) { return v.link == "skirt"; });

  CollisionShape circle;
  circle.link = "skirt";
  circle.kind = ShapeKind::Cylinder;
  circle.radius = g.def.radius;
  circle.length = g.def.height;
  circle.pose = link * Eigen::Translation3d(0.0, 0.0, 0.5 * (g.bottom() + g.top()));
  out.shapes.push_back(circle);
  for (const skirt::Prism& p : g.pieces) {
    CollisionShape piece;
    piece.link = "skirt";
    piece.kind = ShapeKind::ConvexHull;
    piece.hull_points = p.points();
    piece.pose = link;
    out.shapes.push_back(std::move(piece));
  }

  Visual band;
  band.link = "skirt";
  band.mesh = toMesh(skirt::bandMesh(g));
  band.rgba = {0.95f, 0.95f, 0.92f, 1.0f};  // white foam board, as models/generate.py
  band.material = "skirt_foam";
  band.pose = link;
  Visual plate = band;
  plate.mesh = toMesh(skirt::plateMesh(g));
  plate.rgba = {0.75f, 0.80f, 0.85f, 0.30f};  // clear acrylic, as models/generate.py
  plate.material = "acrylic_clear";
  out.visuals.push_back(std::move(band));
  out.visuals.push_back(std::move(plate));
  return out;
}

double collisionTop(const BodyDescription& body) {
  double top = 0.0;
  for (const CollisionShape& s : body.shapes) {
    const double z = s.pose.translation().z();
    switch (s.kind) {
      case ShapeKind::Box:
        top = std::max(top, z + 0.5 * std::abs(s.box_size.z()));  // upright boxes (pucks, walls)
        break;
      case ShapeKind::Sphere:
        top = std::max(top, z + s.radius);
        break;
      case ShapeKind::Cylinder:
        top = std::max(top, z + 0.5 * s.length);
        break;
      case ShapeKind::ConvexHull:
        for (const Vec3& p : s.hull_points) top = std::max(top, (s.pose * p).z());
        break;
    }
  }
  return top;
}

std::string skirtUrdfText(const fs::path& stock_urdf, const skirt::SkirtGeometry& g,
                          const SkirtFiles& files, const std::string& skirt_file) {
  std::ifstream in(stock_urdf);
  if (!in) throw InputError(stock_urdf.string(), "file", "a readable URDF file");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const std::size_t begin = text.find("<link name=\"skirt\"");
  const std::size_t end = begin == std::string::npos ? begin : text.find("</link>", begin);
  if (end == std::string::npos) {
    throw InputError(stock_urdf.string(), "link skirt",
                     "a <link name=\"skirt\"> ... </link> block to replace");
  }
  const std::string old_link = text.substr(begin, end - begin);
  const std::size_t ib = old_link.find("<inertial>");
  const std::size_t ie = old_link.find("</inertial>");
  const std::string inertial =
      ib != std::string::npos && ie != std::string::npos ? old_link.substr(ib, ie + 11 - ib) : "";
  return portableMeshPaths(text.substr(0, begin), stock_urdf) +
         skirtLinkText(g, files, inertial, skirt_file) +
         portableMeshPaths(text.substr(end + 7), stock_urdf);
}

}  // namespace zt::desc
