#pragma once
// worlds/line.yaml with the published profile (worlds/profiles/published.yaml). The world file
// names the calibrated profile, the default trial's; the unit and scenario tests pin physics,
// sensors and the controller against the twin's documented defaults, so they say so.
#include <filesystem>
#include <vector>

#include "description/profile.hpp"
#include "description/world_loader.hpp"

namespace zt::test {

// The published profile's keys, then `overrides`. `root` is the source tree; tests run from it.
inline std::vector<desc::Override> withPublishedProfile(
    const std::vector<desc::Override>& overrides, const std::filesystem::path& root = "") {
  std::vector<desc::Override> all = desc::loadProfile(root / "worlds/profiles/published.yaml");
  all.insert(all.end(), overrides.begin(), overrides.end());
  return all;
}

inline desc::WorldDescription publishedLine(const std::vector<desc::Override>& overrides = {},
                                            const std::filesystem::path& root = "") {
  return desc::loadWorld(root / "worlds/line.yaml", withPublishedProfile(overrides, root));
}

}  // namespace zt::test
