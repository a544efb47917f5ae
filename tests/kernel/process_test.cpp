#include "kernel/process.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace vertisim::kernel {
namespace {

using Trace = std::vector<std::string>;

void note(Trace& trace, const Simulator& sim, const std::string& what) {
  trace.push_back(what + "@" + std::to_string(sim.now()));
}

Process sleeper(Simulator& sim, Trace& trace, const char* name, Tick first, Tick second) {
  note(trace, sim, std::string(name) + " start");
  co_await sim.delay(first);
  note(trace, sim, std::string(name) + " woke");
  co_await sim.delay(second);
  note(trace, sim, std::string(name) + " done");
}

TEST(KernelProcess, DelaysAdvanceSimulatedTime) {
  Simulator sim;
  Trace trace;
  sim.run_until(100);
  spawn(sim, sleeper(sim, trace, "p", 10, 5));
  EXPECT_TRUE(trace.empty());  // created suspended: starts as an event, not inside spawn()
  sim.run();
  EXPECT_EQ(trace, (Trace{"p start@100", "p woke@110", "p done@115"}));
  EXPECT_EQ(sim.pending(), 0u);
}

TEST(KernelProcess, ProcessesInterleaveByKernelOrder) {
  Simulator sim;
  Trace trace;
  spawn(sim, sleeper(sim, trace, "a", 10, 10));
  spawn(sim, sleeper(sim, trace, "b", 5, 5));
  sim.run();
  EXPECT_EQ(trace,
            (Trace{"a start@0", "b start@0", "b woke@5", "a woke@10", "b done@10", "a done@20"}));
}

Process yielder(Simulator& sim, Trace& trace) {
  note(trace, sim, "before yield");
  co_await sim.delay(0);
  note(trace, sim, "after yield");
}

TEST(KernelProcess, ZeroDelayLetsQueuedEventsRunFirst) {
  Simulator sim;
  Trace trace;
  spawn(sim, yielder(sim, trace));
  sim.schedule_at(0, [&] { note(trace, sim, "callback"); });
  sim.run();
  EXPECT_EQ(trace, (Trace{"before yield@0", "callback@0", "after yield@0"}));
}

Process pad_user(Simulator& sim, Resource& pad, Trace& trace, const char* name, Tick hold,
                 std::int32_t priority) {
  co_await pad.acquire(priority);
  note(trace, sim, std::string(name) + " got pad");
  co_await sim.delay(hold);
  pad.release();
}

TEST(KernelProcess, AcquireWaitsForTheResource) {
  Simulator sim;
  Resource pad(sim, "pad", 1, QueueDiscipline::priority);
  Trace trace;
  spawn(sim, pad_user(sim, pad, trace, "first", 30, 0));
  spawn(sim, pad_user(sim, pad, trace, "low", 10, 5));
  spawn(sim, pad_user(sim, pad, trace, "high", 10, -5));
  sim.run();
  EXPECT_EQ(trace, (Trace{"first got pad@0", "high got pad@30", "low got pad@40"}));
  EXPECT_EQ(pad.in_use(), 0);
  EXPECT_EQ(pad.max_wait(), 40);
}

struct Guard {
  int* live;
  explicit Guard(int* l) : live(l) { ++*live; }
  Guard(const Guard&) = delete;
  ~Guard() { --*live; }
};

Process guarded_sleeper(Simulator& sim, int* live, Tick ticks) {
  Guard guard(live);
  co_await sim.delay(ticks);
  co_await sim.delay(ticks);
}

TEST(KernelProcess, ClearDestroysSuspendedProcesses) {
  Simulator sim;
  int live = 0;
  spawn(sim, guarded_sleeper(sim, &live, 10));
  spawn(sim, guarded_sleeper(sim, &live, 20));
  sim.run_until(15);
  EXPECT_EQ(live, 2);
  sim.clear();
  EXPECT_EQ(live, 0);
}

TEST(KernelProcess, FinishedProcessesFreeThemselves) {
  int live = 0;
  {
    Simulator sim;
    spawn(sim, guarded_sleeper(sim, &live, 1));
    sim.run();
    EXPECT_EQ(live, 0);
    spawn(sim, guarded_sleeper(sim, &live, 1));
    sim.step();  // started, now suspended
    EXPECT_EQ(live, 1);
  }  // the simulator's destruction drops the suspended process
  EXPECT_EQ(live, 0);
}

TEST(KernelProcess, UnspawnedOrCancelledProcessesNeverRun) {
  Simulator sim;
  int live = 0;
  { Process never = guarded_sleeper(sim, &live, 1); }
  EXPECT_EQ(live, 0);  // the body never started, so no Guard was ever built
  const EventId start = spawn(sim, guarded_sleeper(sim, &live, 1));
  EXPECT_TRUE(sim.cancel(start));
  EXPECT_EQ(sim.run(), 0u);
  EXPECT_EQ(live, 0);
}

Process waiting_for_pad(Resource& pad, int* live) {
  Guard guard(live);
  co_await pad.acquire();
  pad.release();
}

TEST(KernelProcess, DestroyingAResourceDestroysItsWaitingProcesses) {
  Simulator sim;
  int live = 0;
  {
    Resource pad(sim, "pad", 1);
    pad.request([] {});  // held forever
    spawn(sim, waiting_for_pad(pad, &live));
    sim.run();
    EXPECT_EQ(live, 1);
    EXPECT_EQ(pad.queue_length(), 1u);
  }
  EXPECT_EQ(live, 0);
}

Process failing(Simulator& sim, int* live) {
  Guard guard(live);
  co_await sim.delay(5);
  throw std::runtime_error("model failure");
}

TEST(KernelProcess, ExceptionsPropagateOutOfRunAndFreeTheProcess) {
  Simulator sim;
  int live = 0;
  spawn(sim, failing(sim, &live));
  EXPECT_THROW(sim.run(), std::runtime_error);
  EXPECT_EQ(live, 0);
  EXPECT_EQ(sim.now(), 5);
  EXPECT_EQ(sim.pending(), 0u);
}

Process negative_delay(Simulator& sim, bool* caught) {
  try {
    co_await sim.delay(-1);
  } catch (const std::invalid_argument&) {
    *caught = true;
  }
}

TEST(KernelProcess, InvalidDelayThrowsInsideTheProcess) {
  Simulator sim;
  bool caught = false;
  spawn(sim, negative_delay(sim, &caught));
  sim.run();
  EXPECT_TRUE(caught);
}

TEST(KernelProcess, StartRunsTheFirstStepInsideTheCallerWithoutAnEvent) {
  Simulator sim;
  Trace trace;
  sim.run_until(100);
  start(sleeper(sim, trace, "p", 10, 5));
  EXPECT_EQ(trace, (Trace{"p start@100"}));  // before start() returned
  EXPECT_EQ(sim.pending(), 1u);              // only its first delay
  sim.run();
  EXPECT_EQ(trace, (Trace{"p start@100", "p woke@110", "p done@115"}));
  EXPECT_EQ(sim.executed(), 2u);  // spawn() would have taken a third event to start it
}

Process failing_at_once(int* live) {
  Guard guard(live);
  throw std::runtime_error("refused");
  co_return;
}

TEST(KernelProcess, StartPropagatesAnExceptionOfTheFirstStepAndFreesTheProcess) {
  int live = 0;
  EXPECT_THROW(start(failing_at_once(&live)), std::runtime_error);
  EXPECT_EQ(live, 0);
}

}  // namespace
}  // namespace vertisim::kernel
