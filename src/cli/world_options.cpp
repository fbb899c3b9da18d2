// The shared world option block (world_options.hpp).
#include "cli/world_options.hpp"

#include "description/profile.hpp"

namespace zt::cli {

void addWorldOptions(CLI::App* cmd, WorldOptions& options, WorldArg arg,
                     const std::string& world_help) {
  if (arg == WorldArg::kPositional) {
    cmd->add_option("world", options.world, world_help)->required();
  } else {
    cmd->add_option("--world", options.world, world_help)->capture_default_str();
  }
  cmd->add_option("--seed", options.seed, "Trial seed (overrides trial.seed)");
  cmd->add_option("--set", options.sets,
                  "KEY=VALUE world override, VALUE parsed as YAML (repeatable; after --profile)");
  cmd->add_option("--profile", options.profile,
                  "YAML file of world keys and values applied before --set (e.g. calibrated "
                  "values)");
}

std::vector<desc::Override> worldOverrides(const WorldOptions& options) {
  std::vector<desc::Override> out;
  if (!options.profile.empty()) out = desc::loadProfile(options.profile);
  for (const std::string& s : options.sets) out.push_back(desc::parseOverride(s));
  if (options.seed) out.push_back({"trial.seed", std::to_string(*options.seed)});
  return out;
}

desc::WorldDescription loadWorld(const WorldOptions& options,
                                 const std::vector<desc::Override>& after) {
  std::vector<desc::Override> overrides = worldOverrides(options);
  overrides.insert(overrides.end(), after.begin(), after.end());
  return desc::loadWorld(options.world, overrides);
}

}  // namespace zt::cli
