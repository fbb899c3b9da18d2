// The world-key table: for every dotted key its type, unit, meaning, how a YAML node is applied to
// WorldDescription (with its checks) and how the current value is written back as YAML text. The
// defaults `zumotwin list` prints are the formatted fields of a default-constructed
// WorldDescription.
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
#include "description/detail/key_table.hpp"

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
using detail::ParseContext;
using detail::plainScalar;
using detail::shown;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxSpeed = 400;  // Zumo32U4Motors::setSpeeds limit

std::optional<long long> toInteger(const YAML::Node& n) {
  if (!plainScalar(n)) return std::nullopt;
  const std::string& s = n.Scalar();
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  long long v = 0;
  const auto r = std::from_chars(b, e, v);
  if (b == e || r.ec != std::errc() || r.ptr != e) return std::nullopt;
  return v;
}

std::optional<unsigned long long> toUnsigned(const YAML::Node& n) {
  if (!plainScalar(n)) return std::nullopt;
  const std::string& s = n.Scalar();
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  unsigned long long v = 0;
  const auto r = std::from_chars(b, e, v);
  if (b == e || r.ec != std::errc() || r.ptr != e) return std::nullopt;
  return v;
}

std::optional<double> toNumber(const YAML::Node& n) {
  if (!plainScalar(n)) return std::nullopt;
  const std::string& s = n.Scalar();
  const char* b = s.data();
  const char* e = b + s.size();
  if (b != e && *b == '+') ++b;
  double v = 0.0;
  const auto r = std::from_chars(b, e, v);
  if (b == e || r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string plain(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return detail::formatNumber(v);
}

// Allowed values of a number key, and the words that say so.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;
  std::vector<long long> only;  // when not empty: exactly these values

  bool contains(double v) const {
    if (!only.empty())
      return std::find(only.begin(), only.end(), static_cast<long long>(v)) != only.end() &&
             v == std::floor(v);
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }

  std::string describe(bool integer) const {
    std::string s = integer ? "an integer" : "a number";
    if (!only.empty()) {
      s = "one of";
      for (std::size_t i = 0; i < only.size(); ++i) s += (i ? ", " : " ") + std::to_string(only[i]);
      return s;
    }
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
      return s + " in " + (lo_open ? "(" : "[") + plain(lo) + ", " + plain(hi) +
             (hi_open ? ")" : "]");
    }
    if (has_lo) return s + (lo_open ? " > " : " >= ") + plain(lo);
    if (has_hi) return s + (hi_open ? " < " : " <= ") + plain(hi);
    return s;
  }
};

Range anyValue() {
  return {};
}
Range atLeast(double lo) {
  return Range{lo, kInf, false, false, {}};
}
Range above(double lo) {
  return Range{lo, kInf, true, false, {}};
}
Range closed(double lo, double hi) {
  return Range{lo, hi, false, false, {}};
}
Range openClosed(double lo, double hi) {
  return Range{lo, hi, true, false, {}};
}
Range oneOf(std::vector<long long> values) {
  return Range{-kInf, kInf, false, false, std::move(values)};
}

template <class T>
constexpr bool kIsInteger = std::is_integral_v<T> && !std::is_same_v<T, bool>;

template <class T>
T readNumber(const YAML::Node& n, const std::string& key, const Range& range,
             const ParseContext& ctx) {
  if constexpr (kIsInteger<T> && std::is_unsigned_v<T> && sizeof(T) == sizeof(unsigned long long)) {
    const auto v = toUnsigned(n);
    if (!v || !range.contains(static_cast<double>(*v))) {
      ctx.fail(key, (range.lo < 0 ? atLeast(0) : range).describe(true) + ", got " + shown(n));
    }
    return static_cast<T>(*v);
  } else if constexpr (kIsInteger<T>) {
    const auto v = toInteger(n);
    if (!v || !range.contains(static_cast<double>(*v)))
      ctx.fail(key, range.describe(true) + ", got " + shown(n));
    if (*v < static_cast<long long>(std::numeric_limits<T>::min()) ||
        *v > static_cast<long long>(std::numeric_limits<T>::max())) {
      ctx.fail(key, closed(static_cast<double>(std::numeric_limits<T>::min()),
                           static_cast<double>(std::numeric_limits<T>::max()))
                            .describe(true) +
                        ", got " + shown(n));
    }
    return static_cast<T>(*v);
  } else {
    const auto v = toNumber(n);
    if (!v || !range.contains(*v)) ctx.fail(key, range.describe(false) + ", got " + shown(n));
    return static_cast<T>(*v);
  }
}

template <class T>
std::string formatValue(const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return v ? "true" : "false";
  } else if constexpr (kIsInteger<T>) {
    if constexpr (std::is_unsigned_v<T>) {
      return std::to_string(static_cast<unsigned long long>(v));
    } else {
      return std::to_string(static_cast<long long>(v));
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    return detail::formatNumber(v);
  } else {
    YAML::Emitter e;
    e << std::string(v);
    return e.c_str();
  }
}

template <class T>
const char* typeName() {
  if constexpr (std::is_same_v<T, bool>)
    return "bool";
  else if constexpr (kIsInteger<T>)
    return "int";
  else if constexpr (std::is_floating_point_v<T>)
    return "float";
  else
    return "string";
}

// Ref: a generic lambda returning the field of a (const or not) WorldDescription.
template <class Ref>
using FieldOf =
    std::remove_cvref_t<decltype(std::declval<Ref>()(std::declval<WorldDescription&>()))>;

template <class Ref>
KeySpec numberKey(std::string key, std::string unit, std::string meaning, Ref ref, Range range) {
  using T = FieldOf<Ref>;
  KeySpec s;
  s.info = KeyInfo{key, typeName<T>(), std::move(unit), "", std::move(meaning)};
  s.apply = [key, ref, range](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    ref(w) = readNumber<T>(n, key, range, ctx);
  };
  s.format = [ref](const WorldDescription& w) { return formatValue(ref(w)); };
  return s;
}

template <class Ref>
KeySpec boolKey(std::string key, std::string meaning, Ref ref) {
  KeySpec s;
  s.info = KeyInfo{key, "bool", "-", "", std::move(meaning)};
  s.apply = [key, ref](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    if (plainScalar(n) && (n.Scalar() == "true" || n.Scalar() == "false")) {
      ref(w) = n.Scalar() == "true";
    } else {
      ctx.fail(key, "true or false, got " + shown(n));
    }
  };
  s.format = [ref](const WorldDescription& w) { return formatValue(ref(w)); };
  return s;
}

// A URDF path: a non-empty string, resolved later relative to the world file.
template <class Ref>
KeySpec pathKey(std::string key, std::string meaning, Ref ref) {
  KeySpec s;
  s.info = KeyInfo{key, "string", "-", "", std::move(meaning)};
  s.apply = [key, ref](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    const WorldDescription defaults;
    const std::string example = ref(defaults);
    if (!n.IsScalar() || n.Scalar().empty()) {
      ctx.fail(key, "a path to a URDF file (e.g. " + example + "), got " + shown(n));
    }
    ref(w) = n.Scalar();
  };
  s.format = [ref](const WorldDescription& w) { return formatValue(ref(w)); };
  return s;
}

// An image path: any string, "" meaning none; resolved later relative to the world file.
template <class Ref>
KeySpec imagePathKey(std::string key, std::string meaning, Ref ref) {
  KeySpec s;
  s.info = KeyInfo{key, "string", "-", "", std::move(meaning)};
  s.apply = [key, ref](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    if (n.IsNull()) {
      ref(w).clear();
      return;
    }
    if (!n.IsScalar()) ctx.fail(key, "a path to a PNG image, or \"\" for none, got " + shown(n));
    ref(w) = n.Scalar();
  };
  s.format = [ref](const WorldDescription& w) { return formatValue(ref(w)); };
  return s;
}

// A SKIRT.yaml path: any string, "" meaning the robot URDF's own skirt; resolved later relative to
// the world file.
template <class Ref>
KeySpec skirtPathKey(std::string key, std::string meaning, Ref ref) {
  KeySpec s;
  s.info = KeyInfo{key, "string", "-", "", std::move(meaning)};
  s.apply = [key, ref](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    if (n.IsNull()) {
      ref(w).clear();
      return;
    }
    if (!n.IsScalar())
      ctx.fail(key,
               "a path to a SKIRT.yaml file, or \"\" for the URDF's own skirt, got " + shown(n));
    ref(w) = n.Scalar();
  };
  s.format = [ref](const WorldDescription& w) { return formatValue(ref(w)); };
  return s;
}

// A list of exactly `count` distinct non-empty names (URDF frame names, checked against the URDF
// later).
template <class Ref>
KeySpec namesKey(std::string key, std::string meaning, Ref ref, std::size_t count) {
  KeySpec s;
  s.info = KeyInfo{key, "list", "-", "", std::move(meaning)};
  s.apply = [key, ref, count](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    const std::string want = "a list of " + std::to_string(count) + " distinct URDF frame names";
    if (!n.IsSequence() || n.size() != count) ctx.fail(key, want + ", got " + shown(n));
    std::vector<std::string> names;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar() || n[i].Scalar().empty())
        ctx.fail(key, want + ", got " + shown(n[i]) + " as an item");
      if (std::find(names.begin(), names.end(), n[i].Scalar()) != names.end()) {
        ctx.fail(key, want + ", got " + n[i].Scalar() + " twice");
      }
      names.push_back(n[i].Scalar());
    }
    ref(w) = std::move(names);
  };
  s.format = [ref](const WorldDescription& w) {
    std::string out = "[";
    for (const std::string& name : ref(w)) out += (out.size() > 1 ? ", " : "") + formatValue(name);
    return out + "]";
  };
  return s;
}

std::string index(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

// A word out of a fixed list that maps onto an enum field (e.g. camera.mode).
template <class Ref, class E = FieldOf<Ref>>
KeySpec choiceKey(std::string key, std::string meaning, Ref ref,
                  std::vector<std::pair<std::string, E>> choices) {
  KeySpec s;
  s.info = KeyInfo{key, "string", "-", "", std::move(meaning)};
  s.apply = [key, ref, choices](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    for (const auto& [word, value] : choices) {
      if (plainScalar(n) && n.Scalar() == word) {
        ref(w) = value;
        return;
      }
    }
    std::string words;
    for (const auto& c : choices) words += (words.empty() ? "" : " or ") + c.first;
    ctx.fail(key, words + ", got " + shown(n));
  };
  s.format = [ref, choices](const WorldDescription& w) {
    for (const auto& [word, value] : choices) {
      if (ref(w) == value) return word;
    }
    return std::string("?");
  };
  return s;
}

// A file path that must not be empty (resolved later relative to the world file).
template <class Ref>
KeySpec filePathKey(std::string key, std::string meaning, std::string what, Ref ref) {
  KeySpec s;
  s.info = KeyInfo{key, "string", "-", "", std::move(meaning)};
  s.apply = [key, ref, what](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    if (!n.IsScalar() || n.Scalar().empty())
      ctx.fail(key, "a path to " + what + ", got " + shown(n));
    ref(w) = n.Scalar();
  };
  s.format = [ref](const WorldDescription& w) { return formatValue(ref(w)); };
  return s;
}

template <class Ref>
KeySpec posesKey(std::string key, std::string meaning, Ref ref, bool yaw_optional) {
  KeySpec s;
  s.info = KeyInfo{key, "list", "m, m, rad", "", std::move(meaning)};
  s.apply = [key, ref, yaw_optional](const YAML::Node& n, WorldDescription& w,
                                     const ParseContext& ctx) {
    const std::string list =
        yaw_optional ? "a list of [x, y] or [x, y, yaw]" : "a list of [x, y, yaw]";
    const std::string one = yaw_optional ? "[x, y] or [x, y, yaw]" : "[x, y, yaw]";
    std::vector<Pose2> poses;
    if (!n.IsNull()) {
      if (!n.IsSequence()) ctx.fail(key, list + ", got " + shown(n));
      for (std::size_t i = 0; i < n.size(); ++i) {
        const YAML::Node p = n[i];
        const bool size_ok = p.IsSequence() && (p.size() == 3 || (yaw_optional && p.size() == 2));
        std::optional<double> v[3];
        bool numbers = size_ok;
        for (std::size_t k = 0; size_ok && k < p.size(); ++k) {
          v[k] = toNumber(p[k]);
          numbers = numbers && v[k].has_value();
        }
        if (!numbers) ctx.fail(index(key, i), one + " in m, m, rad (numbers)");
        poses.push_back(Pose2{*v[0], *v[1], p.size() == 3 ? *v[2] : 0.0});
      }
    }
    ref(w) = std::move(poses);
  };
  s.format = [ref](const WorldDescription& w) {
    std::string out = "[";
    const std::vector<Pose2>& poses = ref(w);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      out += (i ? ", [" : "[") + detail::formatNumber(poses[i].x) + ", " +
             detail::formatNumber(poses[i].y) + ", " + detail::formatNumber(poses[i].yaw) + "]";
    }
    return out + "]";
  };
  return s;
}

// --- controllers -------------------------------------------------------------------------------

constexpr const char* kControllerPrefix = "robots.controller.";

template <class P>
const std::string& typeOf() {
  static const std::string name = [] {
    ControllerDef def = P{};
    return detail::controllerTypeName(def);
  }();
  return name;
}

[[noreturn]] void wrongController(const std::string& key, const WorldDescription& w,
                                  const ParseContext& ctx) {
  const std::string& type = detail::controllerTypeName(w.robots.controller);
  ctx.fail(key, "a key of the " + type + " controller (" + detail::controllerKeyNames(type) + ")");
}

// One field of one controller's parameter struct, e.g. robots.controller.cruise (wander), reached
// by `field(params)` (nested structs included, e.g. robots.controller.drive.gauge of oc2).
template <class P, class Field>
KeySpec controllerKeyAt(std::string name, std::string unit, std::string meaning, Field field,
                        Range range) {
  using M = std::remove_cvref_t<decltype(field(std::declval<P&>()))>;
  const std::string key = kControllerPrefix + name;
  KeySpec s;
  s.info =
      KeyInfo{key, typeName<M>(), std::move(unit), "", typeOf<P>() + " controller: " + meaning};
  s.controller = typeOf<P>();
  s.apply = [key, field, range](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    P* p = std::get_if<P>(&w.robots.controller);
    if (p == nullptr) wrongController(key, w, ctx);
    if constexpr (std::is_same_v<M, bool>) {
      if (!plainScalar(n) || (n.Scalar() != "true" && n.Scalar() != "false"))
        ctx.fail(key, "true or false, got " + shown(n));
      field(*p) = n.Scalar() == "true";
    } else {
      field(*p) = readNumber<M>(n, key, range, ctx);
    }
  };
  s.format = [field](const WorldDescription& w) {
    const P* p = std::get_if<P>(&w.robots.controller);
    P defaults{};
    return formatValue(p != nullptr ? field(const_cast<P&>(*p)) : field(defaults));
  };
  return s;
}

template <class P, class M>
KeySpec controllerKey(std::string name, std::string unit, std::string meaning, M P::*member,
                      Range range) {
  return controllerKeyAt<P>(
      std::move(name), std::move(unit), std::move(meaning),
      [member](P& p) -> M& { return p.*member; }, range);
}

KeySpec stepsKey() {
  const std::string key = std::string(kControllerPrefix) + "steps";
  KeySpec s;
  s.info = KeyInfo{
      key, "list", "s, setSpeeds, setSpeeds", "",
      "scripted controller: timed motor commands [t, left, right], t in seconds since the trial "
      "start and strictly increasing; each command holds until the next step, the motors are "
      "off (0, 0) before the first"};
  s.controller = typeOf<ctl::ScriptedParams>();
  s.apply = [key](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    auto* p = std::get_if<ctl::ScriptedParams>(&w.robots.controller);
    if (p == nullptr) wrongController(key, w, ctx);
    std::vector<ctl::ScriptStep> steps;
    if (!n.IsNull()) {
      if (!n.IsSequence()) ctx.fail(key, "a list of [t, left, right], got " + shown(n));
      const Range speed = closed(-kMaxSpeed, kMaxSpeed);
      for (std::size_t i = 0; i < n.size(); ++i) {
        const YAML::Node st = n[i];
        const std::string field = index(key, i);
        if (!st.IsSequence() || st.size() != 3)
          ctx.fail(field, "[t, left, right] (s, setSpeeds, setSpeeds)");
        const auto t = toNumber(st[0]);
        const auto left = toInteger(st[1]);
        const auto right = toInteger(st[2]);
        if (!t || *t < 0.0)
          ctx.fail(field, "[t, left, right] with t a number >= 0 s, got t = " + shown(st[0]));
        if (!left || !right || !speed.contains(static_cast<double>(*left)) ||
            !speed.contains(static_cast<double>(*right))) {
          ctx.fail(field, "[t, left, right] with left and right " + speed.describe(true) +
                              " (setSpeeds units)");
        }
        if (!steps.empty() && !(*t > steps.back().t)) {
          ctx.fail(field, "a t greater than the previous step's (" +
                              detail::formatNumber(steps.back().t) + " s), got " +
                              detail::formatNumber(*t));
        }
        steps.push_back(ctl::ScriptStep{*t, static_cast<std::int16_t>(*left),
                                        static_cast<std::int16_t>(*right)});
      }
    }
    p->steps = std::move(steps);
  };
  s.format = [](const WorldDescription& w) {
    const auto* p = std::get_if<ctl::ScriptedParams>(&w.robots.controller);
    const std::vector<ctl::ScriptStep> steps =
        p != nullptr ? p->steps : ctl::ScriptedParams{}.steps;
    std::string out = "[";
    for (std::size_t i = 0; i < steps.size(); ++i) {
      out += (i ? ", [" : "[") + detail::formatNumber(steps[i].t) + ", " +
             std::to_string(steps[i].left) + ", " + std::to_string(steps[i].right) + "]";
    }
    return out + "]";
  };
  return s;
}

KeySpec controllerTypeKey() {
  const std::string key(detail::kControllerTypeKey);
  KeySpec s;
  s.info = KeyInfo{
      key, "string", "-", "",
      "Which controller every robot runs: constant (fixed motor commands), scripted (timed "
      "commands), wander (drive, turn away from obstacles) or oc2 (Orbital Construction 2.0, "
      "Algorithm 1 of the paper); a different type starts from that "
      "type's default parameters"};
  s.apply = [key](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    const auto& types = detail::controllerTypes();
    if (!plainScalar(n) || std::find(types.begin(), types.end(), n.Scalar()) == types.end()) {
      ctx.fail(key, "one of " + detail::joinedControllerTypes() + ", got " + shown(n));
    }
    if (n.Scalar() != detail::controllerTypeName(w.robots.controller)) {
      w.robots.controller = detail::defaultController(n.Scalar());
    }
  };
  s.format = [](const WorldDescription& w) {
    return detail::controllerTypeName(w.robots.controller);
  };
  return s;
}

KeySpec controllerMapKey() {
  const std::string key(detail::kControllerKey);
  KeySpec s;
  s.info = KeyInfo{key, "map", "-", "",
                   "The controller every robot runs, as one map: `type` (constant, scripted, "
                   "wander or oc2) and that "
                   "type's robots.controller.* parameters; keys left out take the type's defaults "
                   "(no type: wander)"};
  s.apply = [key](const YAML::Node& n, WorldDescription& w, const ParseContext& ctx) {
    if (!n.IsNull() && !n.IsMap()) {
      ctx.fail(key, "a map with a type (one of " + detail::joinedControllerTypes() +
                        ") and that controller's keys, got " + shown(n));
    }
    const auto items = detail::entries(n, key, ctx);
    // A controller given as a map starts from its type's defaults: the type first, then the rest.
    w.robots.controller = RobotsDef{}.controller;
    const KeySpec* type_spec = detail::findKeySpec(detail::kControllerTypeKey);
    for (const auto& [name, value] : items) {
      if (name == detail::kControllerTypeKey) type_spec->apply(value, w, ctx);
    }
    for (const auto& [name, value] : items) {
      if (name == detail::kControllerTypeKey) continue;
      const KeySpec* spec = detail::findKeySpec(name);
      if (spec == nullptr || spec->controller.empty())
        ctx.fail(name, detail::unknownKeyExpected(name));
      spec->apply(value, w, ctx);
    }
  };
  s.format = [](const WorldDescription& w) {
    const std::string& type = detail::controllerTypeName(w.robots.controller);
    std::string out = "{type: " + type;
    for (const KeySpec& k : detail::keySpecs()) {
      if (k.controller == type)
        out += ", " + k.info.key.substr(std::string(kControllerPrefix).size()) + ": " + k.format(w);
    }
    return out + "}";
  };
  return s;
}

// --- the table ---------------------------------------------------------------------------------

#define ZT_FIELD(path)   \
  [](auto& w) -> auto& { \
    return w.path;       \
  }

std::vector<KeySpec> buildTable() {
  using ctl::ConstantParams;
  using ctl::Oc2Params;
  using ctl::WanderParams;
  const Range speed = closed(-kMaxSpeed, kMaxSpeed);
  std::vector<KeySpec> t;

  t.push_back(pathKey(
      "arena.tv",
      "URDF of the TV the robots drive on; its `screen` link's box sets the arena's width and "
      "height, with the arena origin at the screen's bottom-left corner",
      ZT_FIELD(arena.tv)));

  t.push_back(imagePathKey(
      "arena.field",
      "PNG image shown full-screen on the TV (grey, RGB or RGBA, any size, stretched over "
      "the active area, its bottom-left pixel at the arena origin); \"\" = uniformly white",
      ZT_FIELD(arena.field)));
  t.push_back(
      imagePathKey("arena.eval",
                   "PNG goal mask for the goal metric (worlds/fields/*/eval.png): red < 128 is "
                   "goal; the same pixel "
                   "size as arena.field, stretched over the screen like it; \"\" = no goal metric",
                   ZT_FIELD(arena.eval)));
  t.push_back(numberKey("arena.gamma", "-", "Display gamma: luminance grows as (grey / 255)^gamma",
                        ZT_FIELD(arena.gamma), above(0)));
  t.push_back(numberKey("arena.peak_luminance", "cd/m^2", "Screen luminance of a full-white pixel",
                        ZT_FIELD(arena.peak_luminance), above(0)));
  t.push_back(
      numberKey("arena.black_luminance", "cd/m^2",
                "Screen luminance of a black pixel (backlight leakage); below arena.peak_luminance",
                ZT_FIELD(arena.black_luminance), atLeast(0)));

  t.push_back(numberKey("robots.count", "-", "Number of Zumo 32U4 robots in the arena",
                        ZT_FIELD(robots.count), atLeast(0)));
  t.push_back(
      pathKey("robots.urdf",
              "URDF of one Zumo 32U4 robot (tracks, skirt, Pixy camera, marker and sensor frames), "
              "shared by every robot",
              ZT_FIELD(robots.urdf)));
  t.push_back(
      skirtPathKey("robots.skirt",
                   "SKIRT.yaml (zumotwin skirt) whose skirt replaces the robot URDF's skirt link "
                   "(collision and visuals; mass properties stay the URDF's) and whose friction "
                   "replaces physics.skirt_friction and physics.skirt_skirt_friction; \"\" = the "
                   "URDF's own skirt",
                   ZT_FIELD(robots.skirt)));
  t.push_back(posesKey(
      "robots.poses",
      "Start pose [x, y, yaw] of each robot in the arena frame, one per robot; an empty list "
      "places them at random without overlap, from trial.seed",
      ZT_FIELD(robots.poses), false));
  t.push_back(numberKey(
      "robots.min_wall_distance", "m",
      "Random placement keeps each robot's footprint at least this far from the arena edge",
      ZT_FIELD(robots.min_wall_distance), atLeast(0)));
  t.push_back(numberKey(
      "robots.control_rate", "Hz",
      "Controller ticks per second (the Pixy camera's frame rate); physics.rate must be a whole "
      "multiple of it",
      ZT_FIELD(robots.control_rate), above(0)));
  t.push_back(controllerMapKey());
  t.push_back(controllerTypeKey());
  t.push_back(
      controllerKey("left", "setSpeeds",
                    "left track command in Zumo32U4Motors::setSpeeds units (400 = full forward)",
                    &ConstantParams::left, speed));
  t.push_back(
      controllerKey("right", "setSpeeds",
                    "right track command in Zumo32U4Motors::setSpeeds units (400 = full forward)",
                    &ConstantParams::right, speed));
  t.push_back(stepsKey());
  t.push_back(controllerKey("cruise", "setSpeeds",
                            "forward command on both tracks while the way ahead is clear",
                            &WanderParams::cruise, speed));
  t.push_back(controllerKey("turn", "setSpeeds",
                            "command magnitude on each track (opposite signs) while spinning away",
                            &WanderParams::turn, closed(0, kMaxSpeed)));
  t.push_back(
      controllerKey("obstacle_level", "counts",
                    "front proximity reading (0..6 counts) at or above which the robot turns away",
                    &WanderParams::obstacle_level, closed(0, 6)));
  t.push_back(controllerKey(
      "turn_min", "s",
      "shortest turn-away; each turn lasts a random time between turn_min and turn_max",
      &WanderParams::turn_min, above(0)));
  t.push_back(controllerKey(
      "turn_max", "s",
      "longest turn-away; each turn lasts a random time between turn_min and turn_max",
      &WanderParams::turn_max, above(0)));
  t.push_back(controllerKey(
      "random_turn_rate", "1/s",
      "rate of spontaneous turns in open space (Poisson process); 0 = turn only at obstacles",
      &WanderParams::random_turn_rate, atLeast(0)));
  t.push_back(controllerKey(
      "puck_mask", "bits",
      "PUCK_MASK: orderings (bits 0..5 of Algorithm 1) in which a puck seen on the left "
      "makes the robot veer left to gather it",
      &Oc2Params::puck_mask, closed(0, 63)));
  t.push_back(
      controllerKey("align_mask", "bits",
                    "ALIGN_MASK: orderings in which the robot veers left to align with the field",
                    &Oc2Params::align_mask, closed(0, 63)));
  t.push_back(controllerKey("v_max", "m/s", "forward speed of the veer actions", &Oc2Params::v_max,
                            above(0)));
  t.push_back(controllerKey("omega_max", "rad/s", "turn rate of the veer actions",
                            &Oc2Params::omega_max, above(0)));
  t.push_back(controllerKey("slow_fraction", "-",
                            "share of v_max for the 'go slowly forwards' fallback",
                            &Oc2Params::slow_fraction, closed(0, 1)));
  t.push_back(
      controllerKey("black_threshold", "-",
                    "calibrated field value (0..1) below which R 'indicates black' (the goal band)",
                    &Oc2Params::black_threshold, closed(0, 1)));
  t.push_back(controllerKeyAt<Oc2Params>(
      "simulator_goal_rule", "-",
      "replace line 17 (R black and C >= L) by the 2D simulator's rule (C black -> veer left)",
      [](Oc2Params& p) -> bool& { return p.simulator_goal_rule; }, Range{}));
  t.push_back(controllerKeyAt<Oc2Params>(
      "black_from_current_right", "-",
      "line 17 tests the right outer sensor as read this tick, not the queued R, for 'R "
      "indicates black' (the order still uses the queued R; false: the queued R; unused with "
      "simulator_goal_rule)",
      [](Oc2Params& p) -> bool& { return p.black_from_current_right; }, Range{}));
  t.push_back(controllerKeyAt<Oc2Params>(
      "recovery", "-", "run Algorithm 1's recovery (lines 1-4)",
      [](Oc2Params& p) -> bool& { return p.recovery; }, Range{}));
  t.push_back(controllerKey(
      "recovery_window", "s",
      "recovery starts when no field reading moved more than recovery_change over this window",
      &Oc2Params::recovery_window, above(0)));
  t.push_back(controllerKey("recovery_change", "-",
                            "calibrated change (max - min) that counts as moving",
                            &Oc2Params::recovery_change, atLeast(0)));
  t.push_back(controllerKey("recovery_duration", "s", "how long a recovery reverses",
                            &Oc2Params::recovery_duration, above(0)));
  t.push_back(controllerKey("recovery_speed_min", "m/s",
                            "smallest reverse speed of a recovery (uniform draw)",
                            &Oc2Params::recovery_speed_min, atLeast(0)));
  t.push_back(controllerKey("recovery_speed_max", "m/s",
                            "largest reverse speed of a recovery (uniform draw)",
                            &Oc2Params::recovery_speed_max, atLeast(0)));
  t.push_back(controllerKey("recovery_omega_min", "rad/s",
                            "smallest turn rate of a recovery (uniform draw)",
                            &Oc2Params::recovery_omega_min, Range{}));
  t.push_back(controllerKey("recovery_omega_max", "rad/s",
                            "largest turn rate of a recovery (uniform draw)",
                            &Oc2Params::recovery_omega_max, Range{}));
  t.push_back(controllerKeyAt<Oc2Params>(
      "gauge", "m", "firmware's track centre-to-centre distance for (v, omega) -> setSpeeds",
      [](Oc2Params& p) -> double& { return p.drive.gauge; }, above(0)));
  t.push_back(controllerKeyAt<Oc2Params>(
      "steering_efficiency", "-", "firmware's share of the track speed difference that becomes yaw",
      [](Oc2Params& p) -> double& { return p.drive.steering_efficiency; },
      Range{0, 1, true, false, {}}));
  t.push_back(controllerKeyAt<Oc2Params>(
      "full_speed", "m/s", "firmware's belt speed at setSpeeds +-400",
      [](Oc2Params& p) -> double& { return p.drive.full_speed; }, above(0)));
  t.push_back(numberKey(
      "robots.motor.gear_ratio", "-",
      "Nominal gearbox ratio (:1) of the Pololu HP micro metal gearmotors: 50, 75 or 100; sets "
      "free_speed and stall_force when those are 0",
      ZT_FIELD(robots.motor.gear_ratio), oneOf({50, 75, 100})));
  t.push_back(numberKey(
      "robots.motor.free_speed", "m/s",
      "Track belt speed at full duty with no load; 0 = derived from robots.motor.gear_ratio",
      ZT_FIELD(robots.motor.free_speed), atLeast(0)));
  t.push_back(numberKey("robots.motor.stall_force", "N",
                        "Force per track at full duty with the motor stalled; 0 = derived from "
                        "robots.motor.gear_ratio",
                        ZT_FIELD(robots.motor.stall_force), atLeast(0)));
  t.push_back(numberKey("robots.motor.time_constant", "s",
                        "First-order lag of the belt speed after a step in duty, without load",
                        ZT_FIELD(robots.motor.time_constant), above(0)));
  t.push_back(numberKey("robots.drive.track_friction", "-",
                        "Coulomb friction coefficient of the silicone tracks on the screen film",
                        ZT_FIELD(robots.drive.track_friction), atLeast(0)));
  t.push_back(numberKey(
      "robots.drive.steering_efficiency", "-",
      "Share (0..1] of the left/right track speed difference that becomes yaw rate; the rest "
      "is lost to track slip",
      ZT_FIELD(robots.drive.steering_efficiency), openClosed(0, 1)));
  t.push_back(
      numberKey("robots.drive.sprocket_radius", "m",
                "Effective drive sprocket radius that converts belt speed into encoder counts",
                ZT_FIELD(robots.drive.sprocket_radius), above(0)));

  t.push_back(namesKey(
      "robots.phototransistors.sensors",
      "Robot URDF frames (z toward the screen) of the four phototransistors, left to right: L "
      "(outer left), the two middle ones averaged into C, R (outer right)",
      ZT_FIELD(robots.phototransistors.sensors), 4));
  t.push_back(numberKey("robots.phototransistors.half_angle", "rad",
                        "Acceptance half-angle of each phototransistor's cone of view",
                        ZT_FIELD(robots.phototransistors.half_angle),
                        Range{0, 1.5707963267948966, true, true, {}}));
  t.push_back(
      numberKey("robots.phototransistors.rays", "-",
                "Cosine-weighted directions (a fixed spiral pattern) sampled in each sensor's cone",
                ZT_FIELD(robots.phototransistors.rays), closed(1, 1024)));
  t.push_back(numberKey("robots.phototransistors.responsivity", "A/lx",
                        "Photocurrent per lux of illuminance on the phototransistor",
                        ZT_FIELD(robots.phototransistors.responsivity), above(0)));
  t.push_back(numberKey("robots.phototransistors.capacitance", "F",
                        "Capacitor the photocurrent discharges in the RC read",
                        ZT_FIELD(robots.phototransistors.capacitance), above(0)));
  t.push_back(numberKey("robots.phototransistors.voltage_swing", "V",
                        "Voltage the capacitor discharges before the pin reads low (V_dd - V_IL)",
                        ZT_FIELD(robots.phototransistors.voltage_swing), above(0)));
  t.push_back(numberKey(
      "robots.phototransistors.timeout", "s",
      "Read timeout: a darker sensor reports this (Zumo32U4LineSensors: 2000 us); at most "
      "0.065535 s (a uint16 in us)",
      ZT_FIELD(robots.phototransistors.timeout), openClosed(0, 0.065535)));
  t.push_back(numberKey(
      "robots.phototransistors.noise", "s",
      "Standard deviation of the Gaussian noise on each read time, seeded per robot and sensor",
      ZT_FIELD(robots.phototransistors.noise), atLeast(0)));
  t.push_back(numberKey(
      "robots.phototransistors.queue_length", "ticks",
      "Control ticks by which L and R lag (a fixed-length queue standing in for sensors further "
      "back); 0 = no delay",
      ZT_FIELD(robots.phototransistors.queue_length), closed(0, 10000)));

  t.push_back(numberKey("pucks.count", "-", "Number of pucks (LEGO bricks) in the arena",
                        ZT_FIELD(pucks.count), atLeast(0)));
  t.push_back(
      pathKey("pucks.urdf", "URDF of one puck, shared by every puck", ZT_FIELD(pucks.urdf)));
  t.push_back(
      posesKey("pucks.poses",
               "Start pose of each puck in the arena frame, [x, y] (yaw 0) or [x, y, yaw], one per "
               "puck; an empty list places them at random without overlap, from trial.seed",
               ZT_FIELD(pucks.poses), true));
  t.push_back(numberKey(
      "pucks.min_wall_distance", "m",
      "Random placement keeps each puck at least this far from the arena edge (paper IV-B: "
      "items at least 5 cm from the boundary)",
      ZT_FIELD(pucks.min_wall_distance), atLeast(0)));

  t.push_back(
      numberKey("trial.duration", "s",
                "Simulated length of one trial (paper IV-B: hardware trials last 4 minutes)",
                ZT_FIELD(trial.duration), above(0)));
  t.push_back(numberKey(
      "trial.seed", "-",
      "Experiment seed: every random stream (placement, noise, controllers) is derived from "
      "it, the trial index and the robot",
      ZT_FIELD(trial.seed), anyValue()));
  t.push_back(
      numberKey("trial.index", "-",
                "Number of this trial within an experiment, mixed into every derived seed so that "
                "trials differ",
                ZT_FIELD(trial.index), anyValue()));
  t.push_back(numberKey(
      "trial.reposition_pucks_at", "s",
      "Time at which every puck is moved to a fresh seeded random place without overlap (the "
      "paper's perturbation study: its step 2500 = 50 s at one step per 50 Hz tick); 0 = never",
      ZT_FIELD(trial.reposition_pucks_at), atLeast(0)));
  t.push_back(numberKey("trial.record_rate", "Hz",
                        "Rows per body per second written to trace.csv; 0 = no trace",
                        ZT_FIELD(trial.record_rate), atLeast(0)));
  t.push_back(boolKey("trial.control_log",
                      "Write control.csv: per robot and control tick, the readings its controller "
                      "got (L, C, R, Pixy flags), the OC2 branch taken and the setSpeeds sent; "
                      "the field sensors and the Pixy are then read even for a controller that "
                      "reads neither (wander, constant, scripted), which costs time but moves "
                      "nothing",
                      ZT_FIELD(trial.control_log)));
  t.push_back(numberKey("trial.metric_rate", "Hz",
                        "Rows per second of metrics.csv (pucks on the goal of arena.eval)",
                        ZT_FIELD(trial.metric_rate), above(0)));
  t.push_back(
      numberKey("trial.stuck_contact_time", "s",
                "Two robots touching each other for longer than this count as one stuck event",
                ZT_FIELD(trial.stuck_contact_time), above(0)));
  t.push_back(numberKey("trial.stuck_contact_gap", "s",
                        "A break in a robot pair's contact up to this long does not end its run of "
                        "contact (robots shoving each other bounce apart for a tick or two)",
                        ZT_FIELD(trial.stuck_contact_gap), atLeast(0)));

  t.push_back(numberKey("physics.rate", "Hz",
                        "Fixed physics step rate; a trial takes a whole number of steps",
                        ZT_FIELD(physics.rate), above(0)));
  t.push_back(numberKey(
      "physics.solver_iterations", "-",
      "Bullet constraint solver iterations per step; more gives stiffer contacts and costs time",
      ZT_FIELD(physics.solver_iterations), atLeast(1)));
  t.push_back(numberKey("physics.contact_erp", "-",
                        "Share of a contact's penetration removed per step by the split-impulse "
                        "pass (Bullet m_erp2); 1 removes it all, without adding velocity",
                        ZT_FIELD(physics.contact_erp), closed(0, 1)));
  t.push_back(numberKey("physics.warmstart_factor", "-",
                        "Share of each contact's last-step impulse the solver starts from (Bullet "
                        "m_warmstartingFactor); 1 carries it over whole",
                        ZT_FIELD(physics.warmstart_factor), closed(0, 1)));
  t.push_back(numberKey("physics.puck_friction", "-",
                        "Friction coefficient of a puck (ABS) on the screen film",
                        ZT_FIELD(physics.puck_friction), atLeast(0)));
  t.push_back(numberKey("physics.puck_puck_friction", "-", "Friction coefficient between two pucks",
                        ZT_FIELD(physics.puck_puck_friction), atLeast(0)));
  t.push_back(
      numberKey("physics.skirt_friction", "-",
                "Friction coefficient of a robot's foam-board skirt against pucks and tracks",
                ZT_FIELD(physics.skirt_friction), atLeast(0)));
  t.push_back(numberKey("physics.skirt_skirt_friction", "-",
                        "Friction coefficient between the foam-board skirts of two robots",
                        ZT_FIELD(physics.skirt_skirt_friction), atLeast(0)));
  t.push_back(numberKey("physics.wall_friction", "-", "Friction coefficient of the arena walls",
                        ZT_FIELD(physics.wall_friction), atLeast(0)));
  t.push_back(numberKey("physics.restitution", "-",
                        "Coefficient of restitution of every contact: 0 = no bounce, 1 = elastic",
                        ZT_FIELD(physics.restitution), closed(0, 1)));
  t.push_back(numberKey(
      "physics.contact_breaking_threshold", "m",
      "Distance at which Bullet drops a persistent contact point (gContactBreakingThreshold)",
      ZT_FIELD(physics.contact_breaking_threshold), above(0)));
  t.push_back(
      numberKey("physics.broadphase_margin", "m",
                "Margin added around each body's bounding box in Bullet's broadphase (gDbvtMargin)",
                ZT_FIELD(physics.broadphase_margin), atLeast(0)));
  t.push_back(numberKey("physics.collision_margin", "m",
                        "Bullet collision margin of convex hulls and boxes",
                        ZT_FIELD(physics.collision_margin), atLeast(0)));
  t.push_back(numberKey(
      "physics.speculative_steps", "-",
      "Polyhedra that could meet within this many time steps, at their current velocities, get "
      "contact points before they touch, so that a fast approach stops at contact instead of "
      "overlapping; 0 = Bullet's SAT alone (contacts only once touching)",
      ZT_FIELD(physics.speculative_steps), atLeast(0)));
  t.push_back(numberKey("physics.max_contact_depth", "m",
                        "A contact point deeper than this is a collision-detection failure and is "
                        "dropped (counted as rejected_contacts in summary.json)",
                        ZT_FIELD(physics.max_contact_depth), above(0)));
  t.push_back(boolKey(
      "physics.sleeping",
      "Let resting bodies sleep (not simulated until touched): faster, and pucks at rest stay "
      "exactly still",
      ZT_FIELD(physics.sleeping)));

  t.push_back(choiceKey(
      "camera.mode",
      "How each robot's Pixy frame is made: geometric (puck and marker geometry projected "
      "through the lens, occlusion by ray queries; the default, being the fast path) or "
      "rendered (an OSMesa render segmented by the firmware's colour connected components "
      "with camera.signatures)",
      ZT_FIELD(camera.mode),
      std::vector<std::pair<std::string, CameraMode>>{{"geometric", CameraMode::Geometric},
                                                      {"rendered", CameraMode::Rendered}}));
  t.push_back(choiceKey(
      "camera.lens.model",
      "Pixy lens: equidistant (wide-angle fisheye, r = f theta, the robots' lens) or pinhole "
      "(the stock 75 x 47 deg lens)",
      ZT_FIELD(camera.lens.model),
      std::vector<std::pair<std::string, LensModel>>{{"equidistant", LensModel::Equidistant},
                                                     {"pinhole", LensModel::Pinhole}}));
  t.push_back(numberKey(
      "camera.lens.h_fov", "rad",
      "Full horizontal field of view across the 320 px image (110 deg, docs/hardware.md §8)",
      ZT_FIELD(camera.lens.h_fov), Range{0, 3.141592653589793, true, true, {}}));
  t.push_back(numberKey(
      "camera.lens.v_fov", "rad",
      "Full vertical field of view across the 200 px image, pinhole lens only (equidistant "
      "pixels are square); stock lens 47 deg",
      ZT_FIELD(camera.lens.v_fov), Range{0, 3.141592653589793, true, true, {}}));
  t.push_back(filePathKey(
      "camera.signatures",
      "Taught Pixy colour signatures (JSON, written by `zumotwin teach`), read in rendered "
      "mode; relative to the world file or the project root",
      "a JSON signature file", ZT_FIELD(camera.signatures)));
  t.push_back(numberKey("camera.puck_signature", "-", "Signature id (1..7) of the pucks",
                        ZT_FIELD(camera.puck_signature), closed(1, 7)));
  t.push_back(numberKey("camera.robot_signature", "-", "Signature id (1..7) of the robot marker",
                        ZT_FIELD(camera.robot_signature), closed(1, 7)));
  t.push_back(numberKey(
      "camera.puck_range", "m",
      "Puck blocks farther than this on the ground (robot centre to the block's bottom-centre "
      "ray on z = 0, as the robot estimates it) are ignored; default 420 px of the 2D "
      "simulator at 1.729 mm/px",
      ZT_FIELD(camera.puck_range), above(0)));
  t.push_back(numberKey(
      "camera.robot_range", "m",
      "Robot blocks farther than this on the ground (robot centre to the block centre's ray "
      "at the marker's height) are ignored; default 140 px of the 2D simulator at 1.729 mm/px "
      "(its robotViewRadius 100 px on the other robot's disc, radius 40 px)",
      ZT_FIELD(camera.robot_range), above(0)));
  t.push_back(numberKey(
      "camera.frame_rate", "Hz",
      "Pixy frames per second (colour connected components run at 50 Hz); frames are taken "
      "at control ticks, so at most robots.control_rate",
      ZT_FIELD(camera.frame_rate), above(0)));
  t.push_back(numberKey(
      "camera.latency", "s",
      "Capture-to-controller delay (frame time + transfer): the controller uses the newest "
      "frame captured at least this long ago",
      ZT_FIELD(camera.latency), atLeast(0)));
  t.push_back(numberKey(
      "camera.ccc.min_brightness", "-",
      "Pixy 'Min brightness' (fraction of full-scale R + G + B): darker pixels never match a "
      "signature",
      ZT_FIELD(camera.ccc.min_brightness), closed(0, 1)));
  t.push_back(numberKey("camera.ccc.min_block_area", "px",
                        "Pixy 'Min block area': smaller blobs are dropped",
                        ZT_FIELD(camera.ccc.min_block_area), atLeast(0)));
  t.push_back(numberKey(
      "camera.ccc.merge_distance", "px",
      "Same-signature boxes whose facing edges are this close merge (blobs.h MAX_MERGE_DIST)",
      ZT_FIELD(camera.ccc.merge_distance), atLeast(0)));
  t.push_back(numberKey("camera.ccc.run_merge_gap", "px",
                        "Hits of one signature at most this many columns apart join one run",
                        ZT_FIELD(camera.ccc.run_merge_gap), atLeast(1)));
  t.push_back(numberKey("camera.ccc.max_blocks", "-", "Pixy 'Max blocks' (clamped to 100)",
                        ZT_FIELD(camera.ccc.max_blocks), atLeast(0)));
  t.push_back(numberKey("camera.ccc.max_blocks_per_signature", "-",
                        "Pixy 'Max blocks per signature' (firmware constructor default 20)",
                        ZT_FIELD(camera.ccc.max_blocks_per_signature), atLeast(0)));
  t.push_back(boolKey("camera.ccc.drop_one_line_blobs",
                      "Drop blobs one or two rows tall, as the firmware's blobify() does",
                      ZT_FIELD(camera.ccc.drop_one_line_blobs)));
  t.push_back(numberKey(
      "camera.max_blocks_sent", "-",
      "Blocks the robot reads per frame (I2C at 100 kHz: about 8-10 per 20 ms frame); the rest "
      "of the frame's list, pucks first then robots, is lost",
      ZT_FIELD(camera.max_blocks_sent), atLeast(0)));
  t.push_back(numberKey(
      "camera.render.supersample", "-",
      "Rendered camera: render at N x 320 x 200 and average N x N squares (2 = the Pixy's "
      "640 x 400 sensor mode, whose 2 x 2 Bayer quads make one block-space pixel; ~1.5-1.8x the "
      "cost per frame)",
      ZT_FIELD(camera.render.supersample), closed(1, 4)));
  t.push_back(choiceKey(
      "camera.render.fisheye",
      "Rendered camera, wide-angle lens: direct (each vertex projected through the lens, meshes "
      "at a level of detail by camera.render.lod_angle; the default) or warp (one pinhole render "
      "resampled into the lens: the slower reference, src/render/README.md)",
      ZT_FIELD(camera.render.fisheye),
      std::vector<std::pair<std::string, FisheyeRendering>>{{"direct", FisheyeRendering::Direct},
                                                            {"warp", FisheyeRendering::Warp}}));
  t.push_back(numberKey(
      "camera.render.lod_angle", "rad",
      "Rendered camera, direct fisheye: longest angle a drawn edge may subtend from the camera "
      "(0.3 rad: edges within ~1 px of the lens's curves in the image corners)",
      ZT_FIELD(camera.render.lod_angle), closed(0.01, 1.0)));
  return t;
}

#undef ZT_FIELD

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
  } else if (key == std::string(kControllerPrefix) + "seed") {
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
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) {
      ctx.fail(prefix.empty() ? "file" : prefix,
               "a map whose keys are names, got a key that is " + shown(it->first));
    }
    const std::string& part = it->first.Scalar();
    const std::string name = prefix.empty() ? part : prefix + "." + part;
    if (part.empty() || part.find('.') != std::string::npos) {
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
      s += (s.empty() ? "" : ", ") + k.info.key.substr(std::string(kControllerPrefix).size());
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
