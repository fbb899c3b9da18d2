// worlds/*.yaml -> WorldDescription: read the YAML tree, apply --set overrides to it, walk it
// against the key table (key_registry.cpp), check what spans several keys, then load the URDFs it
// names.
#include "description/world_loader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/error.hpp"
#include "core/lens.hpp"
#include "core/paths.hpp"
#include "description/detail/key_table.hpp"
#include "description/detail/png_file.hpp"
#include "description/detail/screen.hpp"
#include "description/detail/yaml_file.hpp"
#include "description/profile.hpp"
#include "description/shape_loader.hpp"
#include "description/signature_file.hpp"
#include "description/skirt_loader.hpp"
#include "description/urdf_loader.hpp"

namespace zt::desc {
namespace {

namespace fs = std::filesystem;
using detail::KeySpec;
using detail::ParseContext;

const std::string kSet = "--set";

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

// An override may name a key or a section (a map of keys); nothing below a plain value.
void checkOverrideKey(const Override& o) {
  const std::vector<std::string> parts = split(o.key);
  bool ok =
      std::none_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); });
  std::string prefix;
  for (std::size_t i = 0; ok && i + 1 < parts.size(); ++i) {
    prefix += (i ? "." : "") + parts[i];
    const KeySpec* spec = detail::findKeySpec(prefix);
    if (spec != nullptr && spec->info.type != "map") ok = false;
  }
  ok = ok && (detail::findKeySpec(o.key) != nullptr || detail::isSection(o.key));
  if (!ok) throw InputError(o.source, o.key, detail::unknownKeyExpected(o.key));
}

YAML::Node parseValue(const Override& o) {
  try {
    return YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError(o.source, o.key, "a YAML value (" + detail::oneLine(e.what()) + ")");
  }
}

// The map at `parts` (all but the last), created or replaced by an empty map where the tree has
// none.
YAML::Node mapAt(YAML::Node& root, const std::vector<std::string>& parts, std::size_t count) {
  if (!root.IsMap()) root.reset(YAML::Node(YAML::NodeType::Map));
  YAML::Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i < count; ++i) {
    if (!cur[parts[i]].IsMap()) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = cur[parts[i]];
    cur.reset(next);
  }
  return cur;
}

// yaml-cpp: a missing key of a const node is an invalid node, and asking its type throws.
bool isMap(const YAML::Node& n) {
  return n.IsDefined() && n.IsMap();
}

std::string treeControllerType(const YAML::Node& root) {
  if (!isMap(root)) return detail::defaultControllerType();
  const YAML::Node robots = root["robots"];
  if (!isMap(robots)) return detail::defaultControllerType();
  const YAML::Node controller = robots["controller"];
  if (!isMap(controller)) return detail::defaultControllerType();
  const YAML::Node type = controller["type"];
  return type.IsDefined() && type.IsScalar() ? type.Scalar() : detail::defaultControllerType();
}

void applyOverride(YAML::Node& root, const Override& o) {
  checkOverrideKey(o);
  const YAML::Node value = parseValue(o);
  const std::vector<std::string> parts = split(o.key);
  if (o.key == detail::kControllerTypeKey) {
    // Another controller type: its parameters start from that type's defaults.
    if (!value.IsScalar() || value.Scalar() != treeControllerType(root)) {
      YAML::Node robots = mapAt(root, parts, 1);
      YAML::Node controller(YAML::NodeType::Map);
      controller["type"] = value;
      robots["controller"] = controller;
      return;
    }
  }
  YAML::Node parent = mapAt(root, parts, parts.size() - 1);
  parent[parts.back()] = value;
}

void walk(const YAML::Node& map, const std::string& prefix, WorldDescription& w,
          const ParseContext& ctx) {
  for (const auto& [name, value] : detail::entries(map, prefix, ctx)) {
    if (const KeySpec* spec = detail::findKeySpec(name)) {
      spec->apply(value, w, ctx);
    } else if (detail::isSection(name)) {
      if (!value.IsNull() && !value.IsMap()) {
        ctx.fail(name, "a map of " + name + ".* keys (see `zumotwin list`), got " +
                           (value.IsSequence() ? std::string("a list") : value.Scalar()));
      }
      walk(value, name, w, ctx);
    } else {
      ctx.fail(name, detail::unknownKeyExpected(name));
    }
  }
}

void checkPoseCount(const std::vector<Pose2>& poses, int count, const std::string& section,
                    const char* what, const ParseContext& ctx) {
  if (poses.empty() || static_cast<int>(poses.size()) == count) return;
  const std::string count_key = section + ".count";
  const std::string& source = ctx.sourceOf(count_key);
  const std::string from = source != ctx.file() ? " (from " + source + ")" : "";
  ctx.fail(section + ".poses", std::string("one pose per ") + what + ": " + count_key + " is " +
                                   std::to_string(count) + from + ", got " +
                                   std::to_string(poses.size()) + " poses");
}

// Fast replaces the step rate and the solver's sweeps with its own (physics.fast.*); the rest of
// what it changes is in physics/ (PhysicsWorld reads physics.fidelity).
void applyFidelity(PhysicsDef& physics) {
  if (physics.fidelity != Fidelity::Fast) return;
  physics.rate = physics.fast.rate;
  physics.solver_iterations = physics.fast.solver_iterations;
}

void checkCrossKeys(const WorldDescription& w, const ParseContext& ctx) {
  const double ticks = w.physics.rate / w.robots.control_rate;
  if (std::abs(ticks - std::round(ticks)) > 1e-9 * std::max(1.0, ticks) ||
      std::round(ticks) < 1.0) {
    ctx.fail("physics.rate", "a whole multiple of robots.control_rate (" +
                                 detail::formatNumber(w.robots.control_rate) + " Hz), got " +
                                 detail::formatNumber(w.physics.rate) + " Hz");
  }
  if (!(w.arena.black_luminance < w.arena.peak_luminance)) {
    ctx.fail("arena.black_luminance", "a number below arena.peak_luminance (" +
                                          detail::formatNumber(w.arena.peak_luminance) +
                                          " cd/m^2), got " +
                                          detail::formatNumber(w.arena.black_luminance));
  }
  if (const std::string lens = Lens::validate(w.camera.lens); !lens.empty()) {
    ctx.fail(w.camera.lens.model == LensModel::Pinhole ? "camera.lens.v_fov" : "camera.lens.h_fov",
             lens);
  }
  if (w.camera.puck_signature == w.camera.robot_signature) {
    ctx.fail("camera.robot_signature", "a signature id other than camera.puck_signature (" +
                                           std::to_string(w.camera.puck_signature) + ")");
  }
  checkPoseCount(w.robots.poses, w.robots.count, "robots", "robot", ctx);
  checkPoseCount(w.pucks.poses, w.pucks.count, "pucks", "puck", ctx);
  if (const auto* wander = std::get_if<ctl::WanderParams>(&w.robots.controller)) {
    if (wander->turn_max < wander->turn_min) {
      ctx.fail("robots.controller.turn_max",
               "a number >= robots.controller.turn_min (" + detail::formatNumber(wander->turn_min) +
                   " s), got " + detail::formatNumber(wander->turn_max));
    }
  }
  if (const auto* oc2 = std::get_if<ctl::Oc2Params>(&w.robots.controller)) {
    if (oc2->recovery_speed_max < oc2->recovery_speed_min) {
      ctx.fail("robots.controller.recovery_speed_max",
               "a number >= robots.controller.recovery_speed_min (" +
                   detail::formatNumber(oc2->recovery_speed_min) + " m/s), got " +
                   detail::formatNumber(oc2->recovery_speed_max));
    }
    if (oc2->recovery_omega_max < oc2->recovery_omega_min) {
      ctx.fail("robots.controller.recovery_omega_max",
               "a number >= robots.controller.recovery_omega_min (" +
                   detail::formatNumber(oc2->recovery_omega_min) + " rad/s), got " +
                   detail::formatNumber(oc2->recovery_omega_max));
    }
  }
}

// Inside the walls: arena.wall_offset moves them outwards, and a body pushed against one then lies
// that far beyond the lit area (a trial's end, handed back as a start by `zumotwin validate`).
void checkInside(const std::vector<Pose2>& poses, const std::string& key, const ArenaDef& arena,
                 const ParseContext& ctx) {
  const double lo = arena.wall_offset > 0 ? -arena.wall_offset : 0.0;  // no "-0" in the message
  const double x_hi = arena.width + arena.wall_offset;
  const double y_hi = arena.height + arena.wall_offset;
  // To the nanometre, so a sum such as 0.928 + 0.01 reads 0.938 in the message.
  const auto bound = [](double v) { return detail::formatNumber(std::round(v * 1e9) / 1e9); };
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose2& p = poses[i];
    if (p.x < lo || p.x > x_hi || p.y < lo || p.y > y_hi) {
      ctx.fail(key + "[" + std::to_string(i) + "]",
               "a position inside the arena, x in [" + bound(lo) + ", " + bound(x_hi) +
                   "] m and y in [" + bound(lo) + ", " + bound(y_hi) + "] m, got (" +
                   detail::formatNumber(p.x) + ", " + detail::formatNumber(p.y) + ")");
    }
  }
}

// Each phototransistor named in the world must be a frame (link) of the robot URDF.
void checkSensorFrames(const WorldDescription& w, const ParseContext& ctx) {
  for (const std::string& name : w.robots.phototransistors.sensors) {
    if (w.robots.body.findFrame(name) == nullptr) {
      ctx.fail("robots.phototransistors.sensors", "frame names of the robot URDF (" +
                                                      w.robots.body.source_file + "), got " + name +
                                                      ", which it has no link for");
    }
  }
}

// Allowed (the skirt bench shows such pucks get lost under the skirt), but rarely meant.
void warnIfPucksFitUnder(const WorldDescription& w) {
  if (w.robots.skirt.empty() || w.pucks.count == 0) return;
  const double puck_top = collisionTop(w.pucks.body);
  if (w.robots.skirt_def.clearance >= puck_top) {
    std::fprintf(
        stderr,
        "zumotwin: warning: %s: robots.skirt: clearance %.4g m of %s is at or above the puck "
        "height %.4g m (%s): pucks can slip under the skirt\n",
        w.file.c_str(), w.robots.skirt_def.clearance, w.robots.skirt.c_str(), puck_top,
        w.pucks.urdf.c_str());
  }
}

// The shape file a field image was drawn from: `zumotwin field SHAPE.yaml --out DIR` is run with
// DIR the shape file's folder (scripts/make-fields.sh), so worlds/fields/*/ hold both. A field
// image elsewhere has none; a broken one fails the world's load, not the end of its trial.
std::optional<ShapeDescription> shapeBeside(const fs::path& field_image) {
  const fs::path shape = field_image.parent_path() / "shape.yaml";
  std::error_code ec;
  if (!fs::is_regular_file(shape, ec)) return std::nullopt;
  return loadShape(shape);
}

// The eval mask is scored in the field image's pixels: a different size would shift the goal.
void checkEvalSize(const WorldDescription& w, const ParseContext& ctx) {
  const ImageRgba8& f = w.arena.field_image;
  const ImageRgba8& e = w.arena.eval_image;
  if (w.arena.field.empty() || (f.width == e.width && f.height == e.height)) return;
  auto size = [](const ImageRgba8& i) {
    return std::to_string(i.width) + " x " + std::to_string(i.height) + " px";
  };
  ctx.fail("arena.eval", "an image of the size of arena.field (" + w.arena.field + ", " + size(f) +
                             "), got " + w.arena.eval + ", " + size(e));
}

// arena.wall_offset: every wall_* link moved outwards by `offset` along its normal, its collision
// box lengthened by 2 offset to close the corners, and the screen slab widened under the strip
// (flush with the screen; the screen model gives no light outside the active area).
void moveWalls(BodyDescription& tv, double offset) {
  if (!(offset > 0.0)) return;
  auto outward = [](const std::string& link) -> Vec3 {
    if (link == "wall_south") return {0, -1, 0};
    if (link == "wall_north") return {0, 1, 0};
    if (link == "wall_west") return {-1, 0, 0};
    if (link == "wall_east") return {1, 0, 0};
    return Vec3::Zero();
  };
  for (CollisionShape& s : tv.shapes) {
    const Vec3 n = outward(s.link);
    if (s.link == "screen" && s.kind == ShapeKind::Box) {
      s.box_size += Vec3(2 * offset, 2 * offset, 0);
    } else if (!n.isZero() && s.kind == ShapeKind::Box) {
      s.pose.translation() += offset * n;
      // the box's long axis (in its own frame) is the one across the normal
      const Vec3 along = s.pose.linear().transpose() * Vec3(std::abs(n.y()), std::abs(n.x()), 0);
      s.box_size += 2 * offset * along.cwiseAbs();
    }
  }
  for (Visual& v : tv.visuals) v.pose.translation() += offset * outward(v.link);
  for (Frame& f : tv.frames) f.pose.translation() += offset * outward(f.name);
}

// robots.marker: the marker link's cylinder (collision and visual) and frame put at the given size
// and centre height.
void placeMarker(BodyDescription& robot, const MarkerDef& m) {
  double r0 = 0.0, l0 = 0.0;
  for (CollisionShape& s : robot.shapes) {
    if (s.link != "marker" || s.kind != ShapeKind::Cylinder) continue;
    r0 = s.radius;
    l0 = s.length;
    s.radius = m.radius;
    s.length = m.length;
    s.pose.translation().z() = m.height;
  }
  if (!(r0 > 0.0 && l0 > 0.0)) return;  // no marker cylinder: nothing to resize
  for (Visual& v : robot.visuals) {
    if (v.link != "marker") continue;
    const float sr = static_cast<float>(m.radius / r0), sl = static_cast<float>(m.length / l0);
    for (std::size_t i = 0; i + 2 < v.mesh.positions.size(); i += 3) {
      v.mesh.positions[i] *= sr;
      v.mesh.positions[i + 1] *= sr;
      v.mesh.positions[i + 2] *= sl;
    }
    v.pose.translation().z() = m.height;
  }
  for (Frame& f : robot.frames)
    if (f.name == "marker") f.pose.translation().z() = m.height;
}

// The `pixy` link's pose that camera.mount asks for: on the centre line, pitched about the body's y
// axis (positive pitch turns the viewing direction x down).
Iso3 mountPose(const CameraMountDef& m) {
  Iso3 pose = Iso3::Identity();
  pose.translate(Vec3(m.forward, 0.0, m.height));
  pose.rotate(Eigen::AngleAxisd(m.pitch, Vec3::UnitY()));
  return pose;
}

// Whether the world (with its profile, --randomize and --set) names any camera.mount key: a robot
// URDF keeps its own camera pose unless one is named.
bool namesCameraMount(const YAML::Node& root) {
  if (!root.IsMap()) return false;
  const YAML::Node camera = root["camera"];
  if (!camera || !camera.IsMap()) return false;
  const YAML::Node mount = camera["mount"];
  return mount && !mount.IsNull();
}

// camera.mount: the Pixy (the `pixy` link and the `pixy_optical` frame on it: shapes, visuals,
// frames) moved rigidly to the mount's pose. A mount equal to the URDF's (to a relative 1e-9)
// leaves the URDF's own poses untouched, so the stock robot at the default mount is exactly the
// URDF's. A URDF without a `pixy` link keeps its camera frame as it is.
void placePixy(BodyDescription& robot, const CameraMountDef& m) {
  const Frame* pixy = robot.findFrame("pixy");
  if (pixy == nullptr) return;
  const Iso3 target = mountPose(m);
  if (pixy->pose.isApprox(target, 1e-9)) return;
  const Iso3 move = target * pixy->pose.inverse();
  const auto onCamera = [](const std::string& link) {
    return link == "pixy" || link == "pixy_optical";
  };
  for (CollisionShape& s : robot.shapes)
    if (onCamera(s.link)) s.pose = move * s.pose;
  for (Visual& v : robot.visuals)
    if (onCamera(v.link)) v.pose = move * v.pose;
  for (Frame& f : robot.frames)
    if (onCamera(f.name)) f.pose = move * f.pose;
}

// A world may name a profile (the values of its unknowns, worlds/profiles/): its keys apply
// before every override, so a --profile or --set given with the world still has the last word.
std::vector<Override> worldProfile(YAML::Node& root, const std::filesystem::path& file) {
  if (!root.IsMap() || !root["profile"]) return {};
  const YAML::Node p = root["profile"];
  if (!p.IsScalar() || p.Scalar().empty())
    throw InputError(file.string(), "profile", "the path of a profile file (worlds/profiles/)");
  const std::filesystem::path path = resolvePath(p.Scalar(), file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(file.string(), "profile", "an existing profile file, got " + p.Scalar());
  root.remove("profile");
  return loadProfile(path);
}

}  // namespace

Override parseOverride(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || trim(text.substr(0, eq)).empty())
    throw InputError(kSet, text.empty() ? "an empty argument" : text, "KEY=VALUE");
  return Override{trim(text.substr(0, eq)), text.substr(eq + 1)};
}

WorldDescription loadWorld(const std::filesystem::path& file,
                           const std::vector<Override>& overrides) {
  const std::string name = file.string();
  YAML::Node root = detail::readYamlFile(file, "world file");
  if (!root.IsNull() && !root.IsMap()) {
    throw InputError(name, "file", "a YAML map of sections (arena, robots, pucks, trial, physics)");
  }

  std::vector<Override> all = worldProfile(root, file);
  all.insert(all.end(), overrides.begin(), overrides.end());
  // A controller type given with --set goes first, so the parameters set beside it survive its
  // reset.
  std::vector<const Override*> order;
  for (const Override& o : all) {
    if (o.key == detail::kControllerTypeKey) order.push_back(&o);
  }
  for (const Override& o : all) {
    if (o.key != detail::kControllerTypeKey) order.push_back(&o);
  }
  std::vector<std::pair<std::string, std::string>> overridden;  // (key, source)
  for (const Override* o : order) {
    applyOverride(root, *o);
    overridden.emplace_back(o->key, o->source);
  }

  const ParseContext ctx(name, overridden);
  WorldDescription w;
  w.file = name;
  for (const Override& o : all) {
    if (o.source != "--set" && o.source != "--randomize") w.profile = o.source;
  }
  walk(root, "", w, ctx);
  applyFidelity(w.physics);
  checkCrossKeys(w, ctx);

  w.arena.body = loadBody(resolvePath(w.arena.tv, file), BodyRole::Arena);
  const detail::ScreenArea area = detail::screenArea(w.arena.body);
  w.arena.width = area.width;
  w.arena.height = area.height;
  moveWalls(w.arena.body, w.arena.wall_offset);
  w.robots.body = loadBody(resolvePath(w.robots.urdf, file), BodyRole::Robot);
  placeMarker(w.robots.body, w.robots.marker);
  if (namesCameraMount(root)) placePixy(w.robots.body, w.camera.mount);
  checkSensorFrames(w, ctx);
  if (!w.robots.skirt.empty()) {
    w.robots.skirt_def = loadSkirtFile(resolvePath(w.robots.skirt, file));
    w.robots.body = withSkirt(w.robots.body, skirt::buildSkirt(w.robots.skirt_def));
    w.physics.skirt_friction = w.robots.skirt_def.friction;
    w.physics.skirt_skirt_friction = w.robots.skirt_def.friction;  // both robots wear this foam
  }
  if (!w.arena.field.empty()) {
    const fs::path field = resolvePath(w.arena.field, file);
    w.arena.field_image = detail::readPng(field, "arena.field");
    w.arena.field_shape = shapeBeside(field);
  }
  if (!w.arena.eval.empty()) {
    w.arena.eval_image = detail::readPng(resolvePath(w.arena.eval, file), "arena.eval");
    checkEvalSize(w, ctx);
  }
  w.pucks.body = loadBody(resolvePath(w.pucks.urdf, file), BodyRole::Puck);
  if (w.camera.mode == CameraMode::Rendered) {
    const std::string lens = Lens::renderable(w.camera.lens);
    if (!lens.empty()) throw InputError(file.string(), "camera.lens.h_fov", lens);
  }
  // Used by the rendered camera only, but read whatever the mode: a bad file a world names is an
  // error when the world loads, not when a later run of it switches the camera to rendered.
  if (!w.camera.signatures.empty())
    w.camera.signature_set = loadSignatures(resolvePath(w.camera.signatures, file));
  warnIfPucksFitUnder(w);

  checkInside(w.robots.poses, "robots.poses", w.arena, ctx);
  checkInside(w.pucks.poses, "pucks.poses", w.arena, ctx);
  return w;
}

}  // namespace zt::desc
