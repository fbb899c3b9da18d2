#pragma once
// Every world key with its unit, default and meaning: the single table `zumotwin list` prints and
// the loader validates against.
#include <string>
#include <utility>
#include <vector>

namespace zt::desc {

struct WorldDescription;

struct KeyInfo {
  std::string key;            // dotted, e.g. "physics.rate"
  std::string type;           // "int", "float", "bool", "string", "list", "map"
  std::string unit;           // SI unit or "-"
  std::string default_value;  // as YAML text
  std::string meaning;        // one line
};

const std::vector<KeyInfo>& worldKeys();

// Every key of worldKeys() with its value in `world` as YAML text, in the same order: what a trial
// actually ran with (defaults, file and --set merged). Each value reads back through --set
// unchanged.
std::vector<std::pair<std::string, std::string>> worldValues(const WorldDescription& world);

}  // namespace zt::desc
