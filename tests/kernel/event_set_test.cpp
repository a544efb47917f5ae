#include "kernel/event_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

namespace vertisim::kernel {
namespace {

template <class Set>
class KernelEventSet : public ::testing::Test {};
using Sets = ::testing::Types<QuaternaryHeapEventSet, BinaryHeapEventSet>;
TYPED_TEST_SUITE(KernelEventSet, Sets);

template <class Set>
std::vector<std::uint64_t> drain(Set& set) {
  std::vector<std::uint64_t> order;
  while (!set.empty()) {
    order.push_back(set.top().sequence);
    set.pop();
  }
  return order;
}

TEST(KernelEventKey, OrdersByTimeThenPriorityThenSequence) {
  const EventKey base{10, 0, 5, 0};
  EXPECT_TRUE(fires_before(base, EventKey{11, -100, 0, 0}));  // time dominates
  EXPECT_TRUE(fires_before(EventKey{10, -1, 9, 0}, base));    // then smaller priority
  EXPECT_TRUE(fires_before(EventKey{10, 0, 4, 0}, base));     // then insertion order
  EXPECT_FALSE(fires_before(base, base));
  EXPECT_FALSE(fires_before(EventKey{10, 0, 5, 99}, base));  // slot is not part of the order
}

TYPED_TEST(KernelEventSet, PopsInKeyOrder) {
  TypeParam set;
  EXPECT_TRUE(set.empty());
  set.push({30, 0, 1, 0});
  set.push({10, 5, 2, 0});
  set.push({10, -5, 3, 0});
  set.push({10, 5, 4, 0});
  set.push({20, 0, 5, 0});
  EXPECT_EQ(set.size(), 5u);
  EXPECT_EQ(set.top().sequence, 3u);
  EXPECT_EQ(drain(set), (std::vector<std::uint64_t>{3, 2, 4, 5, 1}));
}

TYPED_TEST(KernelEventSet, ClearEmptiesAndTheSetStaysUsable) {
  TypeParam set;
  set.reserve(16);
  for (std::uint64_t s = 1; s <= 10; ++s) set.push({static_cast<Tick>(s % 3), 0, s, 0});
  set.clear();
  EXPECT_TRUE(set.empty());
  EXPECT_EQ(set.size(), 0u);
  set.push({7, 0, 11, 3});
  EXPECT_EQ(set.top().slot, 3u);
}

// Interleaved pushes and pops against a sorted reference, with many ties in time and priority.
TYPED_TEST(KernelEventSet, MatchesSortedReferenceUnderRandomInterleaving) {
  std::mt19937_64 rng(12345);
  TypeParam set;
  std::vector<EventKey> reference;
  std::uint64_t sequence = 1;
  Tick floor = 0;
  for (int round = 0; round < 20000; ++round) {
    if (reference.empty() || rng() % 3 != 0) {
      const EventKey key{floor + static_cast<Tick>(rng() % 50),
                         static_cast<std::int32_t>(rng() % 5) - 2, sequence++, 0};
      set.push(key);
      reference.push_back(key);
    } else {
      const auto first = std::min_element(reference.begin(), reference.end(), fires_before);
      ASSERT_EQ(set.top().sequence, first->sequence);
      floor = first->time;
      reference.erase(first);
      set.pop();
    }
    ASSERT_EQ(set.size(), reference.size());
  }
  std::sort(reference.begin(), reference.end(), fires_before);
  std::vector<std::uint64_t> expected;
  for (const EventKey& key : reference) expected.push_back(key.sequence);
  EXPECT_EQ(drain(set), expected);
}

}  // namespace
}  // namespace vertisim::kernel
