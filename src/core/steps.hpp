#pragma once
// The one conversion from times and rates to whole steps of a fixed-rate clock (physics steps at
// physics.rate, controller ticks at robots.control_rate). Rounds to the nearest step, so a
// duration or rate that is a whole number of steps in decimal (0.1 s at 1 kHz is 99.999... steps
// in binary) counts the steps it names.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace zt {

// Steps of a clock ticking at rate_hz (Hz) that fit in `seconds` (s): round(seconds * rate_hz).
inline std::int64_t stepsIn(double seconds, double rate_hz) {
  return std::llround(seconds * rate_hz);
}

// Steps of a clock at clock_hz (Hz) between two events at event_hz (Hz): round(clock / event), at
// least 1, so an event faster than the clock happens every step.
inline std::int64_t stepsPerEvent(double clock_hz, double event_hz) {
  return std::max<std::int64_t>(1, std::llround(clock_hz / event_hz));
}

}  // namespace zt
