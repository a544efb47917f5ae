// Event kernel benchmarks.
//
// Hold model (the classic priority-queue benchmark): N events are pending; every executed event
// schedules exactly one new event at now + a random delay, so the set stays at N. One benchmark
// iteration = one event executed = one pop + one push + one callback call, RNG cost included.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "kernel/random_streams.hpp"
#include "kernel/resource.hpp"
#include "kernel/simulator.hpp"

namespace {

using namespace vertisim::kernel;

// SplitMix64 as a counter-based generator: a few cycles per number, good enough statistics for
// delays.
struct FastRng {
  std::uint64_t state;
  std::uint64_t next() {
    const std::uint64_t out = RandomStreams::splitmix64(state);
    state += 0x9e3779b97f4a7c15ULL;
    return out;
  }
  // Uniform integer in [0, range) for range < 2^32: multiply-shift of the top 32 bits (no
  // division).
  std::uint64_t below(std::uint32_t range) { return ((next() >> 32) * range) >> 32; }
};

constexpr Tick kMeanDelay = 1000;  // ticks; only the shape of the distribution matters

// Uniform integer delay in [0, 2 * mean].
struct UniformDelay {
  static Tick draw(FastRng& rng) {
    return static_cast<Tick>(rng.below(static_cast<std::uint32_t>(2 * kMeanDelay + 1)));
  }
};

// Exponential delay with the same mean, rounded to whole ticks (costs a log per event).
struct ExponentialDelay {
  static Tick draw(FastRng& rng) {
    const double u = (static_cast<double>(rng.next() >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1)
    return static_cast<Tick>(std::llround(-static_cast<double>(kMeanDelay) * std::log(u)));
  }
};

template <class Sim, class Delay>
struct HoldModel {
  Sim sim;
  FastRng rng{42};

  struct Event {
    HoldModel* model;
    void operator()() const { model->sim.schedule_in(Delay::draw(model->rng), Event{model}); }
  };
};

template <class EventSet, class Delay>
void BM_Hold(benchmark::State& state) {
  using Model = HoldModel<BasicSimulator<EventSet>, Delay>;
  const auto n = static_cast<std::size_t>(state.range(0));
  auto model = std::make_unique<Model>();
  model->sim.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    model->sim.schedule_in(Delay::draw(model->rng), typename Model::Event{model.get()});
  }
  // Warm up so the heap's shape reflects the steady state, not the initial fill.
  for (std::size_t i = 0; i < std::min<std::size_t>(n, 200'000); ++i) model->sim.step();
  for (auto _ : state) {
    model->sim.step();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  if (model->sim.pending() != n) state.SkipWithError("pending count drifted");
}

#define VERTISIM_HOLD(SET, DELAY) \
  BENCHMARK_TEMPLATE(BM_Hold, SET, DELAY)->Arg(1'000)->Arg(100'000)->Arg(1'000'000)

VERTISIM_HOLD(QuaternaryHeapEventSet, UniformDelay);
VERTISIM_HOLD(BinaryHeapEventSet, UniformDelay);
VERTISIM_HOLD(QuaternaryHeapEventSet, ExponentialDelay);
VERTISIM_HOLD(BinaryHeapEventSet, ExponentialDelay);

// The event set alone, same hold pattern and RNG, no simulator: the queue's share of BM_Hold.
template <class EventSet>
void BM_EventSetHold(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  EventSet set;
  set.reserve(n);
  FastRng rng{42};
  std::uint64_t sequence = 1;
  for (std::size_t i = 0; i < n; ++i) {
    set.push(EventKey{UniformDelay::draw(rng), 0, sequence++, static_cast<std::uint32_t>(i)});
  }
  for (auto _ : state) {
    EventKey key = set.top();
    set.pop();
    key.time += UniformDelay::draw(rng);
    key.sequence = sequence++;
    set.push(key);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK_TEMPLATE(BM_EventSetHold, QuaternaryHeapEventSet)
    ->Arg(1'000)
    ->Arg(100'000)
    ->Arg(1'000'000);
BENCHMARK_TEMPLATE(BM_EventSetHold, BinaryHeapEventSet)->Arg(1'000)->Arg(100'000)->Arg(1'000'000);

// Uncontended: request a free unit, run the grant event, release. One iteration = one cycle.
void BM_ResourceRequestRelease(benchmark::State& state) {
  Simulator sim;
  Resource pad(sim, "pad", 1);
  std::uint64_t granted = 0;
  for (auto _ : state) {
    pad.request([&granted] { ++granted; });
    sim.step();
    pad.release();
  }
  benchmark::DoNotOptimize(granted);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_ResourceRequestRelease);

// Contended: 16 clients cycle on a capacity-4 resource. Granted, a client holds for a random time,
// releases (handing the unit to the next waiter) and requests again at once, with a random
// priority. The queue holds about 12 requests. One iteration = one kernel event; grants/s is
// reported as a counter.
struct ContendedModel {
  Simulator sim;
  Resource pad;
  FastRng rng{7};
  explicit ContendedModel(QueueDiscipline discipline) : pad(sim, "pad", 4, discipline) {}

  struct Granted {
    ContendedModel* m;
    void operator()() const {
      ContendedModel* model = m;
      model->sim.schedule_in(static_cast<Tick>(model->rng.below(100)), [model] {
        model->pad.release();
        model->pad.request(Granted{model}, static_cast<std::int32_t>(model->rng.below(4)));
      });
    }
  };
};

void BM_ResourceContended(benchmark::State& state) {
  const auto discipline = static_cast<QueueDiscipline>(state.range(0));
  auto model = std::make_unique<ContendedModel>(discipline);
  for (int i = 0; i < 16; ++i) model->pad.request(ContendedModel::Granted{model.get()});
  for (int i = 0; i < 10'000; ++i) model->sim.step();
  const std::uint64_t grants_before = model->pad.grants();
  for (auto _ : state) {
    model->sim.step();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["grants_per_second"] = benchmark::Counter(
      static_cast<double>(model->pad.grants() - grants_before), benchmark::Counter::kIsRate);
  state.SetLabel(discipline == QueueDiscipline::fifo ? "fifo" : "priority");
}
BENCHMARK(BM_ResourceContended)
    ->Arg(static_cast<int>(QueueDiscipline::fifo))
    ->Arg(static_cast<int>(QueueDiscipline::priority));

}  // namespace

BENCHMARK_MAIN();
