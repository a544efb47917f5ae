// Flight engine throughput.
//
//   BM_Fly80MileGridded      one flight A→B (80 mi on the 13° course from Monterey, a waypoint
//                            per mile) per iteration, departure hour advancing, wind.gridded
//                            loaded from a CSV (8-mile grid over the route, 60 days hourly)
//   BM_Fly80MileCalm         the same without wind (cost of the engine and aircraft alone)
//   BM_GriddedWindQuery      one wind query (bilinear in space, linear in time)
//   BM_FlightTable/threads   compute_flight_table over both directions × N hourly departures
//
// Run: build-flight/tests/bench/bench_flight --benchmark_min_time=2s

#include <benchmark/benchmark.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "basic_wind.hpp"
#include "flight/flight_engine.hpp"
#include "flight/flight_table.hpp"
#include "geo/great_circle.hpp"
#include "gridded_wind.hpp"
#include "lift_cruise.hpp"

namespace {

using namespace vertisim;

constexpr double kMile = 1609.344;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kDays = 60;
const sdk::GeoPoint kA{36.587, -121.843};
const sdk::GeoPoint kB = geo::destination(kA, 13.0 * kDeg, 80.0 * kMile);

// An hourly 8-mile grid covering the route; smooth, varying speeds and directions.
struct Fixture {
  plugins::GriddedWind wind;
  plugins::LiftCruiseAircraft aircraft;
  flight::ProfileSpec profile;
  std::unique_ptr<flight::FlightPlan> plan;

  Fixture() {
    profile.close_altitude_budget();
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("vertisim_bench_flight_" + std::to_string(::getpid()) + ".csv"))
                                 .string();
    {
      std::ofstream out(path);
      out << "# units: altitude=ft speed=mph\ntime,lat,lon,altitude,speed,direction\n";
      const double dlat = 8.0 * kMile / 6371008.8 / kDeg;
      const double dlon = dlat / std::cos(37.1 * kDeg);
      char line[160];
      for (int h = 0; h < kDays * 24; ++h) {
        for (double lat = 36.4; lat < 37.9; lat += dlat) {
          for (double lon = -122.0; lon < -121.3; lon += dlon) {
            const double speed = 25.5 + 15.0 * std::sin(0.13 * h + 3.0 * lat) * std::cos(2.0 * lon);
            const double from =
                std::fmod(226.0 + 90.0 * std::sin(0.05 * h + lat - lon) + 360.0, 360.0);
            std::snprintf(line, sizeof line, "%d,%.6f,%.6f,1500,%.3f,%.2f\n", 1546300800 + 3600 * h,
                          lat, lon, std::abs(speed), from);
            out << line;
          }
        }
      }
    }
    sdk::ParamNode params = sdk::ParamNode::make_map();
    params.set("file", sdk::ParamNode::make_scalar(path));
    params.set("time_origin", sdk::ParamNode::make_scalar("data"));
    const sdk::Params view(params, "plugins.wind.params");
    const sdk::ScenarioInfo info;
    wind.configure(sdk::PluginContext{view, sdk::Log{}, info, "plugins.wind", 1});
    std::filesystem::remove(path);
    plan = std::make_unique<flight::FlightPlan>(flight::Route(kA, kB), profile);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_Fly80MileGridded(benchmark::State& state) {
  Fixture& f = fixture();
  flight::FlightResult result;
  flight::FlightConditions c;
  std::size_t i = 0;
  double energy = 0.0;
  for (auto _ : state) {
    c.departure_time_s = 3600.0 * static_cast<double>(i++ % (kDays * 24 - 2));
    flight::fly(*f.plan, c, f.wind, f.aircraft, result);
    energy += result.energy_j;
  }
  benchmark::DoNotOptimize(energy);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["segments"] = static_cast<double>(f.plan->segments().size());
  state.counters["flights/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Fly80MileGridded);

void BM_Fly80MileCalm(benchmark::State& state) {
  Fixture& f = fixture();
  const plugins::CalmWind calm;
  flight::FlightResult result;
  flight::FlightConditions c;
  for (auto _ : state) {
    flight::fly(*f.plan, c, calm, f.aircraft, result);
    benchmark::DoNotOptimize(result.energy_j);
  }
  state.counters["flights/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Fly80MileCalm);

void BM_GriddedWindQuery(benchmark::State& state) {
  Fixture& f = fixture();
  sdk::WindQuery q;
  q.altitude_m = 442.0;
  double s = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const double x = static_cast<double>(i++ % 1000) / 1000.0;
    q.position = {36.6 + 1.1 * x, -121.84 + 0.3 * x};
    q.time_s = 3600.0 * 500.0 * x;
    const sdk::WindVector w = f.wind.wind(q);
    s += w.east;
  }
  benchmark::DoNotOptimize(s);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_GriddedWindQuery);

// Both directions of the 80-mile route × `hours` departures.
void BM_FlightTable(benchmark::State& state) {
  Fixture& f = fixture();
  flight::FlightTableSpec spec;
  spec.routes.push_back({{"A", kA, 0.0}, {"B", kB, 0.0}});
  spec.departure_times_s = flight::hourly_departures(0.0, 3600.0 * (kDays * 24 - 2));
  // Repeat the period to reach the requested number of flights per direction.
  const auto per_direction = static_cast<std::size_t>(state.range(1));
  const std::size_t base = spec.departure_times_s.size();
  for (std::size_t i = base; i < per_direction; ++i)
    spec.departure_times_s.push_back(spec.departure_times_s[i % base]);
  spec.departure_times_s.resize(per_direction);
  spec.threads = static_cast<unsigned>(state.range(0));
  std::size_t flights = 0;
  // CPU time of the whole process (all workers): independent of other load on the machine.
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) {
    const flight::FlightTable t = flight::compute_flight_table(spec, f.wind, f.aircraft, f.profile);
    flights += t.rows.size();
    benchmark::DoNotOptimize(t.rows.data());
  }
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  state.SetItemsProcessed(static_cast<int64_t>(flights));
  state.counters["flights/s"] =
      benchmark::Counter(static_cast<double>(flights), benchmark::Counter::kIsRate);
  state.counters["cpu_us/flight"] = 1e6 * cpu_s / static_cast<double>(flights);
}
BENCHMARK(BM_FlightTable)
    ->Args({1, 50000})
    ->Args({2, 50000})
    ->Args({2, 500000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
