#include "kernel/time.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace vertisim::kernel {
namespace {

TEST(KernelTime, OneTickIsOneMillisecond) {
  EXPECT_EQ(kTicksPerSecond, 1000);
  EXPECT_EQ(to_ticks(1.0), 1000);
  EXPECT_EQ(to_ticks(60.0), 60'000);
  EXPECT_DOUBLE_EQ(to_seconds(1500), 1.5);
  EXPECT_DOUBLE_EQ(to_seconds(-250), -0.25);
}

TEST(KernelTime, ToTicksRoundsToNearest) {
  EXPECT_EQ(to_ticks(1.2344), 1234);
  EXPECT_EQ(to_ticks(1.2346), 1235);
  EXPECT_EQ(to_ticks(0.0004), 0);
  EXPECT_EQ(to_ticks(-0.0004), 0);
  EXPECT_EQ(to_ticks(-1.2346), -1235);
  EXPECT_EQ(to_ticks(0.75e-3), 1);
}

TEST(KernelTime, RoundTripIsExactForWholeTicks) {
  for (Tick t : {Tick{0}, Tick{1}, Tick{-7}, Tick{86'400'000}, Tick{1} << 40}) {
    EXPECT_EQ(to_ticks(to_seconds(t)), t);
  }
}

// `--set horizon="1e300 s"` reached this cast: beyond 2^53 ticks (and for infinities) it
// saturates instead of being undefined behaviour.
TEST(KernelTime, ToTicksSaturatesBeyondItsRange) {
  EXPECT_EQ(to_ticks(1e300), kMaxTicks);
  EXPECT_EQ(to_ticks(-1e300), -kMaxTicks);
  EXPECT_EQ(to_ticks(std::numeric_limits<double>::infinity()), kMaxTicks);
  EXPECT_EQ(to_ticks(-std::numeric_limits<double>::infinity()), -kMaxTicks);
  EXPECT_EQ(to_ticks(std::numeric_limits<double>::quiet_NaN()), kMaxTicks);
  EXPECT_EQ(to_ticks(366.0 * 86400.0), Tick{31'622'400'000});  // the longest scenario horizon
}

}  // namespace
}  // namespace vertisim::kernel
