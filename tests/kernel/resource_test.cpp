#include "kernel/resource.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace vertisim::kernel {
namespace {

// A client that, once granted, logs its name and the grant time and releases after `hold` ticks.
struct Client {
  Simulator* sim;
  Resource* resource;
  std::vector<std::string>* trace;
  const char* name;
  Tick hold;

  void operator()() const {
    trace->push_back(std::string(name) + "@" + std::to_string(sim->now()));
    Resource* r = resource;
    sim->schedule_in(hold, [r] { r->release(); });
  }
};

// Schedules client `name` to request the resource at time `at`.
void arrive(Simulator& sim, Resource& resource, std::vector<std::string>& trace, Tick at,
            const char* name, Tick hold, std::int32_t priority = 0) {
  const Client client{&sim, &resource, &trace, name, hold};
  sim.schedule_at(at, [client, priority] { client.resource->request(client, priority); });
}

TEST(KernelResource, ConstructionAndValidation) {
  Simulator sim;
  Resource fato(sim, "FATO-1", 1);
  EXPECT_EQ(fato.name(), "FATO-1");
  EXPECT_EQ(fato.capacity(), 1);
  EXPECT_EQ(fato.in_use(), 0);
  EXPECT_EQ(fato.queue_length(), 0u);
  EXPECT_EQ(fato.discipline(), QueueDiscipline::fifo);
  EXPECT_THROW(Resource(sim, "none", 0), std::invalid_argument);
  EXPECT_THROW(fato.request(Callback{}), std::invalid_argument);
}

TEST(KernelResource, FifoServesInArrivalOrderIgnoringPriorities) {
  Simulator sim;
  Resource pad(sim, "pad", 1);
  std::vector<std::string> trace;
  arrive(sim, pad, trace, 0, "A", 10);
  arrive(sim, pad, trace, 1, "B", 10, 5);
  arrive(sim, pad, trace, 2, "C", 10, -5);
  arrive(sim, pad, trace, 3, "D", 10, 0);
  sim.run();
  EXPECT_EQ(trace, (std::vector<std::string>{"A@0", "B@10", "C@20", "D@30"}));
  EXPECT_EQ(pad.in_use(), 0);
  EXPECT_EQ(pad.grants(), 4u);
}

TEST(KernelResource, PriorityServesSmallestValueFirstAndFifoAmongEquals) {
  Simulator sim;
  Resource charger(sim, "charger", 1, QueueDiscipline::priority);
  std::vector<std::string> trace;
  arrive(sim, charger, trace, 0, "A", 10, 9);  // granted at once: the unit is free
  arrive(sim, charger, trace, 1, "B", 10, 5);
  arrive(sim, charger, trace, 2, "C", 10, 1);
  arrive(sim, charger, trace, 3, "D", 10, 5);
  arrive(sim, charger, trace, 4, "E", 10, -3);
  arrive(sim, charger, trace, 5, "F", 10, 1);
  sim.run();
  EXPECT_EQ(trace, (std::vector<std::string>{"A@0", "E@10", "C@20", "F@30", "B@40", "D@50"}));
}

TEST(KernelResource, CapacityAboveOneServesInParallel) {
  Simulator sim;
  Resource parking(sim, "parking", 3);
  std::vector<std::string> trace;
  for (const char* name : {"A", "B", "C", "D", "E"}) arrive(sim, parking, trace, 0, name, 10);
  sim.run_until(0);
  EXPECT_EQ(parking.in_use(), 3);
  EXPECT_EQ(parking.queue_length(), 2u);
  sim.run();
  EXPECT_EQ(trace, (std::vector<std::string>{"A@0", "B@0", "C@0", "D@10", "E@10"}));
  EXPECT_EQ(parking.max_queue_length(), 2u);
  EXPECT_EQ(parking.in_use(), 0);
}

TEST(KernelResource, GrantsRunAsKernelEventsNeverInsideRequestOrRelease) {
  Simulator sim;
  Resource pad(sim, "pad", 1);
  int granted = 0;
  pad.request([&granted] { ++granted; });
  EXPECT_EQ(granted, 0);       // not run inside request()
  EXPECT_EQ(pad.in_use(), 1);  // but the unit is already assigned
  EXPECT_EQ(sim.pending(), 1u);
  pad.request([&granted] { granted += 10; });
  EXPECT_EQ(pad.queue_length(), 1u);
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(granted, 1);
  pad.release();
  EXPECT_EQ(granted, 1);  // not run inside release()
  EXPECT_EQ(pad.in_use(), 1);
  EXPECT_EQ(pad.queue_length(), 0u);
  EXPECT_TRUE(sim.step());
  EXPECT_EQ(granted, 11);
  EXPECT_EQ(sim.now(), 0);
}

TEST(KernelResource, GrantEventFollowsKernelOrdering) {
  Simulator sim;
  Resource pad(sim, "pad", 1);
  std::vector<std::string> trace;
  sim.schedule_at(5, [&] {
    sim.schedule_at(5, [&trace] { trace.emplace_back("queued before the grant"); });
    pad.request([&trace] { trace.emplace_back("grant"); });
    sim.schedule_at(
        5, [&trace] { trace.emplace_back("urgent"); }, -1);
  });
  sim.run();
  EXPECT_EQ(trace, (std::vector<std::string>{"urgent", "queued before the grant", "grant"}));
}

TEST(KernelResource, WithdrawLeavesTheQueueBeforeBeingGranted) {
  Simulator sim;
  Resource pad(sim, "pad", 1);
  bool first = false;
  bool second = false;
  bool third = false;
  const RequestId a = pad.request([&first] { first = true; });
  const RequestId b = pad.request([&second] { second = true; });
  const RequestId c = pad.request([&third] { third = true; });
  EXPECT_EQ(pad.queue_length(), 2u);
  EXPECT_TRUE(pad.withdraw(b));
  EXPECT_EQ(pad.queue_length(), 1u);
  EXPECT_FALSE(pad.withdraw(b));            // twice
  EXPECT_FALSE(pad.withdraw(a));            // already granted: must release instead
  EXPECT_FALSE(pad.withdraw(RequestId{}));  // unknown
  sim.run();
  pad.release();
  sim.run();
  EXPECT_TRUE(first);
  EXPECT_FALSE(second);
  EXPECT_TRUE(third);
  EXPECT_FALSE(pad.withdraw(c));
  EXPECT_EQ(pad.grants(), 2u);
  pad.release();
  EXPECT_EQ(pad.in_use(), 0);
}

// A waiting request moved to a smaller priority value is served before the earlier ones it now
// outranks (FIFO among equals); a granted or unknown request cannot be moved.
TEST(KernelResource, ReprioritizeMovesAWaitingRequestAheadAndKeepsItsWait) {
  Simulator sim;
  Resource pad(sim, "pad", 1, QueueDiscipline::priority);
  std::vector<std::string> order;
  const RequestId a = pad.request([&] { order.push_back("a"); }, 1);
  const RequestId b = pad.request([&] { order.push_back("b"); }, 1);
  const RequestId c = pad.request([&] { order.push_back("c"); }, 1);
  const RequestId d = pad.request([&] { order.push_back("d"); }, 0);
  sim.run();
  EXPECT_TRUE(pad.reprioritize(c, 0));   // behind d (equal priority, earlier), ahead of b
  EXPECT_FALSE(pad.reprioritize(a, 0));  // granted
  EXPECT_FALSE(pad.reprioritize(RequestId{}, 0));
  for (int k = 0; k < 3; ++k) {
    pad.release();
    sim.run();
  }
  EXPECT_EQ(order, (std::vector<std::string>{"a", "d", "c", "b"}));
  EXPECT_FALSE(pad.reprioritize(b, 0));  // granted by now
  pad.release();
  (void)d;
}

// Under FIFO reprioritize only stores the priority: the order stays the order of requests.
TEST(KernelResource, ReprioritizeUnderFifoKeepsTheRequestOrder) {
  Simulator sim;
  Resource pad(sim, "pad", 1);
  std::vector<std::string> order;
  pad.request([&] { order.push_back("a"); });
  pad.request([&] { order.push_back("b"); });
  const RequestId c = pad.request([&] { order.push_back("c"); });
  EXPECT_TRUE(pad.reprioritize(c, -5));
  sim.run();
  for (int k = 0; k < 2; ++k) {
    pad.release();
    sim.run();
  }
  EXPECT_EQ(order, (std::vector<std::string>{"a", "b", "c"}));
  pad.release();
}

TEST(KernelResource, ReleaseWithoutHoldThrows) {
  Simulator sim;
  Resource pad(sim, "pad-7", 2);
  EXPECT_THROW(pad.release(), std::logic_error);
  pad.request([] {});
  pad.release();
  try {
    pad.release();
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("pad-7"), std::string::npos) << e.what();
  }
  EXPECT_EQ(pad.in_use(), 0);
}

// Hand-computed: capacity 2.
//   A requests at 0 (granted, wait 0), holds to 100.   B requests at 0 (granted, wait 0) to 300.
//   C requests at 50, queued, granted at 100 (wait 50), holds to 350.
//   D requests at 60, queued, granted at 300 (wait 240), holds to 400.
// in_use: 2 on [0, 350), 1 on [350, 400), 0 after: busy = 2*350 + 1*50 = 750 unit-ticks.
TEST(KernelResource, StatisticsMatchHandComputedValues) {
  Simulator sim;
  Resource pad(sim, "pad", 2);
  std::vector<std::string> trace;
  arrive(sim, pad, trace, 0, "A", 100);
  arrive(sim, pad, trace, 0, "B", 300);
  arrive(sim, pad, trace, 50, "C", 250);
  arrive(sim, pad, trace, 60, "D", 100);
  sim.run_until(1000);
  EXPECT_EQ(trace, (std::vector<std::string>{"A@0", "B@0", "C@100", "D@300"}));
  EXPECT_EQ(pad.grants(), 4u);
  EXPECT_EQ(pad.max_wait(), 240);
  EXPECT_DOUBLE_EQ(pad.mean_wait_s(), (0 + 0 + 50 + 240) / 4.0 / 1000.0);
  EXPECT_EQ(pad.max_queue_length(), 2u);
  EXPECT_DOUBLE_EQ(pad.utilization(1000), 750.0 / (2.0 * 1000.0));
  EXPECT_DOUBLE_EQ(pad.utilization(400), 750.0 / (2.0 * 400.0));
  EXPECT_THROW(pad.utilization(399), std::invalid_argument);  // before the last change
}

TEST(KernelResource, StatisticsStartAtConstructionAndCountOpenHolds) {
  Simulator sim;
  sim.run_until(1000);
  Resource pad(sim, "pad", 1);
  EXPECT_EQ(pad.utilization(1000), 0.0);  // empty interval
  EXPECT_EQ(pad.mean_wait_s(), 0.0);
  EXPECT_EQ(pad.max_wait(), 0);
  sim.schedule_at(1250, [&pad] { pad.request([] {}); });
  sim.run_until(2000);
  // Held on [1250, 2000) of [1000, 2000), still held.
  EXPECT_DOUBLE_EQ(pad.utilization(2000), 0.75);
  EXPECT_DOUBLE_EQ(pad.utilization(3000), 1750.0 / 2000.0);
}

}  // namespace
}  // namespace vertisim::kernel
