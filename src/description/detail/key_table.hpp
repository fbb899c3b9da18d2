#pragma once
// Private to description/ (included by its .cpp files only, never by a public header): the
// world-key table with the YAML setter and formatter of every key, and the context a setter reports
// errors in.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "description/key_registry.hpp"
#include "description/world_description.hpp"

namespace zt::desc::detail {

// Where a world value came from, so an error names the world file, "--set" or a profile file.
class ParseContext {
 public:
  // overrides: (dotted key, source) in the order they were applied.
  ParseContext(std::string file, std::vector<std::pair<std::string, std::string>> overrides);

  const std::string& file() const { return file_; }
  // The source of the last override at or above `key` (or the key an element like
  // "robots.poses[2]" belongs to); the world file when none is.
  const std::string& sourceOf(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

 private:
  std::string file_;
  std::vector<std::pair<std::string, std::string>> overrides_;
};

struct KeySpec {
  KeyInfo info;
  std::string
      controller;  // the controller type a robots.controller.* parameter belongs to, else ""
  std::function<void(const YAML::Node&, WorldDescription&, const ParseContext&)> apply;
  std::function<std::string(const WorldDescription&)> format;  // current value as YAML text
};

const std::vector<KeySpec>& keySpecs();
const KeySpec* findKeySpec(std::string_view key);
// A proper prefix of some key ("robots", "robots.motor"): a map of further keys.
bool isSection(std::string_view key);
// The `expected` text of an unknown-key error, with a hint for keys people try by mistake.
std::string unknownKeyExpected(const std::string& key);
// The entries of a YAML map as (dotted key, value), in file order; a null node has none. Keys must
// be plain names given once.
std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& map,
                                                        const std::string& prefix,
                                                        const ParseContext& ctx);

// Plain (unquoted) scalars only: "8" in quotes is a string, not a number.
bool plainScalar(const YAML::Node& n);
// What a YAML value is, for an error's "got ...": nothing, a list, a map, or the scalar (quoted if
// it was quoted).
std::string shown(const YAML::Node& n);

inline constexpr std::string_view kControllerKey = "robots.controller";
inline constexpr std::string_view kControllerTypeKey = "robots.controller.type";

// Controller type names in ControllerDef's alternative order: constant, scripted, wander.
const std::vector<std::string>& controllerTypes();
const std::string& controllerTypeName(const ControllerDef& def);
// The type a world runs when it names none: RobotsDef's default controller (wander).
const std::string& defaultControllerType();
// The default-constructed parameters of the named type; the name must be one of controllerTypes().
ControllerDef defaultController(const std::string& type);
// "constant, scripted, wander"
std::string joinedControllerTypes();
// The robots.controller.* parameter names of one type, e.g. "left, right".
std::string controllerKeyNames(const std::string& type);

// Shortest text that reads back as the same double, with ".0" when it would look like an integer.
std::string formatNumber(double v);

// Replaces line breaks in a third-party message so every error stays on one line.
std::string oneLine(std::string text);

// A YAML map key as text. A key that is a list, a map or null (`? [a]: 1`) names nothing: an
// InputError(file, field, ...) instead of yaml-cpp's conversion error.
std::string mapKey(const YAML::Node& key, const std::string& file, const std::string& field);

}  // namespace zt::desc::detail
