// Checks the kernel's "no heap allocation on the hot path once warmed up" promise by replacing the
// global allocation functions of this test binary with counting ones.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#include "kernel/process.hpp"
#include "kernel/resource.hpp"
#include "kernel/simulator.hpp"

namespace {

// The one piece of global state, and it is test instrumentation: replaced operator new cannot
// reach anything else.
std::atomic<std::uint64_t> g_allocations{0};

void* counted_allocate(std::size_t size, std::size_t alignment) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  void* p = nullptr;
  if (alignment <= alignof(std::max_align_t)) {
    p = std::malloc(size);
  } else {
    p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  }
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

}  // namespace

void* operator new(std::size_t size) {
  return counted_allocate(size, 0);
}
void* operator new[](std::size_t size) {
  return counted_allocate(size, 0);
}
void* operator new(std::size_t size, std::align_val_t al) {
  return counted_allocate(size, static_cast<std::size_t>(al));
}
void* operator new[](std::size_t size, std::align_val_t al) {
  return counted_allocate(size, static_cast<std::size_t>(al));
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocate(size, 0);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocate(size, 0);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace vertisim::kernel {
namespace {

std::uint64_t allocations() {
  return g_allocations.load(std::memory_order_relaxed);
}

TEST(KernelAllocation, CounterSeesAllocations) {
  const std::uint64_t before = allocations();
  std::vector<int> v(100, 1);
  volatile int* keep = v.data();
  EXPECT_EQ(keep[99], 1);
  EXPECT_GT(allocations(), before);
}

// Cheap deterministic generator for delays.
struct Lcg {
  std::uint64_t state;
  std::uint64_t next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 33;
  }
};

struct Hold {
  Simulator* sim;
  Lcg* rng;
  void operator()() const { sim->schedule_in(static_cast<Tick>(rng->next() % 1000), *this); }
};

TEST(KernelAllocation, HoldModelDoesNotAllocateAfterWarmUp) {
  Simulator sim;
  Lcg rng{1};
  for (int i = 0; i < 2000; ++i)
    sim.schedule_in(static_cast<Tick>(rng.next() % 1000), Hold{&sim, &rng});
  for (int i = 0; i < 20000; ++i) ASSERT_TRUE(sim.step());  // warm-up
  const std::uint64_t before = allocations();
  for (int i = 0; i < 200000; ++i) sim.step();
  EXPECT_EQ(allocations() - before, 0u);
  EXPECT_EQ(sim.pending(), 2000u);
}

// Every event re-arms a far timeout and cancels the previous one: the pattern that fills the event
// set with dead keys and triggers compactions.
struct Rearm {
  Simulator* sim;
  Lcg* rng;
  EventId* timeout;
  void operator()() const {
    sim->cancel(*timeout);
    *timeout = sim->schedule_in(1'000'000, [] {});
    sim->schedule_in(static_cast<Tick>(rng->next() % 100), *this);
  }
};

TEST(KernelAllocation, ScheduleCancelChurnDoesNotAllocateAfterWarmUp) {
  Simulator sim;
  Lcg rng{2};
  std::vector<EventId> timeouts(500);
  for (auto& timeout : timeouts) sim.schedule_in(0, Rearm{&sim, &rng, &timeout});
  for (int i = 0; i < 100000; ++i) ASSERT_TRUE(sim.step());  // several compactions happen here
  const std::uint64_t before = allocations();
  for (int i = 0; i < 200000; ++i) sim.step();
  EXPECT_EQ(allocations() - before, 0u);
  EXPECT_EQ(sim.pending(), 1000u);
}

struct Customer {
  Simulator* sim;
  Resource* pad;
  Lcg* rng;
  void operator()() const {  // granted: hold a while, release, come back later
    const Customer self = *this;
    sim->schedule_in(static_cast<Tick>(rng->next() % 50), [self] {
      self.pad->release();
      self.sim->schedule_in(static_cast<Tick>(self.rng->next() % 20), [self] {
        self.pad->request(self, static_cast<std::int32_t>(self.rng->next() % 4));
      });
    });
  }
};

TEST(KernelAllocation, ResourceCyclesDoNotAllocateAfterWarmUp) {
  for (const QueueDiscipline discipline : {QueueDiscipline::fifo, QueueDiscipline::priority}) {
    Simulator sim;
    Resource pad(sim, "pad", 3, discipline);
    Lcg rng{3};
    for (int i = 0; i < 40; ++i) pad.request(Customer{&sim, &pad, &rng});
    for (int i = 0; i < 100000; ++i) ASSERT_TRUE(sim.step());
    const std::uint64_t before = allocations();
    for (int i = 0; i < 200000; ++i) sim.step();
    EXPECT_EQ(allocations() - before, 0u);
    EXPECT_GT(pad.max_queue_length(), 10u);
  }
}

Process cycling(Simulator& sim, Resource& pad, Lcg& rng, const bool& keep_going) {
  while (keep_going) {
    co_await pad.acquire(static_cast<std::int32_t>(rng.next() % 3));
    co_await sim.delay(static_cast<Tick>(rng.next() % 30));
    pad.release();
    co_await sim.delay(static_cast<Tick>(rng.next() % 10));
  }
}

// A process frame is allocated once, when the coroutine is called; suspending and resuming it
// (delays, resource waits) must not allocate.
TEST(KernelAllocation, ProcessResumptionsDoNotAllocate) {
  Simulator sim;
  Resource pad(sim, "pad", 2, QueueDiscipline::priority);
  Lcg rng{4};
  bool keep_going = true;
  for (int i = 0; i < 20; ++i) spawn(sim, cycling(sim, pad, rng, keep_going));
  for (int i = 0; i < 50000; ++i) ASSERT_TRUE(sim.step());
  const std::uint64_t before = allocations();
  for (int i = 0; i < 100000; ++i) sim.step();
  EXPECT_EQ(allocations() - before, 0u);
  EXPECT_GT(pad.grants(), 10000u);
  keep_going = false;
  sim.run();  // every process leaves its loop and frees itself
  EXPECT_EQ(sim.pending(), 0u);
}

}  // namespace
}  // namespace vertisim::kernel
