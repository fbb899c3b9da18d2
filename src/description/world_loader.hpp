#pragma once
// worlds/*.yaml (yaml-cpp) -> WorldDescription, with overrides (a profile's keys, then --set)
// applied to the YAML tree before it is validated. Unknown keys, wrong types and out-of-range
// values are InputErrors naming the file and the dotted key. The URDFs the world names are loaded
// too (urdf_loader.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "description/world_description.hpp"

namespace zt::desc {

struct Override {
  std::string key;    // dotted path, e.g. "robots.count"
  std::string value;  // parsed as YAML, e.g. "8", "[0.5, 0.4, 1.57]", "{type: constant, left: 200}"
  std::string source = "--set";  // what an error about it names: "--set" or a profile file
};

// "KEY=VALUE" as given to --set; throws InputError("--set", text, "KEY=VALUE").
Override parseOverride(const std::string& text);

// Overrides apply in order, except that robots.controller.type goes first: a type other than the
// tree's replaces robots.controller with that type's defaults, and the other robots.controller.*
// overrides then apply on top. An error about an overridden key names the override's source. URDF
// paths resolve relative to the world file (zt::resolvePath). A world's top-level `profile:` (a
// profile file, relative to the world) applies before every override.
WorldDescription loadWorld(const std::filesystem::path& file,
                           const std::vector<Override>& overrides = {});

}  // namespace zt::desc
