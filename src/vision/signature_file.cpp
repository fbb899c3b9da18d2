#include "vision/signature_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace zt::vision {

namespace {

using nlohmann::json;

struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& field, const std::string& expected) const {
    throw InputError(file, field, expected);
  }

  const json& member(const json& obj, const std::string& key, const std::string& at) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(at + key, "present");
    return *it;
  }

  float number(const json& obj, const std::string& key, const std::string& at) const {
    const json& v = member(obj, key, at);
    if (!v.is_number()) fail(at + key, "a number");
    return v.get<float>();
  }

  int id(const json& obj, const std::string& at) const {
    const json& v = member(obj, "id", at);
    if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kNumSignatures) {
      fail(at + "id", "an integer 1..7");
    }
    return v.get<int>();
  }

  Signature signature(const json& obj, const std::string& at) const {
    if (!obj.is_object()) fail(at.substr(0, at.size() - 1), "an object");
    Signature s;
    s.id = id(obj, at);
    s.u_min = number(obj, "u_min", at);
    s.u_max = number(obj, "u_max", at);
    s.v_min = number(obj, "v_min", at);
    s.v_max = number(obj, "v_max", at);
    if (obj.contains("range")) s.range = number(obj, "range", at);
    if (s.u_max < s.u_min) fail(at + "u_max", "a number >= u_min");
    if (s.v_max < s.v_min) fail(at + "v_max", "a number >= v_min");
    if (!(s.range >= 0.0f)) fail(at + "range", "a number >= 0");
    return s;
  }
};

json parseFile(const Reader& r, const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) r.fail("file", "a readable file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::parse_error& e) {
    // nlohmann's message names the byte; keep it on one line after our prefix.
    r.fail("json", std::string("valid JSON (") + e.what() + ")");
  }
}

}  // namespace

void saveSignatures(const std::filesystem::path& path, const std::vector<Signature>& sigs) {
  json list = json::array();
  for (const Signature& s : sigs) {
    list.push_back(json{{"id", s.id},
                        {"u_min", s.u_min},
                        {"u_max", s.u_max},
                        {"v_min", s.v_min},
                        {"v_max", s.v_max},
                        {"range", s.range}});
  }
  std::ofstream out(path);
  if (!out) throw InputError(path.string(), "file", "a writable path");
  out << json{{"signatures", list}}.dump(2) << '\n';
  if (!out) throw InputError(path.string(), "file", "a writable path");
}

std::vector<Signature> loadSignatures(const std::filesystem::path& path) {
  const Reader r{path.string()};
  const json doc = parseFile(r, path);
  if (!doc.is_object()) r.fail("json", "an object with a \"signatures\" array");
  const json& list = r.member(doc, "signatures", "");
  if (!list.is_array()) r.fail("signatures", "an array");
  std::vector<Signature> sigs;
  std::set<int> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = "signatures[" + std::to_string(i) + "].";
    Signature s = r.signature(list[i], at);
    if (!ids.insert(s.id).second) r.fail(at + "id", "an id no earlier signature uses");
    sigs.push_back(s);
  }
  return sigs;
}

}  // namespace zt::vision
