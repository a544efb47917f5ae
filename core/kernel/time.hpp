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

/// The largest time to_ticks() represents exactly enough to round: 2^53 ticks (about 285 000
/// years); beyond it, and for infinities, to_ticks() saturates.
inline constexpr Tick kMaxTicks = Tick{1} << 53;

/// Converts a time or duration in seconds to ticks, rounding to the nearest tick (halfway cases
/// away from zero, as std::llround). Saturates at ±kMaxTicks beyond that range (so +inf and a
/// horizon of 1e300 s are "never", not undefined behaviour); NaN gives kMaxTicks.
inline Tick to_ticks(double seconds) {
  const double ms = seconds * static_cast<double>(kTicksPerSecond);
  if (!(ms < static_cast<double>(kMaxTicks))) return kMaxTicks;
  if (!(ms > -static_cast<double>(kMaxTicks))) return -kMaxTicks;
  return static_cast<Tick>(std::llround(ms));
}

/// Converts ticks to seconds. Exact for |ticks| < 2^53.
inline constexpr double to_seconds(Tick ticks) {
  return static_cast<double>(ticks) / static_cast<double>(kTicksPerSecond);
}

}  // namespace vertisim::kernel
