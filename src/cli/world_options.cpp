// The shared world option block (world_options.hpp).
#include "cli/world_options.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "description/profile.hpp"
#include "description/unknowns.hpp"

namespace zt::cli {
namespace {

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, end - start);
    if (!name.empty() && name != "all") out.push_back(name);
    start = end + 1;
  }
  return out;
}

// --randomize: the register's unknowns drawn for the trial (trial.seed, trial.index) that the
// world with `before` and `after` is, less the keys `after` names (--set keeps its values).
std::vector<desc::Override> drawn(const WorldOptions& o, const std::vector<desc::Override>& before,
                                  const std::vector<desc::Override>& after) {
  std::vector<desc::Unknown> picked = desc::selectUnknowns(
      desc::loadUnknowns(desc::defaultUnknownsFile()), splitNames(o.randomize), "--randomize");
  std::erase_if(picked, [&](const desc::Unknown& u) {
    return std::any_of(after.begin(), after.end(), [&](const desc::Override& s) {
      return s.key == u.key || s.key == u.mirror;
    });
  });
  std::vector<desc::Override> all = before;
  all.insert(all.end(), after.begin(), after.end());
  const desc::WorldDescription plain = desc::loadWorld(o.world, all);
  std::vector<desc::Override> out =
      desc::randomizedOverrides(picked, plain.trial.seed, plain.trial.index);
  for (desc::Override& d : out) d.source = "--randomize";
  return out;
}

}  // namespace

void checkProfileRanges(const std::vector<desc::Override>& profile) {
  if (profile.empty()) return;
  const std::vector<desc::Unknown> unknowns = desc::loadUnknowns(desc::defaultUnknownsFile());
  for (const desc::Override& o : profile) {
    const desc::Unknown* u = desc::findUnknown(unknowns, o.key);
    if (u == nullptr || desc::insideRange(*u, o.value)) continue;
    throw InputError(o.source, o.key,
                     "inside the register's range " + desc::describeRange(*u) +
                         " (worlds/calibration/unknowns.yaml), got " + o.value +
                         "; --allow-outside-range to use it anyway");
  }
}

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
  cmd->add_flag("--allow-outside-range", options.allow_outside_range,
                "Let the profile set unknowns outside their register ranges "
                "(worlds/calibration/unknowns.yaml)");
  options.randomize_flag =
      cmd->add_option("--randomize", options.randomize,
                      "Draw the register's unknowns from their ranges for this trial's seed and "
                      "index: all of them, or the keys and groups given (comma-separated); --set "
                      "keys keep their values")
          ->expected(0, 1);
}

std::vector<desc::Override> worldOverrides(const WorldOptions& options) {
  std::vector<desc::Override> out;
  if (!options.profile.empty()) out = desc::loadProfile(options.profile);
  if (!options.allow_outside_range) checkProfileRanges(out);
  std::vector<desc::Override> sets;
  for (const std::string& s : options.sets) sets.push_back(desc::parseOverride(s));
  if (options.seed) sets.push_back({"trial.seed", std::to_string(*options.seed)});
  if (options.randomize_flag != nullptr && options.randomize_flag->count() > 0) {
    const std::vector<desc::Override> d = drawn(options, out, sets);
    out.insert(out.end(), d.begin(), d.end());
  }
  out.insert(out.end(), sets.begin(), sets.end());
  return out;
}

desc::WorldDescription loadWorld(const WorldOptions& options,
                                 const std::vector<desc::Override>& after) {
  std::vector<desc::Override> overrides = worldOverrides(options);
  overrides.insert(overrides.end(), after.begin(), after.end());
  return desc::loadWorld(options.world, overrides);
}

}  // namespace zt::cli
