#pragma once

// Simulation time of the event kernel.
//
// Physics (flight profiles, charge curves, wind) works in double SI seconds; the kernel works in
// integer ticks, so that event ordering is exact and runs are bit-for-bit repeatable (no rounding
// drift when times are summed). Convert at the boundary with to_ticks() / to_seconds().

#include <cmath>
#include <cstdint>

namespace vertisim::kernel {

/// Simulation time and durations in ticks. 1 tick = 1 millisecond.
using Tick = std::int64_t;

/// Number of ticks in one second.
inline constexpr Tick kTicksPerSecond = 1000;

/// Converts a time or duration in seconds to ticks, rounding to the nearest tick (halfway cases
/// away from zero, as std::llround). The result is unspecified if seconds is not finite or out of
/// the range of Tick.
inline Tick to_ticks(double seconds) {
  return static_cast<Tick>(std::llround(seconds * static_cast<double>(kTicksPerSecond)));
}

/// Converts ticks to seconds. Exact for |ticks| < 2^53.
inline constexpr double to_seconds(Tick ticks) {
  return static_cast<double>(ticks) / static_cast<double>(kTicksPerSecond);
}

}  // namespace vertisim::kernel
