// Fleet-size MILP: one solve per benchmark (model building included) of the synthetic paper-size
// instance of tests/planner/planner_instances.hpp: 288 five-minute steps, K levels of 80 %/K
// above a 20 % reserve, ADD 500 passengers per vertiport and day aggregated into flights by the
// 4-passengers-or-5-minutes rule, τ and κ varying by hour, γ_k from the 350 kW x 0.9 charger with
// its taper above 20 % SoC ("full" = 99.5 %).
//
//   bench_planner --benchmark_filter='Paper/2/32'       the paper-size instance
//   VERTISIM_BENCH_TIME_LIMIT=600 bench_planner         raise the per-solve limit (default 300 s)
//
// Counters: fleet, flights, status (0 optimal, 1 feasible, 2 infeasible, 3 time limit, 4 error),
// rows / cols / int_cols of the formulation, lp (root LP bound), bound (best bound), gap,
// fleet_lb / flights_lb (proven lower bounds), build / lp_s / dive_s / mip_s / coarse_s (seconds
// per phase; coarse_s: the K/2-level pass, which includes its own phases).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "fleet_milp.hpp"
#include "planner_instances.hpp"

namespace {

using namespace vertisim;
using plugins::planner::Formulation;

double time_limit() {
  const char* env = std::getenv("VERTISIM_BENCH_TIME_LIMIT");
  return env ? std::atof(env) : 300.0;
}

void solve(benchmark::State& state, int vertiports, int levels, Formulation formulation,
           int chargers) {
  test::PaperInstanceOptions o;
  o.vertiports = vertiports;
  o.levels = levels;
  o.chargers = chargers;
  const sdk::PlanningInputs in = test::paper_instance(o);
  plugins::planner::MilpOptions opt;
  opt.formulation = formulation;
  opt.time_limit_s = time_limit();
  opt.log_level = 0;
  plugins::planner::MilpReport r;
  for (auto _ : state) {
    r = plugins::planner::solve_fleet_milp_report(in, opt);
    state.SetIterationTime(r.plan.solve_s);
  }
  long long flights = 0, demanded = 0;
  for (const auto& f : r.plan.flights) flights += f.count;
  for (int f : in.flight_demand) demanded += f;
  state.counters["fleet"] = r.plan.fleet_size;
  state.counters["flights"] = static_cast<double>(flights);
  state.counters["demand"] = static_cast<double>(demanded);
  state.counters["status"] = static_cast<double>(r.plan.status);
  state.counters["rows"] = static_cast<double>(r.plan.rows);
  state.counters["cols"] = static_cast<double>(r.plan.columns);
  state.counters["int_cols"] = static_cast<double>(r.plan.integer_columns);
  state.counters["lp"] = r.lp_bound;
  state.counters["bound"] = r.plan.best_bound;
  state.counters["gap"] = r.plan.relative_gap;
  state.counters["fleet_lb"] = r.fleet_lower_bound;
  state.counters["flights_lb"] = static_cast<double>(r.flights_lower_bound);
  state.counters["dive_s"] = r.dive_s;
  state.counters["coarse_s"] = r.coarse_s;
  state.counters["build"] = r.build_s;
  state.counters["lp_s"] = r.lp_s;
  state.counters["mip_s"] = r.mip_s;
  state.SetLabel(std::string(sdk::to_string(r.plan.status)) +
                 (r.verification.empty() ? "" : " VERIFICATION FAILED: " + r.verification.front()));
}

void BM_Paper(benchmark::State& state) {
  solve(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
        Formulation::strengthened, -1);
}
BENCHMARK(BM_Paper)
    ->ArgNames({"V", "K"})
    ->Args({2, 8})
    ->Args({2, 16})
    ->Args({2, 32})
    ->Args({3, 8})
    ->Args({5, 8})
    ->Args({3, 32})
    ->Args({5, 32})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

// The same instances with the plain formulation (every column, all integer, no bounds).
void BM_PaperPlain(benchmark::State& state) {
  solve(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
        Formulation::plain, -1);
}
BENCHMARK(BM_PaperPlain)
    ->ArgNames({"V", "K"})
    ->Args({2, 8})
    ->Args({2, 32})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

// Two chargers per vertiport (charger-capacity rows).
void BM_PaperChargers(benchmark::State& state) {
  solve(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
        Formulation::strengthened, 2);
}
BENCHMARK(BM_PaperChargers)
    ->ArgNames({"V", "K"})
    ->Args({2, 16})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
