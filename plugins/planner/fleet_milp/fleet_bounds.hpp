#pragma once
// Lower bounds on the fleet and the flights that need no branching (docs/optimizer.md §3).
// Declared in fleet_milp.hpp (the public API) and defined in fleet_bounds.cpp:
// energy_free_fleet_bound, deficit_fleet_without_repositioning.

#include "deadline.hpp"
#include "fleet_milp.hpp"
#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::plugins::planner {

// The LP of energy_free_fleet_bound() (a min-cost circulation on the (vertiport, step) network
// with lower bounds f_ij^t on the flight arcs; its LP is integral), solved with CLP's primal
// simplex within `deadline` (not started when it has passed). Returns its optimum in aircraft
// (fractional only by CLP's tolerances), or -1 when CLP did not prove it optimal. Counted in
// rep's lp_solves, lp_stopped and lp_deadline_stops when rep is given. The caller holds
// cbc_mutex() and has checked the inputs.
double energy_free_lp(const sdk::PlanningInputs& in, const Deadline& deadline,
                      MilpReport* rep = nullptr);

// The least number of flights of a schedule whose flights LP (or branch-and-cut bound) is `lp`
// flights: its ceiling, with a tolerance of 1e-4 · |lp| for CLP's and CBC's. With two
// vertiports the number is even: over a periodic day each vertiport sees as many departures as
// arrivals (sum its flow balance over the day), so there are as many flights A -> B as B -> A.
// 0 when lp is not a positive finite number.
long long flights_at_least(const sdk::PlanningInputs& in, double lp);

}  // namespace vertisim::plugins::planner
