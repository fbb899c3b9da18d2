#pragma once
// Every world key with its unit, default and meaning: the single table `zumotwin list` prints and the
// loader validates against.
#include <string>
#include <vector>

namespace zt::desc {

struct KeyInfo {
  std::string key;            // dotted, e.g. "physics.rate"
  std::string type;           // "int", "float", "bool", "string", "list", "map"
  std::string unit;           // SI unit or "-"
  std::string default_value;  // as YAML text
  std::string meaning;        // one line
};

const std::vector<KeyInfo>& worldKeys();

}  // namespace zt::desc
