#include "kernel/simulator.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vertisim::kernel {
namespace {

template <class Sim>
class KernelSimulator : public ::testing::Test {};
using Simulators =
    ::testing::Types<BasicSimulator<QuaternaryHeapEventSet>, BasicSimulator<BinaryHeapEventSet>>;
TYPED_TEST_SUITE(KernelSimulator, Simulators);

TYPED_TEST(KernelSimulator, OrdersByTimeThenPriorityThenInsertion) {
  TypeParam sim;
  std::vector<std::string> trace;
  auto log = [&trace](const char* what) { return [&trace, what] { trace.emplace_back(what); }; };
  sim.schedule_at(20, log("t20"));
  sim.schedule_at(10, log("t10 p0 first"));
  sim.schedule_at(10, log("t10 p1"), 1);
  sim.schedule_at(10, log("t10 p-1"), -1);
  sim.schedule_at(10, log("t10 p0 second"));
  sim.schedule_at(5, log("t5 p9"), 9);
  EXPECT_EQ(sim.pending(), 6u);
  EXPECT_EQ(sim.run(), 6u);
  EXPECT_EQ(trace, (std::vector<std::string>{"t5 p9", "t10 p-1", "t10 p0 first", "t10 p0 second",
                                             "t10 p1", "t20"}));
  EXPECT_EQ(sim.now(), 20);
  EXPECT_EQ(sim.executed(), 6u);
  EXPECT_EQ(sim.pending(), 0u);
}

TYPED_TEST(KernelSimulator, EqualTimeEventsRunInInsertionOrder) {
  TypeParam sim;
  std::vector<int> trace;
  for (int i = 0; i < 1000; ++i) sim.schedule_at(7, [&trace, i] { trace.push_back(i); });
  sim.run();
  ASSERT_EQ(trace.size(), 1000u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(trace[static_cast<std::size_t>(i)], i);
}

TYPED_TEST(KernelSimulator, ScheduleInIsRelativeToNow) {
  TypeParam sim;
  Tick seen = -1;
  sim.schedule_at(100, [&] { sim.schedule_in(25, [&] { seen = sim.now(); }); });
  sim.run();
  EXPECT_EQ(seen, 125);
}

TYPED_TEST(KernelSimulator, RejectsThePastNegativeDelaysAndEmptyCallbacks) {
  TypeParam sim;
  sim.run_until(50);
  EXPECT_THROW(sim.schedule_at(49, [] {}), std::invalid_argument);
  EXPECT_THROW(sim.schedule_in(-1, [] {}), std::invalid_argument);
  EXPECT_THROW(sim.schedule_at(60, Callback{}), std::invalid_argument);
  EXPECT_THROW(sim.schedule_in(std::numeric_limits<Tick>::max(), [] {}), std::invalid_argument);
  try {
    sim.schedule_at(10, [] {});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("before now()"), std::string::npos) << e.what();
  }
  EXPECT_EQ(sim.pending(), 0u);
  sim.schedule_at(50, [] {});  // now() itself is fine
  EXPECT_EQ(sim.pending(), 1u);
}

void free_function() {}

TYPED_TEST(KernelSimulator, AcceptsCallbacksFunctionObjectsAndFunctionPointers) {
  TypeParam sim;
  int calls = 0;
  Callback prepared = [&calls] { ++calls; };
  sim.schedule_at(1, std::move(prepared));    // a ready-made Callback
  sim.schedule_in(2, [&calls] { ++calls; });  // a lambda, built in place in the pool
  sim.schedule_in(3, &free_function);
  void (*null_function)() = nullptr;
  EXPECT_THROW(sim.schedule_in(4, null_function), std::invalid_argument);
  EXPECT_EQ(sim.pending(), 3u);
  EXPECT_EQ(sim.run(), 3u);
  EXPECT_EQ(calls, 2);
}

TYPED_TEST(KernelSimulator, CancelPendingEvent) {
  TypeParam sim;
  bool ran = false;
  const EventId id = sim.schedule_at(10, [&ran] { ran = true; });
  sim.schedule_at(20, [] {});
  EXPECT_TRUE(sim.is_pending(id));
  EXPECT_TRUE(sim.cancel(id));
  EXPECT_FALSE(sim.is_pending(id));
  EXPECT_EQ(sim.pending(), 1u);
  EXPECT_FALSE(sim.cancel(id));  // twice
  EXPECT_EQ(sim.run(), 1u);
  EXPECT_FALSE(ran);
  EXPECT_EQ(sim.now(), 20);
}

TYPED_TEST(KernelSimulator, CancelAfterRunAndUnknownIdsReturnFalse) {
  TypeParam sim;
  const EventId id = sim.schedule_at(1, [] {});
  sim.run();
  EXPECT_FALSE(sim.cancel(id));
  EXPECT_FALSE(sim.cancel(EventId{}));
  EXPECT_FALSE(sim.cancel(EventId{12345, 1}));
}

TYPED_TEST(KernelSimulator, StaleIdNeverCancelsAReusedSlot) {
  TypeParam sim;
  const EventId old_id = sim.schedule_at(1, [] {});
  sim.run();
  bool ran = false;
  const EventId new_id = sim.schedule_at(2, [&ran] { ran = true; });
  ASSERT_EQ(new_id.slot, old_id.slot);  // the pool reuses the freed slot
  EXPECT_NE(new_id, old_id);
  EXPECT_FALSE(sim.cancel(old_id));
  EXPECT_TRUE(sim.is_pending(new_id));
  sim.run();
  EXPECT_TRUE(ran);

  // Same after a cancel: the cancelled id must not reach the slot's next occupant.
  const EventId cancelled = sim.schedule_at(3, [] {});
  ASSERT_TRUE(sim.cancel(cancelled));
  const EventId reused = sim.schedule_at(3, [] {});
  ASSERT_EQ(reused.slot, cancelled.slot);
  EXPECT_FALSE(sim.cancel(cancelled));
  EXPECT_EQ(sim.run(), 1u);
}

struct LifeCounter {
  int* live;
  explicit LifeCounter(int* l) : live(l) { ++*live; }
  LifeCounter(LifeCounter&& o) noexcept : live(o.live) { ++*live; }
  ~LifeCounter() { --*live; }
  void operator()() const {}
};

TYPED_TEST(KernelSimulator, CancelAndClearDestroyCallablesAtOnce) {
  TypeParam sim;
  int live = 0;
  const EventId a = sim.schedule_at(5, LifeCounter(&live));
  sim.schedule_at(6, LifeCounter(&live));
  sim.schedule_at(7, LifeCounter(&live));
  EXPECT_EQ(live, 3);
  sim.cancel(a);
  EXPECT_EQ(live, 2);
  sim.clear();
  EXPECT_EQ(live, 0);
  EXPECT_EQ(sim.pending(), 0u);
  EXPECT_FALSE(sim.step());
  sim.step();
  EXPECT_EQ(sim.executed(), 0u);
  EXPECT_EQ(live, 0);
}

TYPED_TEST(KernelSimulator, ClearKeepsTimeAndMakesIdsStale) {
  TypeParam sim;
  sim.run_until(40);
  const EventId id = sim.schedule_at(50, [] {});
  sim.clear();
  EXPECT_FALSE(sim.cancel(id));
  EXPECT_EQ(sim.now(), 40);
  bool ran = false;
  sim.schedule_at(45, [&ran] { ran = true; });
  EXPECT_EQ(sim.run(), 1u);
  EXPECT_TRUE(ran);
}

TYPED_TEST(KernelSimulator, ClearFromInsideACallback) {
  TypeParam sim;
  int ran = 0;
  sim.schedule_at(1, [&] {
    ++ran;
    sim.clear();
    sim.schedule_at(3, [&ran] { ran += 10; });
  });
  sim.schedule_at(2, [&ran] { ran += 100; });
  EXPECT_EQ(sim.run(), 2u);
  EXPECT_EQ(ran, 11);
}

TYPED_TEST(KernelSimulator, RunUntilRunsEventsAtTheBoundaryAndSetsNow) {
  TypeParam sim;
  std::vector<Tick> trace;
  auto log = [&] { trace.push_back(sim.now()); };
  sim.schedule_at(5, log);
  sim.schedule_at(10, log);
  sim.schedule_at(10, [&] {
    log();
    sim.schedule_at(10, log);  // scheduled for the boundary from the boundary: runs too
    sim.schedule_at(11, log);
  });
  sim.schedule_at(11, log);
  EXPECT_EQ(sim.run_until(10), 4u);
  EXPECT_EQ(trace, (std::vector<Tick>{5, 10, 10, 10}));
  EXPECT_EQ(sim.now(), 10);
  EXPECT_EQ(sim.pending(), 2u);

  EXPECT_EQ(sim.run_until(100), 2u);
  EXPECT_EQ(sim.now(), 100);  // advanced past the last event
  EXPECT_EQ(sim.run_until(30), 0u);
  EXPECT_EQ(sim.now(), 100);  // never goes back
}

TYPED_TEST(KernelSimulator, RunUntilWithNothingPendingAdvancesTime) {
  TypeParam sim;
  EXPECT_EQ(sim.run_until(1234), 0u);
  EXPECT_EQ(sim.now(), 1234);
}

TYPED_TEST(KernelSimulator, StepRunsExactlyOneEvent) {
  TypeParam sim;
  int count = 0;
  sim.schedule_at(3, [&count] { ++count; });
  sim.schedule_at(8, [&count] { ++count; });
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(count, 1);
  EXPECT_EQ(sim.now(), 3);
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(sim.now(), 8);
  EXPECT_FALSE(sim.step());
  EXPECT_EQ(count, 2);
  EXPECT_EQ(sim.now(), 8);
}

TYPED_TEST(KernelSimulator, StepSkipsCancelledEvents) {
  TypeParam sim;
  int which = 0;
  const EventId first = sim.schedule_at(1, [&which] { which = 1; });
  sim.schedule_at(2, [&which] { which = 2; });
  sim.cancel(first);
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(which, 2);
  EXPECT_EQ(sim.executed(), 1u);
}

TYPED_TEST(KernelSimulator, StopFromInsideACallback) {
  TypeParam sim;
  int count = 0;
  for (Tick t = 1; t <= 10; ++t) {
    sim.schedule_at(t, [&, t] {
      ++count;
      if (t == 4) sim.stop();
    });
  }
  EXPECT_EQ(sim.run(), 4u);
  EXPECT_EQ(sim.now(), 4);
  EXPECT_EQ(sim.pending(), 6u);
  EXPECT_EQ(sim.run(), 6u);  // a new run resumes
  EXPECT_EQ(count, 10);
}

TYPED_TEST(KernelSimulator, StopInsideRunUntilLeavesNowAtTheStoppingEvent) {
  TypeParam sim;
  sim.schedule_at(5, [&sim] { sim.stop(); });
  sim.schedule_at(6, [] {});
  EXPECT_EQ(sim.run_until(100), 1u);
  EXPECT_EQ(sim.now(), 5);
  EXPECT_EQ(sim.run_until(100), 1u);
  EXPECT_EQ(sim.now(), 100);
}

TYPED_TEST(KernelSimulator, ReentrantScheduleAndCancel) {
  TypeParam sim;
  std::vector<std::string> trace;
  EventId victim;
  sim.schedule_at(10, [&] {
    trace.emplace_back("a");
    // Same time, default priority: after the already queued "b".
    sim.schedule_at(10, [&trace] { trace.emplace_back("a-child"); });
    // Same time, smaller priority value: before "b".
    sim.schedule_at(
        10, [&trace] { trace.emplace_back("urgent"); }, -1);
    EXPECT_TRUE(sim.cancel(victim));
  });
  sim.schedule_at(10, [&trace] { trace.emplace_back("b"); });
  victim = sim.schedule_at(11, [&trace] { trace.emplace_back("victim"); });
  sim.run();
  EXPECT_EQ(trace, (std::vector<std::string>{"a", "urgent", "b", "a-child"}));
}

TYPED_TEST(KernelSimulator, CancellingTheRunningEventReturnsFalse) {
  TypeParam sim;
  EventId self;
  bool result = true;
  self = sim.schedule_at(1, [&] { result = sim.cancel(self); });
  sim.run();
  EXPECT_FALSE(result);
}

TYPED_TEST(KernelSimulator, ChainsOfEventsReuseSlots) {
  TypeParam sim;
  int remaining = 10000;
  struct Chain {
    TypeParam* sim;
    int* remaining;
    void operator()() const {
      if (--*remaining > 0) sim->schedule_in(3, *this);
    }
  };
  sim.schedule_at(0, Chain{&sim, &remaining});
  EXPECT_EQ(sim.run(), 10000u);
  EXPECT_EQ(sim.now(), 3 * 9999);
}

TYPED_TEST(KernelSimulator, NestedRunIsRejected) {
  TypeParam sim;
  int rejected = 0;
  sim.schedule_at(1, [&] {
    try {
      sim.run();
    } catch (const std::logic_error&) {
      ++rejected;
    }
    try {
      sim.step();
    } catch (const std::logic_error&) {
      ++rejected;
    }
    try {
      sim.run_until(5);
    } catch (const std::logic_error&) {
      ++rejected;
    }
  });
  sim.run();
  EXPECT_EQ(rejected, 3);
}

TYPED_TEST(KernelSimulator, ExceptionFromACallbackLeavesTheSimulatorUsable) {
  TypeParam sim;
  sim.schedule_at(1, [] { throw std::runtime_error("model failure"); });
  bool later = false;
  sim.schedule_at(2, [&later] { later = true; });
  EXPECT_THROW(sim.run(), std::runtime_error);
  EXPECT_EQ(sim.executed(), 1u);
  EXPECT_EQ(sim.pending(), 1u);
  EXPECT_EQ(sim.run(), 1u);  // and no longer "inside a callback"
  EXPECT_TRUE(later);
}

TYPED_TEST(KernelSimulator, MassCancellationKeepsOrderAndCounts) {
  TypeParam sim;
  std::vector<EventId> ids;
  std::vector<Tick> trace;
  for (Tick t = 0; t < 10000; ++t) {
    ids.push_back(sim.schedule_at(10000 - t, [&] { trace.push_back(sim.now()); }));
  }
  // Cancel all but every 10th: enough dead keys to trigger a compaction of the event set.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (i % 10 == 0) {
      ++kept;
    } else {
      ASSERT_TRUE(sim.cancel(ids[i]));
    }
  }
  EXPECT_EQ(sim.pending(), kept);
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(sim.is_pending(ids[i]), i % 10 == 0);
  EXPECT_EQ(sim.run(), kept);
  ASSERT_EQ(trace.size(), kept);
  for (std::size_t i = 1; i < trace.size(); ++i) EXPECT_LT(trace[i - 1], trace[i]);
}

// A randomized workload: every event logs itself, schedules 0-2 new events with random delays
// (often 0) and priorities, and sometimes cancels a random earlier id.
struct TraceEntry {
  Tick time;
  std::uint64_t tag;
  bool operator==(const TraceEntry&) const = default;
};

template <class Sim>
class RandomWorkload {
 public:
  explicit RandomWorkload(std::uint64_t seed) : rng_(seed) {}

  std::vector<TraceEntry> run(std::size_t max_events) {
    for (int i = 0; i < 64; ++i) spawn();
    while (trace_.size() < max_events && sim_.step()) {
    }
    return trace_;
  }

 private:
  struct Fire {
    RandomWorkload* self;
    std::uint64_t tag;
    void operator()() const { self->on_event(tag); }
  };

  void spawn() {
    const Tick delay = rng_() % 4 == 0 ? 0 : static_cast<Tick>(rng_() % 100);
    const auto priority = static_cast<std::int32_t>(rng_() % 3) - 1;
    ids_.push_back(sim_.schedule_in(delay, Fire{this, next_tag_++}, priority));
  }

  void on_event(std::uint64_t tag) {
    trace_.push_back({sim_.now(), tag});
    const std::uint64_t r = rng_();
    for (std::uint64_t n = r % 3; n > 0; --n) spawn();
    if ((r >> 8) % 5 == 0 && !ids_.empty()) sim_.cancel(ids_[(r >> 16) % ids_.size()]);
    if (sim_.pending() == 0) spawn();
  }

  Sim sim_;
  std::mt19937_64 rng_;
  std::vector<EventId> ids_;
  std::vector<TraceEntry> trace_;
  std::uint64_t next_tag_ = 0;
};

TEST(KernelSimulatorDeterminism, IdenticalRunsGiveIdenticalTraces) {
  const auto first = RandomWorkload<Simulator>(2024).run(50000);
  const auto second = RandomWorkload<Simulator>(2024).run(50000);
  ASSERT_EQ(first.size(), 50000u);
  EXPECT_TRUE(first == second);
  for (std::size_t i = 1; i < first.size(); ++i) ASSERT_LE(first[i - 1].time, first[i].time);
  const auto other_seed = RandomWorkload<Simulator>(2025).run(50000);
  EXPECT_FALSE(first == other_seed);
}

TEST(KernelSimulatorDeterminism, BothEventSetsGiveIdenticalTraces) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto quaternary = RandomWorkload<BasicSimulator<QuaternaryHeapEventSet>>(seed).run(30000);
    const auto binary = RandomWorkload<BasicSimulator<BinaryHeapEventSet>>(seed).run(30000);
    ASSERT_EQ(quaternary.size(), 30000u);
    EXPECT_TRUE(quaternary == binary) << "seed " << seed;
  }
}

}  // namespace
}  // namespace vertisim::kernel
