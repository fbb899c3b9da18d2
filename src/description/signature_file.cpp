#include "description/signature_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <string>

#include "core/error.hpp"
#include "description/detail/yaml_file.hpp"

namespace zt::desc {
namespace {

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& expected) const {
    throw InputError(file, field, expected);
  }

  YAML::Node member(const YAML::Node& obj, const std::string& key, const std::string& at) const {
    const YAML::Node v = obj[key];
    if (!v) fail(at + key, "present");
    return v;
  }

  float number(const YAML::Node& obj, const std::string& key, const std::string& at) const {
    const YAML::Node v = member(obj, key, at);
    try {
      if (v.IsScalar()) return v.as<float>();
    } catch (const YAML::BadConversion&) {
    }
    fail(at + key, "a number");
  }

  int id(const YAML::Node& obj, const std::string& at) const {
    const YAML::Node v = member(obj, "id", at);
    long long id = 0;
    try {
      id = v.IsScalar() ? v.as<long long>() : 0;
    } catch (const YAML::BadConversion&) {
    }
    if (id < 1 || id > vision::kNumSignatures) fail(at + "id", "an integer 1..7");
    return static_cast<int>(id);
  }

  vision::Signature signature(const YAML::Node& obj, const std::string& at) const {
    if (!obj.IsMap()) fail(at.substr(0, at.size() - 1), "an object");
    vision::Signature s;
    s.id = id(obj, at);
    s.u_min = number(obj, "u_min", at);
    s.u_max = number(obj, "u_max", at);
    s.v_min = number(obj, "v_min", at);
    s.v_max = number(obj, "v_max", at);
    if (obj["range"]) s.range = number(obj, "range", at);
    if (s.u_max < s.u_min) fail(at + "u_max", "a number >= u_min");
    if (s.v_max < s.v_min) fail(at + "v_max", "a number >= v_min");
    if (!(s.range >= 0.0f)) fail(at + "range", "a number >= 0");
    return s;
  }
};

// %.9g round-trips every float exactly.
std::string signatureText(const vision::Signature& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "{\"id\": %d, \"u_min\": %.9g, \"u_max\": %.9g, \"v_min\": %.9g, \"v_max\": %.9g, "
                "\"range\": %.9g}",
                s.id, static_cast<double>(s.u_min), static_cast<double>(s.u_max),
                static_cast<double>(s.v_min), static_cast<double>(s.v_max),
                static_cast<double>(s.range));
  return line;
}

}  // namespace

void saveSignatures(const std::filesystem::path& path, const std::vector<vision::Signature>& sigs) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string(), "file", "a writable path");
  out << "{\"signatures\": [";
  for (std::size_t i = 0; i < sigs.size(); ++i) {
    out << (i ? ",\n  " : "\n  ") << signatureText(sigs[i]);
  }
  out << "\n]}\n";
  if (!out) throw InputError(path.string(), "file", "a writable path");
}

std::vector<vision::Signature> loadSignatures(const std::filesystem::path& path) {
  const Reader r{path.string()};
  const YAML::Node doc = detail::readYamlFile(path, "JSON signature file");
  if (!doc.IsMap()) r.fail("json", "an object with a \"signatures\" array");
  const YAML::Node list = r.member(doc, "signatures", "");
  if (!list.IsSequence()) r.fail("signatures", "an array");
  std::vector<vision::Signature> sigs;
  std::set<int> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "signatures[" + std::to_string(i) + "].";
    const vision::Signature s = r.signature(list[i], at);
    if (!ids.insert(s.id).second) r.fail(at + "id", "an id no earlier signature uses");
    sigs.push_back(s);
  }
  return sigs;
}

}  // namespace zt::desc
