// Profile files -> overrides (profile.hpp). Validation is the world loader's: a profile's keys go
// through the same path as --set, only the source an error names differs.
#include "description/profile.hpp"

#include <set>
#include <string>

#include "core/error.hpp"
#include "description/detail/key_table.hpp"
#include "description/detail/yaml_file.hpp"

namespace zt::desc {
namespace {

// A key may be dotted (robots.motor.time_constant) or nest (robots: {motor: {...}}). A map below a
// section is more keys; anything else is one key's value. A section that is itself a key
// (robots.controller) is flattened too, so a profile naming robots.controller.gain changes that
// parameter and keeps the world's controller.
void flatten(const YAML::Node& map, const std::string& prefix, const std::string& file,
             std::set<std::string>& seen, std::vector<Override>& out) {
  for (const auto& kv : map) {
    const std::string where = prefix.empty() ? "file" : prefix;
    if (!kv.first.IsScalar() || kv.first.Scalar().empty())
      throw InputError(file, where, "a map whose keys are world keys (see `zumotwin list`)");
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap() && detail::isSection(key)) {
      flatten(kv.second, key, file, seen, out);
      continue;
    }
    if (!seen.insert(key).second) throw InputError(file, key, "a key given once, got it twice");
    out.push_back(Override{key, detail::yamlText(kv.second), file});
  }
}

}  // namespace

std::vector<Override> loadProfile(const std::filesystem::path& file) {
  const YAML::Node root = detail::readYamlFile(file, "profile");
  if (!root.IsNull() && !root.IsMap())
    throw InputError(file.string(), "file", "a YAML map of world keys to values");
  std::set<std::string> seen;
  std::vector<Override> out;
  if (root.IsMap()) flatten(root, "", file.string(), seen, out);
  return out;
}

}  // namespace zt::desc
