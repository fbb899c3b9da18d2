#pragma once
// A profile: a YAML file of world keys and values (e.g. the calibrated values of the choices the
// paper leaves open), applied to a world as an overlay after its file and before --set. Keys are
// dotted ("robots.motor.time_constant: 0.05") or nested maps, which are flattened to dotted keys.
#include <filesystem>
#include <vector>

#include "description/world_loader.hpp"

namespace zt::desc {

// The profile's keys as overrides in file order, each naming the profile as its source, so a bad
// key or value fails when the world loads as `zumotwin: <profile file>: <key>: ...`. Throws
// InputError(<profile file>, ...) when the file cannot be read or is not a map of keys.
std::vector<Override> loadProfile(const std::filesystem::path& file);

}  // namespace zt::desc
