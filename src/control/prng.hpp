#pragma once
// The controllers' own random numbers: xorshift64* (Vigna 2016) on a splitmix64-scrambled seed.
// Hand-written and header-only so it runs on the robot; the output sequence is fixed by the seed
// alone, identical on every platform and compiler.
#include <cstdint>

namespace zt::ctl {

class Xorshift64Star {
 public:
  // Seed 0 is allowed: splitmix64 scrambles it, and a state that comes out 0 (which xorshift can
  // never leave) is replaced by a fixed nonzero constant.
  explicit Xorshift64Star(std::uint64_t seed) : state_(scramble(seed)) {
    if (state_ == 0) state_ = kZeroSeedState;
  }

  std::uint64_t next() {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return state_ * 0x2545F4914F6CDD1DULL;
  }

  // [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  static constexpr std::uint64_t kZeroSeedState = 0x9E3779B97F4A7C15ULL;

  // splitmix64 finaliser, so neighbouring seeds (1, 2, 3: robot indices) start far apart.
  static std::uint64_t scramble(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
  }

  std::uint64_t state_;
};

}  // namespace zt::ctl
