#pragma once
// What the planner tests share: quiet solver options with a limit that is never reached, the number
// of flights of a plan (plan_check's flight_count, the one the solver itself uses), and the
// hand-solved shuttle instance.

#include "fleet_milp.hpp"
#include "plan_check.hpp"
#include "planner_instances.hpp"

#include <utility>
#include <vector>

namespace vertisim::plugins::planner {

inline MilpOptions options(Formulation f = Formulation::strengthened) {
  MilpOptions o;
  o.formulation = f;
  // The largest limit the plugin accepts: a verdict must not depend on how fast the machine is
  // (every stage budget is a share of it or a node count). Tests of the limit set their own,
  // on a FakeClock.
  o.time_limit_s = 1e6;
  o.log_level = 0;
  return o;
}

inline long long flights_of(const sdk::Plan& plan) {
  return flight_count(plan);
}

// Two vertiports, 24 one-hour steps, `per_hour` flights each way every hour, τ = 1 step (an
// aircraft landing in step t+1 may leave again in step t+1), κ levels per flight. With K = 2,
// κ = 1 and 1800 s per level the optimum is 3 aircraft and 48 flights (proven by hand in
// fleet_milp_test.cpp, OneFlightPerHourEachWayNeedsThreeAircraft).
inline sdk::PlanningInputs shuttle(int levels, int kappa, std::vector<double> gamma_s,
                                   int per_hour = 1) {
  sdk::PlanningInputs in = test::blank_instance(2, 24, levels, 1, kappa, 3600.0);
  for (int t = 0; t < 24; ++t) {
    in.flight_demand[in.index(0, 1, t)] = per_hour;
    in.flight_demand[in.index(1, 0, t)] = per_hour;
  }
  in.charge_time_s = std::move(gamma_s);
  return in;
}

}  // namespace vertisim::plugins::planner
