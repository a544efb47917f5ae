#include "kernel/random_streams.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

namespace vertisim::kernel {
namespace {

std::vector<std::uint64_t> draw(std::mt19937_64 engine, int n) {
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) out.push_back(engine());
  return out;
}

TEST(KernelRandomStreams, SameInputsGiveSameNumbers) {
  const RandomStreams a(42);
  const RandomStreams b(42);
  EXPECT_EQ(a.seed_for("demand"), b.seed_for("demand"));
  EXPECT_EQ(draw(a.engine("demand"), 100), draw(b.engine("demand"), 100));
  EXPECT_EQ(draw(a.engine("demand"), 100), draw(a.engine("demand"), 100));  // no hidden state
}

TEST(KernelRandomStreams, DifferentPurposeOrSeedGivesDifferentSequences) {
  const RandomStreams streams(42);
  EXPECT_NE(draw(streams.engine("demand"), 10), draw(streams.engine("service_times"), 10));
  EXPECT_NE(draw(streams.engine("plugin:wind.constant"), 10),
            draw(streams.engine("plugin:wind.constan"), 10));
  EXPECT_NE(streams.seed_for("demand"), RandomStreams(43).seed_for("demand"));
  EXPECT_NE(streams.seed_for(""), streams.seed_for("demand"));
}

TEST(KernelRandomStreams, StreamsDoNotShiftEachOther) {
  const RandomStreams streams(7);
  const auto alone = draw(streams.engine("demand"), 20);
  auto service = streams.engine("service_times");
  for (int i = 0; i < 1000; ++i) service();  // another stream draws a lot
  EXPECT_EQ(draw(streams.engine("demand"), 20), alone);
}

// Pinned values, computed independently of this code (reference FNV-1a, SplitMix64 and
// mt19937_64). A failure means the seeding changed and every recorded run would change with it.
TEST(KernelRandomStreams, KnownValuesAreStable) {
  EXPECT_EQ(RandomStreams::fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(RandomStreams::fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(RandomStreams::splitmix64(0), 16294208416658607535ULL);
  const RandomStreams streams(42);
  EXPECT_EQ(streams.seed_for("demand"), 9693770604295123808ULL);
  EXPECT_EQ(streams.seed_for("service_times"), 4426998636283647762ULL);
  EXPECT_EQ(draw(streams.engine("demand"), 3),
            (std::vector<std::uint64_t>{8338116439777007714ULL, 15292738538284592606ULL,
                                        683576641712381014ULL}));
  static_assert(RandomStreams(42).seed_for("demand") == 9693770604295123808ULL);
}

}  // namespace
}  // namespace vertisim::kernel
