#pragma once
// Private to description/: the kinds of world key (number, bool, path, choice, poses, ...) from
// which the section files keys_<section>.cpp build the key table, and one function per section.
// Each kind checks a YAML node, stores it in a WorldDescription field and formats it back.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "description/detail/key_table.hpp"

namespace zt::desc::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr int kMaxSpeed = 400;  // Zumo32U4Motors::setSpeeds limit

inline std::optional<long long> toInteger(const YAML::Node& n) {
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

inline std::optional<unsigned long long> toUnsigned(const YAML::Node& n) {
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

inline std::optional<double> toNumber(const YAML::Node& n) {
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

inline std::string plain(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return formatNumber(v);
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

inline Range anyValue() {
  return {};
}
inline Range atLeast(double lo) {
  return Range{lo, kInf, false, false, {}};
}
inline Range above(double lo) {
  return Range{lo, kInf, true, false, {}};
}
inline Range closed(double lo, double hi) {
  return Range{lo, hi, false, false, {}};
}
inline Range openClosed(double lo, double hi) {
  return Range{lo, hi, true, false, {}};
}
inline Range oneOf(std::vector<long long> values) {
  return Range{-kInf, kInf, false, false, std::move(values)};
}

template <class T>
inline constexpr bool kIsInteger = std::is_integral_v<T> && !std::is_same_v<T, bool>;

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
    return formatNumber(v);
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

inline std::string index(const std::string& key, std::size_t i) {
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
      out += (i ? ", [" : "[") + formatNumber(poses[i].x) + ", " + formatNumber(poses[i].y) + ", " +
             formatNumber(poses[i].yaw) + "]";
    }
    return out + "]";
  };
  return s;
}

inline constexpr const char* kControllerPrefix = "robots.controller.";

// A key's field of a (const or not) WorldDescription, e.g. ZT_FIELD(robots.count).
#define ZT_FIELD(path)   \
  [](auto& w) -> auto& { \
    return w.path;       \
  }

// The sections, each appending its keys to the table in `zumotwin list` order.
void addArenaKeys(std::vector<KeySpec>& t);
void addRobotKeys(std::vector<KeySpec>& t);  // robots.*, with robots.controller.* in its place
void addControllerKeys(std::vector<KeySpec>& t);
void addPuckKeys(std::vector<KeySpec>& t);
void addTrialKeys(std::vector<KeySpec>& t);
void addPhysicsKeys(std::vector<KeySpec>& t);
void addCameraKeys(std::vector<KeySpec>& t);

}  // namespace zt::desc::detail
