#pragma once
// The one option block of every command that takes a world: WORLD [--seed N] [--set KEY=VALUE ...]
// [--profile FILE]. The world is its file plus overlays in order: the profile's keys, then each
// --set, then --seed (trial.seed), then what the command itself fixes (e.g. camera.mode).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "description/world_loader.hpp"

namespace zt::cli {

struct WorldOptions {
  std::string world;                  // the world file
  std::optional<std::uint64_t> seed;  // trial.seed
  std::vector<std::string> sets;      // KEY=VALUE, VALUE parsed as YAML
  std::string profile;                // profile file; "" = none
};

// How the world file is given: a required positional WORLD, or `--world FILE` whose default is
// what `options.world` holds.
enum class WorldArg { kPositional, kFlag };

// Declares the block on `cmd`, storing into `options` (which must outlive parsing).
void addWorldOptions(CLI::App* cmd, WorldOptions& options, WorldArg arg = WorldArg::kPositional,
                     const std::string& world_help = "World file (worlds/*.yaml)");

// The overrides the block stands for, in the order they apply (the profile is read here).
std::vector<desc::Override> worldOverrides(const WorldOptions& options);

// The world with the block's overrides and then `after` (what the command fixes) applied.
desc::WorldDescription loadWorld(const WorldOptions& options,
                                 const std::vector<desc::Override>& after = {});

}  // namespace zt::cli
