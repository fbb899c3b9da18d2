// SHAPE.yaml -> ShapeDescription (shape_loader.hpp). Every value is checked once here, so the field
// generator (src/tools/field.hpp) only ever sees well-formed primitives.
#include "description/shape_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <set>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "description/detail/key_table.hpp"
#include "description/detail/screen.hpp"
#include "description/detail/yaml_file.hpp"
#include "description/urdf_loader.hpp"

namespace zt::desc {
namespace {

const char* const kDefaultTv = "urdf/lg_75uk6190.urdf";

class ShapeReader {
 public:
  explicit ShapeReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& key, const std::string& expected) const {
    throw InputError(file_, key, expected);
  }

  double number(const YAML::Node& n, const std::string& key, const std::string& expected) const {
    if (n.IsDefined() && n.IsScalar() && n.Tag() != "!") {
      try {
        const double v = n.as<double>();
        if (std::isfinite(v)) return v;
      } catch (const YAML::Exception&) {
      }
    }
    fail(key, expected + ", got " + shown(n));
  }

  ShapePoint point(const YAML::Node& n, const std::string& key) const {
    if (!n.IsDefined() || !n.IsSequence() || n.size() != 2) {
      fail(key, "a point [x, y] in m, got " + shown(n));
    }
    return ShapePoint{number(n[0], key, "a point [x, y] in m (numbers)"),
                      number(n[1], key, "a point [x, y] in m (numbers)")};
  }

  std::vector<ShapePoint> points(const YAML::Node& n, const std::string& key,
                                 std::size_t minimum) const {
    const std::string want =
        "a list of at least " + std::to_string(minimum) + " points [x, y] in m";
    // IsDefined() first: IsSequence() of a key the map lacks throws yaml-cpp's InvalidNode.
    if (!n.IsDefined() || !n.IsSequence() || n.size() < minimum) {
      fail(key,
           want + ", got " +
               (n.IsDefined() && n.IsSequence() ? std::to_string(n.size()) + " points" : shown(n)));
    }
    std::vector<ShapePoint> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back(point(n[i], key + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key, "a number > 0 (m)");
    if (!(v > 0.0)) fail(key, "a number > 0 (m), got " + shown(n));
    return v;
  }

  static std::string shown(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "nothing";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a map";
    return n.Scalar();
  }

 private:
  std::string file_;
};

// Keys each primitive type takes (besides `type`), to reject typos such as `widht`.
const std::set<std::string>& keysOf(ShapeType t) {
  static const std::set<std::string> segment{"from", "to", "width"};
  static const std::set<std::string> polyline{"points", "width"};
  static const std::set<std::string> polygon{"points"};
  static const std::set<std::string> circle{"center", "radius", "width"};
  switch (t) {
    case ShapeType::Segment:
      return segment;
    case ShapeType::Polyline:
      return polyline;
    case ShapeType::Polygon:
      return polygon;
    case ShapeType::Circle:
      return circle;
  }
  return segment;
}

std::optional<ShapeType> typeNamed(const std::string& name) {
  if (name == "segment") return ShapeType::Segment;
  if (name == "polyline") return ShapeType::Polyline;
  if (name == "polygon") return ShapeType::Polygon;
  if (name == "circle") return ShapeType::Circle;
  return std::nullopt;
}

ShapePrimitive readPrimitive(const YAML::Node& n, const std::string& key, const ShapeReader& r) {
  if (!n.IsMap())
    r.fail(key, "a map {type: segment|polyline|polygon|circle, ...}, got " + ShapeReader::shown(n));
  const YAML::Node type_node = n["type"];
  const std::optional<ShapeType> type =
      type_node.IsDefined() && type_node.IsScalar() ? typeNamed(type_node.Scalar()) : std::nullopt;
  if (!type) {
    r.fail(key + ".type",
           "one of segment, polyline, polygon, circle, got " + ShapeReader::shown(type_node));
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = detail::mapKey(it->first, r.file(), key);
    if (k != "type" && keysOf(*type).count(k) == 0) {
      std::string known;
      for (const std::string& s : keysOf(*type)) known += (known.empty() ? "" : ", ") + s;
      r.fail(key + "." + k, "a key of a " + type_node.Scalar() + " (" + known + ")");
    }
  }
  ShapePrimitive p;
  p.type = *type;
  switch (*type) {
    case ShapeType::Segment:
      p.points = {r.point(n["from"], key + ".from"), r.point(n["to"], key + ".to")};
      p.width = r.positive(n["width"], key + ".width");
      break;
    case ShapeType::Polyline:
      p.points = r.points(n["points"], key + ".points", 2);
      p.width = r.positive(n["width"], key + ".width");
      break;
    case ShapeType::Polygon:
      p.points = r.points(n["points"], key + ".points", 3);
      break;
    case ShapeType::Circle:
      p.points = {r.point(n["center"], key + ".center")};
      p.radius = r.positive(n["radius"], key + ".radius");
      p.width = r.positive(n["width"], key + ".width");
      break;
  }
  return p;
}

void readArenaSize(const YAML::Node& root, const std::filesystem::path& file, const ShapeReader& r,
                   ShapeDescription& s) {
  if (root["size"]) {
    const YAML::Node n = root["size"];
    if (!n.IsSequence() || n.size() != 2)
      r.fail("size", "[width, height] in m, got " + ShapeReader::shown(n));
    s.arena_width = r.positive(n[0], "size[0]");
    s.arena_height = r.positive(n[1], "size[1]");
    return;
  }
  std::string tv = kDefaultTv;
  if (root["tv"]) {
    if (!root["tv"].IsScalar() || root["tv"].Scalar().empty()) {
      r.fail("tv", "a path to a TV URDF (e.g. " + tv + "), got " + ShapeReader::shown(root["tv"]));
    }
    tv = root["tv"].Scalar();
  }
  const detail::ScreenArea area =
      detail::screenArea(loadBody(resolvePath(tv, file), BodyRole::Arena));
  s.arena_width = area.width;
  s.arena_height = area.height;
}

}  // namespace

ShapeDescription loadShape(const std::filesystem::path& file, int width_px_override) {
  ShapeDescription s;
  s.file = file.string();
  const ShapeReader r(s.file);
  const YAML::Node root = detail::readYamlFile(file, "shape file");
  if (!root.IsMap()) r.fail("file", "a YAML map with a `shapes` list");
  static const std::set<std::string> kTop{"tv", "size", "resolution", "exponent", "shapes"};
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = detail::mapKey(it->first, s.file, "file");
    if (kTop.count(k) == 0) r.fail(k, "a shape file key (tv, size, resolution, exponent, shapes)");
  }
  readArenaSize(root, file, r, s);

  if (root["resolution"]) {
    const double w = r.number(root["resolution"], "resolution", "an integer number of pixels");
    if (w != std::floor(w) || w < 2 || w > kShapeMaxWidthPx) {
      r.fail("resolution", "an integer in [2, " + std::to_string(kShapeMaxWidthPx) +
                               "] (px), got " + ShapeReader::shown(root["resolution"]));
    }
    s.width_px = static_cast<int>(w);
  }
  if (width_px_override > 0) {
    if (width_px_override < 2 || width_px_override > kShapeMaxWidthPx) {
      throw InputError("--width", "--width",
                       "an integer in [2, " + std::to_string(kShapeMaxWidthPx) + "] (px)");
    }
    s.width_px = width_px_override;
  }
  s.height_px =
      std::max(1, static_cast<int>(std::lround(s.width_px * s.arena_height / s.arena_width)));

  if (root["exponent"]) s.exponent = r.positive(root["exponent"], "exponent");

  const YAML::Node shapes = root["shapes"];
  if (!shapes.IsDefined() || !shapes.IsSequence() || shapes.size() == 0) {
    r.fail("shapes", "a non-empty list of primitives (segment, polyline, polygon, circle), got " +
                         ShapeReader::shown(shapes));
  }
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    s.primitives.push_back(readPrimitive(shapes[i], "shapes[" + std::to_string(i) + "]", r));
  }
  return s;
}

}  // namespace zt::desc
