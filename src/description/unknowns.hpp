#pragma once
// The register of unknowns (worlds/calibration/unknowns.yaml; python/zumotwin/register.py is the
// full checker and the sampler of the studies): the world keys whose values neither the paper nor
// a datasheet fixes, each with its plausible range or set of alternatives. Used by `zumotwin list`
// (which keys are unknowns), by profiles (a value outside its range is an error unless allowed)
// and by domain randomisation (--randomize: every unknown drawn from its range per trial).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "description/world_loader.hpp"

namespace zt::desc {

struct Unknown {
  std::string key;
  std::string unit;
  std::string kind;   // real | int | choice
  std::string group;  // controller | camera | field | physics | noise | geometry
  double lo = 0.0;    // real and int: the range, inclusive
  double hi = 0.0;
  std::vector<std::string> choices;  // choice: the alternatives as YAML scalars
  std::string value;                 // today's default as YAML text
  std::string mirror;                // "" or a key set to minus this one's value
};

// worlds/calibration/unknowns.yaml in the source tree.
std::filesystem::path defaultUnknownsFile();

// The register's entries; InputError(file, "unknowns[i].field", ...) when a field is missing or
// malformed. Key existence and today's value are python/zumotwin/register.py's and the tests'.
std::vector<Unknown> loadUnknowns(const std::filesystem::path& file);

// The entry of `key`, or nullptr.
const Unknown* findUnknown(const std::vector<Unknown>& unknowns, const std::string& key);

// Whether a YAML value lies in the entry's range (or is one of its choices). `value` is YAML text
// as an Override carries it.
bool insideRange(const Unknown& u, const std::string& value);
// "[lo, hi]" or "one of a, b, c", for error messages.
std::string describeRange(const Unknown& u);

// The entries named by keys or group names; all of them for an empty list. InputError(source,
// name, ...) for a name that is neither.
std::vector<Unknown> selectUnknowns(const std::vector<Unknown>& unknowns,
                                    const std::vector<std::string>& names,
                                    const std::string& source);

// Domain randomisation: each entry's value for the trial with this trial.seed and trial.index,
// u = Rng(deriveSeed(seed, trial, kNoRobot, "randomize:<key>")).uniform() mapped onto the range
// (real: lo + u (hi - lo); int and choice: equal bins), and the mirror keys. A key's draw depends
// on nothing but (seed, trial, key) (register.py draw() gives the same numbers).
std::vector<Override> randomizedOverrides(const std::vector<Unknown>& unknowns,
                                          std::uint64_t seed, std::uint64_t trial);

}  // namespace zt::desc
