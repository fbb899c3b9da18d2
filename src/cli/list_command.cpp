// `zumotwin list`: every world key with its type, unit, default and meaning, and which of them are
// unknowns of the register (worlds/calibration/unknowns.yaml: the group, or "-").
// `zumotwin list --unknowns`: the register alone, with each range.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.hpp"
#include "description/key_registry.hpp"
#include "description/unknowns.hpp"

namespace zt::cli {
namespace {

int listKeys(bool unknowns_only) {
  const std::filesystem::path file = desc::defaultUnknownsFile();
  const std::vector<desc::Unknown> unknowns =
      std::filesystem::exists(file) ? desc::loadUnknowns(file) : std::vector<desc::Unknown>{};
  if (unknowns_only) {
    std::printf("%-44s %-10s %-8s %-26s %s\n", "key", "group", "unit", "default", "range");
    for (const desc::Unknown& u : unknowns) {
      std::printf("%-44s %-10s %-8s %-26s %s\n", u.key.c_str(), u.group.c_str(), u.unit.c_str(),
                  u.value.c_str(), desc::describeRange(u).c_str());
    }
    return 0;
  }
  std::printf("%-38s %-7s %-8s %-26s %-10s %s\n", "key", "type", "unit", "default", "unknown",
              "meaning");
  for (const auto& k : desc::worldKeys()) {
    const desc::Unknown* u = desc::findUnknown(unknowns, k.key);
    std::printf("%-38s %-7s %-8s %-26s %-10s %s\n", k.key.c_str(), k.type.c_str(), k.unit.c_str(),
                k.default_value.c_str(), u ? u->group.c_str() : "-", k.meaning.c_str());
  }
  return 0;
}

}  // namespace

Command addListCommand(CLI::App& app) {
  auto unknowns_only = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "list", "Print every world key with its unit, default and meaning, and which are unknowns");
  cmd->add_flag("--unknowns", *unknowns_only,
                "Only the register of unknowns (worlds/calibration/unknowns.yaml) with its ranges");
  return {cmd, [unknowns_only] { return listKeys(*unknowns_only); }};
}

}  // namespace zt::cli
