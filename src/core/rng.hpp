#pragma once
// Seeded random streams. Every stream is keyed by (experiment seed, trial, robot, stream name), so
// adding a sensor or creating objects in another order never shifts another stream.
#include <cstdint>
#include <string_view>

namespace zt {

// Index used for streams that belong to no robot (placement, world-level noise).
inline constexpr std::int64_t kNoRobot = -1;

std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t trial, std::int64_t robot,
                         std::string_view stream);

// xoshiro256** (Blackman & Vigna): small, fast, and its output is identical on every platform,
// unlike std::uniform_real_distribution whose algorithm is implementation-defined.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  double uniform();                      // [0, 1)
  double uniform(double lo, double hi);  // [lo, hi)
  double normal();                       // standard normal (Box-Muller, no cached second value)

 private:
  std::uint64_t s_[4];
};

}  // namespace zt
