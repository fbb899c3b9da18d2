#include "description/unknowns.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/rng.hpp"
#include "description/detail/yaml_file.hpp"

namespace zt::desc {
namespace {

const std::vector<std::string> kKinds{"real", "int", "choice"};
const std::vector<std::string> kGroups{"controller", "camera", "field",
                                       "physics",    "noise",  "geometry"};

bool parseNumber(const std::string& text, double& out) {
  std::string s = text;
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  while (!s.empty() && s.back() == ' ') s.pop_back();
  if (!s.empty() && s.front() == '+') s.erase(s.begin());
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

std::string text(const YAML::Node& n) {
  return n.IsScalar() ? n.Scalar() : YAML::Dump(n);
}

// The same scalar whatever its spelling: numbers by value, true/True/TRUE alike.
bool sameScalar(const std::string& a, const std::string& b) {
  double x = 0.0, y = 0.0;
  if (parseNumber(a, x) && parseNumber(b, y)) return x == y;
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  return lower(a) == lower(b);
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::filesystem::path defaultUnknownsFile() {
  return sourceRoot() / "worlds" / "calibration" / "unknowns.yaml";
}

std::vector<Unknown> loadUnknowns(const std::filesystem::path& file) {
  const std::string name = file.string();
  const YAML::Node root = detail::readYamlFile(file, "register of unknowns");
  if (!root.IsMap() || !root["unknowns"] || !root["unknowns"].IsSequence())
    throw InputError(name, "unknowns", "a top-level list `unknowns:`");
  std::vector<Unknown> out;
  const YAML::Node list = root["unknowns"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string at = "unknowns[" + std::to_string(i) + "]";
    auto field = [&](const char* f) -> YAML::Node {
      if (!e.IsMap() || !e[f]) throw InputError(name, at + "." + f, "missing");
      return e[f];
    };
    Unknown u;
    u.key = text(field("key"));
    u.unit = text(field("unit"));
    u.kind = text(field("kind"));
    u.group = text(field("group"));
    u.value = text(field("value"));
    if (std::find(kKinds.begin(), kKinds.end(), u.kind) == kKinds.end())
      throw InputError(name, at + ".kind", "real, int or choice, got " + u.kind);
    if (std::find(kGroups.begin(), kGroups.end(), u.group) == kGroups.end())
      throw InputError(name, at + ".group", "a group of the register, got " + u.group);
    if (u.kind == "choice") {
      const YAML::Node c = field("choices");
      if (!c.IsSequence() || c.size() < 2)
        throw InputError(name, at + ".choices", "a list of at least two values");
      for (const YAML::Node& v : c) u.choices.push_back(text(v));
    } else {
      const YAML::Node r = field("range");
      if (!r.IsSequence() || r.size() != 2 || !parseNumber(text(r[0]), u.lo) ||
          !parseNumber(text(r[1]), u.hi) || !(u.lo < u.hi))
        throw InputError(name, at + ".range", "[lo, hi] with lo < hi");
    }
    if (e["mirror"]) u.mirror = text(e["mirror"]);
    out.push_back(std::move(u));
  }
  return out;
}

const Unknown* findUnknown(const std::vector<Unknown>& unknowns, const std::string& key) {
  for (const Unknown& u : unknowns)
    if (u.key == key) return &u;
  return nullptr;
}

bool insideRange(const Unknown& u, const std::string& value) {
  if (u.kind == "choice") {
    return std::any_of(u.choices.begin(), u.choices.end(),
                       [&](const std::string& c) { return sameScalar(c, value); });
  }
  double v = 0.0;
  if (!parseNumber(value, v)) return false;
  if (u.kind == "int" && v != std::floor(v)) return false;
  return v >= u.lo && v <= u.hi;
}

std::string describeRange(const Unknown& u) {
  if (u.kind == "choice") {
    std::string s = "one of";
    for (std::size_t i = 0; i < u.choices.size(); ++i) {
      s += i ? ", " : " ";
      s += u.choices[i];
    }
    return s;
  }
  std::string s = "[";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g, %g", u.lo, u.hi);
  s += buf;
  s += "]";
  if (u.unit != "-") {
    s += ' ';
    s += u.unit;
  }
  return s;
}

std::vector<Unknown> selectUnknowns(const std::vector<Unknown>& unknowns,
                                    const std::vector<std::string>& names,
                                    const std::string& source) {
  if (names.empty()) return unknowns;
  std::vector<Unknown> out;
  for (const std::string& n : names) {
    bool hit = false;
    for (const Unknown& u : unknowns) {
      if (u.key != n && u.group != n) continue;
      hit = true;
      if (!findUnknown(out, u.key)) out.push_back(u);
    }
    if (!hit) {
      throw InputError(source, n,
                       "a key or a group (controller, camera, field, physics, noise, geometry) "
                       "of the register of unknowns");
    }
  }
  return out;
}

std::vector<Override> randomizedOverrides(const std::vector<Unknown>& unknowns,
                                          std::uint64_t seed, std::uint64_t trial) {
  std::vector<Override> out;
  for (const Unknown& u : unknowns) {
    Rng rng(deriveSeed(seed, trial, kNoRobot, "randomize:" + u.key));
    const double x = rng.uniform();
    std::string value;
    double v = 0.0;
    if (u.kind == "choice") {
      const auto n = u.choices.size();
      value = u.choices[std::min(static_cast<std::size_t>(x * static_cast<double>(n)), n - 1)];
    } else if (u.kind == "int") {
      const auto lo = static_cast<long long>(u.lo), hi = static_cast<long long>(u.hi);
      const long long k =
          std::min(lo + static_cast<long long>(x * static_cast<double>(hi - lo + 1)), hi);
      v = static_cast<double>(k);
      value = std::to_string(k);
    } else {
      v = u.lo + x * (u.hi - u.lo);
      value = number(v);
    }
    out.push_back({u.key, value});
    if (!u.mirror.empty()) out.push_back({u.mirror, number(-v)});
  }
  return out;
}

}  // namespace zt::desc
