// The network day simulation: wall time of a whole operating day.
//
//   BM_Day/0       the paper's case: 24 h, vertiports A (Monterey) and B 80 miles away on the 13°
//                  course, ADD 500 (Poisson, 500 passengers per direction per day), wind.constant
//                  25.5 mph from 226°, aircraft.lift_cruise through the flight engine
//                  (EngineFlights, a fresh cache each iteration: the day's flights are computed
//                  inside the timed region), 24 aircraft, 12 pads and chargers per vertiport,
//                  dispatch.on_demand, a 315 kW flat charger; no records.
//   BM_Day/1       the same with every record formatted into a string buffer (flights,
//                  passengers, charges, events, trajectory): the cost of outputs without disk.
//   BM_Day/2       the same with the records built but only counted (no formatting).
//   BM_DayWarmFlights  BM_Day/0 with the flight cache kept across iterations (the engine's
//                  share of the day is then nearly zero).
//   BM_DayAdd/ADD  ADD 500 .. 5000 on the same route, fleet and pads scaled with ADD.
//   BM_DayPorts/N  N = 2 .. 10 vertiports on a circle of 30 miles radius around Monterey,
//                  500 passengers per day leaving each vertiport (spread evenly over the
//                  others), 12 aircraft and 16 pads per vertiport.
// Counters: events (kernel events per day), events/s, flights, passengers delivered.
//
// Run: build-network/tests/bench/bench_network --benchmark_min_time=2

#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "basic_wind.hpp"
#include "geo/great_circle.hpp"
#include "lift_cruise.hpp"
#include "network/day_simulation.hpp"
#include "network/engine_flights.hpp"
#include "on_demand.hpp"

namespace {

using namespace vertisim;

constexpr double kMile = 1609.344;
constexpr double kDeg = std::numbers::pi / 180.0;
const sdk::GeoPoint kMonterey{36.587, -121.843};

class FlatCharger final : public sdk::ChargerModel {
 public:
  double battery_power_w(double, double) const override { return 315e3; }
  double time_to_charge_s(double a, double b, double capacity) const override {
    return std::max(0.0, b - a) * capacity / 315e3;
  }
  double soc_after(double a, double t, double capacity) const override {
    return std::min(1.0, a + t * 315e3 / capacity);
  }
};

// Formats every row into one growing text buffer, as a CSV sink would before writing.
class StringSink final : public network::RecordSink {
 public:
  void row(std::size_t table, std::span<const sdk::Value> values) override {
    char buf[64];
    buf_ += static_cast<char>('0' + table);
    for (const auto& v : values) {
      buf_ += ',';
      if (const auto* d = std::get_if<double>(&v)) {
        const int n = std::snprintf(buf, sizeof buf, "%.6g", *d);
        buf_.append(buf, static_cast<std::size_t>(n));
      } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
        const int n = std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(*i));
        buf_.append(buf, static_cast<std::size_t>(n));
      } else {
        buf_ += std::get<std::string>(v);
      }
    }
    buf_ += '\n';
  }
  std::size_t size() const { return buf_.size(); }
  void clear() { buf_.clear(); }

 private:
  std::string buf_;
};

// Counts rows: the cost of building the records without formatting them.
class CountingSink final : public network::RecordSink {
 public:
  void row(std::size_t, std::span<const sdk::Value> values) override {
    ++rows_;
    benchmark::DoNotOptimize(values.data());
  }
  std::uint64_t rows() const { return rows_; }

 private:
  std::uint64_t rows_ = 0;
};

// Poisson arrivals of `per_day` passengers per day for each directed pair listed.
std::vector<sdk::PassengerRequest> poisson(const std::vector<std::pair<int, int>>& pairs,
                                           double per_day, std::uint64_t seed) {
  std::vector<sdk::PassengerRequest> out;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    std::mt19937_64 rng(seed + 7919 * k);
    const double rate = per_day / 86400.0;
    for (double t = 0.0;;) {
      t += -std::log1p(-static_cast<double>(rng() >> 11) * 0x1.0p-53) / rate;
      if (t >= 86400.0) break;
      out.push_back({t, pairs[k].first, pairs[k].second});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.arrival_time_s < b.arrival_time_s;
  });
  return out;
}

struct Setup {
  plugins::ConstantWind wind{25.5 * kMile / 3600.0, 226.0 * kDeg};
  plugins::LiftCruiseAircraft aircraft;
  flight::ProfileSpec profile;
  network::DayInputs inputs;
  FlatCharger charger;
  Setup() { profile.close_altitude_budget(); }
};

// The paper's two-vertiport day, fleet and pads scaled with ADD / 500.
Setup two_vertiports(double add) {
  Setup s;
  const int scale = static_cast<int>(std::ceil(add / 500.0));
  const sdk::GeoPoint b = geo::destination(kMonterey, 13.0 * kDeg, 80.0 * kMile);
  s.inputs.network.vertiports = {
      {"A", "Monterey", kMonterey, 1 + (scale > 2), 12 * scale, 12 * scale},
      {"B", "B", b, 1 + (scale > 2), 12 * scale, 12 * scale}};
  s.inputs.aircraft = s.aircraft.spec();
  s.inputs.fleet.aircraft_per_vertiport = {12 * scale, 12 * scale};
  s.inputs.passengers = poisson({{0, 1}, {1, 0}}, add, 2019);
  return s;
}

Setup ring(int n) {
  Setup s;
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i) {
    const sdk::GeoPoint p =
        geo::destination(kMonterey, (13.0 + 360.0 * i / n) * kDeg, 30.0 * kMile);
    s.inputs.network.vertiports.push_back(
        {"V" + std::to_string(i), "V" + std::to_string(i), p, 1, 16, 16});
    s.inputs.fleet.aircraft_per_vertiport.push_back(12);
    for (int j = 0; j < n; ++j)
      if (j != i) pairs.emplace_back(i, j);
  }
  s.inputs.aircraft = s.aircraft.spec();
  s.inputs.passengers = poisson(pairs, 500.0 / (n - 1), 2019);
  return s;
}

double metric(const network::DayResult& r, const char* name) {
  for (const auto& m : r.summary.metrics)
    if (m.name == name) return m.value;
  return NAN;
}

void run_days(benchmark::State& state, Setup& s, network::RecordSink* sink, bool warm,
              StringSink* buffer = nullptr) {
  std::uint64_t events = 0;
  std::uint64_t engine_runs = 0;
  network::DayResult last;
  network::EngineFlights cached(s.inputs.network, s.profile, s.wind, s.aircraft);
  for (auto _ : state) {
    if (buffer) buffer->clear();
    plugins::OnDemandDispatch policy;
    if (warm) {
      network::DaySimulation day(s.inputs, policy, s.charger, cached.calculator(), sink);
      last = day.run();
    } else {
      network::EngineFlights flights(s.inputs.network, s.profile, s.wind, s.aircraft);
      network::DaySimulation day(s.inputs, policy, s.charger, flights.calculator(), sink);
      last = day.run();
      engine_runs = flights.engine_runs();
    }
    events += last.events;
    benchmark::DoNotOptimize(last.events);
  }
  if (!last.audit.passed)
    state.SkipWithError(("audit failed: " + last.audit.failures.front()).c_str());
  state.counters["events"] = static_cast<double>(last.events);
  state.counters["events/s"] =
      benchmark::Counter(static_cast<double>(events), benchmark::Counter::kIsRate);
  state.counters["flights"] = metric(last, "flights.flown");
  state.counters["passengers"] = metric(last, "passengers.arrived");
  state.counters["delivered"] = metric(last, "passengers.delivered");
  state.counters["reserve_violations"] = metric(last, "aircraft.reserve_violations");
  state.counters["engine_runs"] = static_cast<double>(engine_runs);
  if (buffer) state.counters["record_bytes"] = static_cast<double>(buffer->size());
}

void BM_Day(benchmark::State& state) {
  Setup s = two_vertiports(500);
  StringSink text;
  CountingSink count;
  switch (state.range(0)) {
    case 0: run_days(state, s, nullptr, false); break;
    case 1: run_days(state, s, &text, false, &text); break;
    default:
      run_days(state, s, &count, false);
      state.counters["rows"] =
          static_cast<double>(count.rows()) / static_cast<double>(state.iterations());
  }
}
BENCHMARK(BM_Day)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_DayWarmFlights(benchmark::State& state) {
  Setup s = two_vertiports(500);
  run_days(state, s, nullptr, true);
}
BENCHMARK(BM_DayWarmFlights)->Unit(benchmark::kMillisecond);

void BM_DayAdd(benchmark::State& state) {
  Setup s = two_vertiports(static_cast<double>(state.range(0)));
  run_days(state, s, nullptr, false);
}
BENCHMARK(BM_DayAdd)->Arg(500)->Arg(1000)->Arg(2000)->Arg(5000)->Unit(benchmark::kMillisecond);

void BM_DayPorts(benchmark::State& state) {
  Setup s = ring(static_cast<int>(state.range(0)));
  run_days(state, s, nullptr, false);
}
BENCHMARK(BM_DayPorts)->DenseRange(2, 10, 2)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_level(spdlog::level::err);  // reserve violations are counted, not printed here
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
