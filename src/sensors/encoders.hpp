#pragma once
// Zumo32U4Encoders::getCountsLeft/Right(): the firmware keeps a 16-bit count that wraps.
#include <cstdint>

namespace zt::sensors {

inline std::int16_t encoderRegister(std::int64_t counts) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(counts & 0xFFFF));
}

}  // namespace zt::sensors
