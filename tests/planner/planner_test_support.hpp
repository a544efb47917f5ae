#pragma once
// What the planner tests share: quiet solver options with a generous limit, and the number of
// flights of a plan (plan_check's flight_count, the one the solver itself uses).

#include "fleet_milp.hpp"
#include "plan_check.hpp"

namespace vertisim::plugins::planner {

inline MilpOptions options(Formulation f = Formulation::strengthened) {
  MilpOptions o;
  o.formulation = f;
  o.time_limit_s = 60.0;
  o.log_level = 0;
  return o;
}

inline long long flights_of(const sdk::Plan& plan) {
  return flight_count(plan);
}

}  // namespace vertisim::plugins::planner
