// The world-key table: built from the section files keys_<section>.cpp (one per YAML section),
// looked up by dotted key, and the helpers every key shares. The defaults `zumotwin list` prints
// are the formatted fields of a default-constructed WorldDescription.
#include "description/key_registry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <type_traits>
#include <utility>

#include "core/error.hpp"
#include "description/detail/key_kinds.hpp"

namespace zt::desc {
namespace detail {

ParseContext::ParseContext(std::string file,
                           std::vector<std::pair<std::string, std::string>> overrides)
    : file_(std::move(file)), overrides_(std::move(overrides)) {}

const std::string& ParseContext::sourceOf(const std::string& key) const {
  const std::string base = key.substr(0, key.find('['));
  for (auto o = overrides_.rbegin(); o != overrides_.rend(); ++o) {
    if (base == o->first || base.starts_with(o->first + ".")) return o->second;
  }
  return file_;
}

void ParseContext::fail(const std::string& key, const std::string& expected) const {
  throw InputError(sourceOf(key), key, expected);
}

std::string oneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  const auto first = text.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(' ');
  return text.substr(first, last - first + 1);
}

std::string mapKey(const YAML::Node& key, const std::string& file, const std::string& field) {
  if (!key.IsScalar()) throw InputError(file, field, "keys that are names, got " + shown(key));
  // An empty key would be reported under an empty field name.
  if (key.Scalar().empty()) throw InputError(file, field, "keys that are names, got an empty one");
  return key.Scalar();
}

bool plainScalar(const YAML::Node& n) {
  return n.IsScalar() && n.Tag() != "!";
}

std::string shown(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return n.Tag() == "!" ? "\"" + n.Scalar() + "\"" : n.Scalar();
}

std::string formatNumber(double v) {
  char buf[64];
  const double a = std::abs(v);
  const auto fmt = (a == 0.0 || (a >= 1e-5 && a < 1e15)) ? std::chars_format::fixed
                                                         : std::chars_format::scientific;
  const auto res = std::to_chars(buf, buf + sizeof buf, v, fmt);
  std::string s(buf, res.ptr);
  if (std::isfinite(v) && s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

}  // namespace detail

namespace {

using detail::KeySpec;

// In `zumotwin list` order.
std::vector<KeySpec> buildTable() {
  std::vector<KeySpec> t;
  detail::addArenaKeys(t);
  detail::addRobotKeys(t);
  detail::addPuckKeys(t);
  detail::addTrialKeys(t);
  detail::addPhysicsKeys(t);
  detail::addCameraKeys(t);
  return t;
}

template <std::size_t... I>
ControllerDef makeController(std::size_t index, std::index_sequence<I...>) {
  ControllerDef out;
  ((index == I ? (out = ControllerDef(std::in_place_index<I>), 0) : 0), ...);
  return out;
}

}  // namespace

namespace detail {

const std::vector<KeySpec>& keySpecs() {
  static const std::vector<KeySpec> table = buildTable();
  return table;
}

const KeySpec* findKeySpec(std::string_view key) {
  for (const KeySpec& s : keySpecs()) {
    if (s.info.key == key) return &s;
  }
  return nullptr;
}

bool isSection(std::string_view key) {
  if (key.empty()) return true;
  for (const KeySpec& s : keySpecs()) {
    const std::string& k = s.info.key;
    if (k.size() > key.size() && k.starts_with(key) && k[key.size()] == '.') return true;
  }
  return false;
}

std::string unknownKeyExpected(const std::string& key) {
  std::string s = "a known key (see `zumotwin list`)";
  if (key == "arena.width" || key == "arena.height") {
    s += "; the arena size comes from the screen link of the arena.tv URDF";
  } else if (key == std::string(detail::kControllerPrefix) + "seed") {
    s += "; the controller seed is derived from trial.seed";
  }
  return s;
}

std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& map,
                                                        const std::string& prefix,
                                                        const ParseContext& ctx) {
  std::vector<std::pair<std::string, YAML::Node>> out;
  if (map.IsNull()) return out;
  std::set<std::string> seen;
  // A key that is no name (not a scalar, or empty) is reported under its map.
  const std::string map_field = prefix.empty() ? std::string("file") : prefix;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) {
      ctx.fail(map_field, "a map whose keys are names, got a key that is " + shown(it->first));
    }
    const std::string& part = it->first.Scalar();
    const std::string name = prefix.empty() ? part : prefix + "." + part;
    if (part.empty()) ctx.fail(map_field, "keys that are names, got an empty one");
    if (part.find('.') != std::string::npos) {
      ctx.fail(
          name,
          "a plain key name; dotted keys are nested maps in a world file, e.g. robots: {count: 4}");
    }
    if (!seen.insert(name).second) ctx.fail(name, "a key given once, got it twice");
    out.emplace_back(name, it->second);
  }
  return out;
}

const std::vector<std::string>& controllerTypes() {
  static const std::vector<std::string> names{"constant", "scripted", "wander", "oc2"};
  static_assert(std::variant_size_v<ControllerDef> == 4);
  static_assert(std::is_same_v<std::variant_alternative_t<0, ControllerDef>, ctl::ConstantParams>);
  static_assert(std::is_same_v<std::variant_alternative_t<1, ControllerDef>, ctl::ScriptedParams>);
  static_assert(std::is_same_v<std::variant_alternative_t<2, ControllerDef>, ctl::WanderParams>);
  static_assert(std::is_same_v<std::variant_alternative_t<3, ControllerDef>, ctl::Oc2Params>);
  return names;
}

const std::string& controllerTypeName(const ControllerDef& def) {
  return controllerTypes().at(def.index());
}

const std::string& defaultControllerType() {
  static const std::string name = controllerTypeName(RobotsDef{}.controller);
  return name;
}

ControllerDef defaultController(const std::string& type) {
  const auto& names = controllerTypes();
  const auto it = std::find(names.begin(), names.end(), type);
  return makeController(static_cast<std::size_t>(it - names.begin()),
                        std::make_index_sequence<std::variant_size_v<ControllerDef>>{});
}

std::string joinedControllerTypes() {
  std::string s;
  for (const std::string& n : controllerTypes()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string controllerKeyNames(const std::string& type) {
  std::string s;
  for (const KeySpec& k : keySpecs()) {
    if (k.controller == type)
      s += (s.empty() ? "" : ", ") +
           k.info.key.substr(std::string(detail::kControllerPrefix).size());
  }
  return s;
}

}  // namespace detail

const std::vector<KeyInfo>& worldKeys() {
  static const std::vector<KeyInfo> keys = [] {
    const WorldDescription defaults;
    std::vector<KeyInfo> out;
    for (const KeySpec& s : detail::keySpecs()) {
      KeyInfo info = s.info;
      info.default_value = s.format(defaults);
      out.push_back(std::move(info));
    }
    return out;
  }();
  return keys;
}

std::vector<std::pair<std::string, std::string>> worldValues(const WorldDescription& world) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const KeySpec& s : detail::keySpecs()) out.emplace_back(s.info.key, s.format(world));
  return out;
}

}  // namespace zt::desc
