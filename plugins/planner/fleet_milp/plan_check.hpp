#pragma once
// Plans without a solver: the flows of a plan through the time-expanded network, its checks and
// its assembly from solver columns. Includes no COIN header.
//
// Declared in fleet_milp.hpp (the public API) and defined in plan_check.cpp: check_inputs,
// structural_infeasibilities, aircraft_at_cuts, verify_plan.
//
// Indices as in fleet_model.hpp: vertiports i in [0, V), steps t in [0, S) modulo S, levels k in
// [0, K], L = K + 1. Cut c lies between step c - 1 and step c (cut 0: the end of the day).

#include <cstddef>
#include <string>
#include <vector>

#include "fleet_milp.hpp"
#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::plugins::planner {

// Flows of a plan: what arrives, leaves and spans each cut. Counts are aircraft.
struct Flows {
  int S = 0, V = 0, L = 0;
  std::vector<long long> in, out;     // (i * L + k) * S + t: arriving / leaving node (i, k, t)
  std::vector<long long> spanning;    // per cut c: aircraft on a flight or charge across it
  std::vector<long long> occupancy;   // i * S + t: sessions in progress
  std::vector<long long> ground;      // i * S + t: charging, boarding or landing (not idle)
  std::vector<long long> served;      // flights per (i, j, t), PlanningInputs::index order
  std::vector<std::string> problems;  // malformed records (at most max_problems)
  long long flights = 0;              // Σ count of the plan's flights

  std::size_t node(int i, int k, int t) const {
    return (static_cast<std::size_t>(i) * static_cast<std::size_t>(L) +
            static_cast<std::size_t>(k)) *
               static_cast<std::size_t>(S) +
           static_cast<std::size_t>(t);
  }
};

// The flows of plan's flights and charges (initial idle is not read). Records out of range are
// skipped and described in Flows::problems; the inputs must have passed check_inputs().
Flows compute_flows(const sdk::PlanningInputs& in, const sdk::Plan& plan, std::size_t max_problems);

// Smallest initial idle per (i, k), flattened as i * L + k, that keeps every idle count
// n(i, k, t) >= 0 over the day.
std::vector<int> minimal_initial_idle(const Flows& f);

// Aircraft at each cut c in [0, S): idle at the start of step c (from plan.initial_idle on)
// plus the flights and sessions spanning the cut.
std::vector<int> cut_counts(const sdk::PlanningInputs& in, const sdk::Plan& plan, const Flows& f);

// A schedule before it becomes a Plan: records may repeat (they are merged).
struct Schedule {
  std::vector<sdk::PlannedFlight> flights;
  std::vector<sdk::PlannedCharge> charges;
};

// Merges and sorts the records of `s` into plan.flights and plan.charges, then derives
// plan.initial_idle (the least that keeps every idle count >= 0), plan.fleet_size (aircraft at
// the cut before step 0, or the paper's count when !opt.count_boundary_aircraft) and
// plan.objective (fleet + opt.flight_weight · flights). Nothing else of `plan` is touched.
void assemble_plan(const sdk::PlanningInputs& in, const MilpOptions& opt, Schedule s,
                   sdk::Plan& plan);

// Σ count over plan.flights.
long long flight_count(const sdk::Plan& plan);

}  // namespace vertisim::plugins::planner
