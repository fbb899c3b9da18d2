#pragma once
// Private to description/: the one reader of YAML files, so every file the twin reads fails the
// same way when it cannot be opened or parsed.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace zt::desc::detail {

// The file's YAML tree. Throws InputError(<file>, "file", "a readable YAML <what> (<reason>)"),
// e.g. what = "world file"; the reason is yaml-cpp's message on one line.
YAML::Node readYamlFile(const std::filesystem::path& file, const std::string& what);

// A value as YAML text that parses back to the same node: plain scalars as written, quoted
// scalars double-quoted (so "8" stays a string), lists and maps in flow style.
std::string yamlText(const YAML::Node& node);

}  // namespace zt::desc::detail
