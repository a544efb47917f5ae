#pragma once
// The planner's clocks (header only): the steady clock for measuring, and Deadline, the one
// moment a solve must end by, on a clock a test may replace (MilpOptions::clock).

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <utility>

namespace vertisim::plugins::planner {

using Clock = std::chrono::steady_clock;

// Wall-clock seconds from t0 to now.
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A moment on a monotonic clock counted in seconds. Copies share the clock (a clock that keeps
// state, as tests use, keeps it behind a pointer). Cheap to copy and to ask.
class Deadline {
 public:
  using Now = std::function<double()>;  // seconds on a monotonic clock, any origin

  // `seconds` (>= 0) from now on `now`, or on the steady clock when `now` is empty.
  explicit Deadline(double seconds, Now now = {}) : now_(std::move(now)) {
    if (!now_) now_ = steady_now;
    at_ = now_() + seconds;
  }
  // A deadline that never passes.
  static Deadline never() { return Deadline(std::numeric_limits<double>::infinity()); }

  // Seconds left: <= 0 once passed, +inf for never().
  double remaining() const { return at_ - now_(); }
  bool passed() const { return remaining() <= 0.0; }
  // This deadline or `seconds` from now, whichever comes first (on the same clock).
  Deadline within(double seconds) const {
    Deadline d = *this;
    d.at_ = std::min(at_, now_() + seconds);
    return d;
  }
  // `seconds` after this deadline (on the same clock).
  Deadline later(double seconds) const {
    Deadline d = *this;
    d.at_ = at_ + seconds;
    return d;
  }

 private:
  static double steady_now() {
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
  }

  Now now_;
  double at_ = 0.0;
};

}  // namespace vertisim::plugins::planner
