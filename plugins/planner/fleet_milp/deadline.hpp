#pragma once
// The planner's wall clock (header only).

#include <chrono>

namespace vertisim::plugins::planner {

using Clock = std::chrono::steady_clock;

// Wall-clock seconds from t0 to now.
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace vertisim::plugins::planner
