#pragma once
// FleetPlanner: the offline optimizer of the paper (§IV-B). Given a day's flight demand and the
// time-varying flight times and energy use on a grid of time steps and SoC levels, it finds the
// smallest fleet with a flight and charging schedule that serves the demand, periodically (the
// state at the end of the day equals the state at its start).
//
// The host builds PlanningInputs (from the demand, flight-table and charger plugins) and hands
// the resulting Plan to the dispatch policy; `vertisim plan` runs the planner alone.

#include <cstdint>
#include <string>
#include <vector>

#include "vertisim/sdk/plugin.hpp"

namespace vertisim::sdk {

// Everything the MILP reads. Indices: vertiports i, j in [0, vertiports); departure steps t in
// [0, steps); SoC levels k in [0, soc_levels], level 0 = the reserve, level soc_levels = full.
struct PlanningInputs {
  int vertiports = 0;
  int steps = 0;             // time steps in the (periodic) day, e.g. 288
  double step_s = 300.0;     // length of one step
  int soc_levels = 0;        // K: number of SoC levels above the reserve
  double reserve_soc = 0.2;  // SoC of level 0
  double level_soc = 0.025;  // SoC per level: reserve + K * level_soc = 1
  // Per (i, j, t), flattened as (i * vertiports + j) * steps + t; zero on the diagonal.
  std::vector<int> flight_demand;  // f_ij^t: flights that must depart in step t
  std::vector<int>
      flight_steps;  // τ_ij^t: steps from departure to availability at j (>= 1), rounded up
  std::vector<int> flight_levels;  // κ_ij^t: SoC levels used, rounded up
  // γ_k for k = 1..K, stored at index k-1: seconds to charge from level k-1 to level k.
  std::vector<double> charge_time_s;
  std::vector<int> chargers;  // per vertiport; a negative value means no limit
  // Per vertiport: aircraft on the ground at once (idle, charging, boarding for a departure in
  // the step, or landing for an arrival at the next step); negative or absent: no limit.
  std::vector<int> parking_pads;

  // SoC of level k, as a fraction of capacity; exactly 1 at level soc_levels (the sum
  // reserve + K · level_soc may round above 1).
  double soc_of_level(int k) const { return k >= soc_levels ? 1.0 : reserve_soc + k * level_soc; }
  // Steps a charge session from level x to level y > x occupies:
  // max(1, ceil(Σ_{k=x+1..y} γ_k / step_s)); -1 when a γ_k on the way is not finite.
  int charge_steps(int from_level, int to_level) const;

  std::size_t index(int i, int j, int t) const {
    return (static_cast<std::size_t>(i) * static_cast<std::size_t>(vertiports) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(steps) +
           static_cast<std::size_t>(t);
  }
};

struct PlannedFlight {
  int origin = 0;
  int destination = 0;
  int departure_step = 0;
  int soc_level = 0;  // level at departure
  int count = 1;      // aircraft departing together with this level
};

struct PlannedCharge {
  int vertiport = 0;
  int start_step = 0;
  int from_level = 0;
  int to_level = 0;
  int count = 1;
};

enum class PlanStatus : std::uint8_t {
  optimal,
  feasible,
  infeasible,
  time_limit_no_solution,
  error
};

constexpr const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::optimal: return "optimal";
    case PlanStatus::feasible: return "feasible";
    case PlanStatus::infeasible: return "infeasible";
    case PlanStatus::time_limit_no_solution: return "time_limit_no_solution";
    case PlanStatus::error: return "error";
  }
  return "unknown";
}

struct Plan {
  PlanStatus status = PlanStatus::error;
  std::string message;  // why infeasible, what limit was hit, ...
  int fleet_size = 0;
  // Aircraft idle at step 0 per (vertiport, level), flattened as i * (soc_levels + 1) + k.
  std::vector<int> initial_idle;
  std::vector<PlannedFlight> flights;
  std::vector<PlannedCharge> charges;
  // Solver statistics.
  double objective = 0.0;
  double best_bound = 0.0;
  double relative_gap = 0.0;
  double solve_s = 0.0;  // model building included
  std::int64_t rows = 0;
  std::int64_t columns = 0;
  std::int64_t integer_columns = 0;
};

// Where a planned arc (a flight or a charge session) ends on the periodic day of `inputs`: the
// one definition the planner, the host and plan-driven dispatch share.
struct ArcEnd {
  int vertiport = 0;  // where the aircraft is when the arc ends (a flight's destination)
  int soc_level = 0;  // its level then: a flight's level minus κ (at least 0), a session's target
  int length = 0;     // steps the arc lasts: τ_ij^t, or the session's charge_steps() (at least 1)
  int end_step = 0;   // start step + length, not wrapped: the aircraft is free from this step on
  int step = 0;       // end_step wrapped into the day, in [0, steps)
  bool crosses_day_end = false;  // end_step >= steps: the arc spans the cut before step 0
};
// A flight departing in step f.departure_step (in [0, steps)) at level f.soc_level; τ and κ of
// its (origin, destination, step). f.count is not read.
ArcEnd arc_end(const PlanningInputs& inputs, const PlannedFlight& f);
// A session starting in step c.start_step from c.from_level to c.to_level; its length is
// inputs.charge_steps(), or 1 when that is negative (an unreachable target). c.count is not
// read.
ArcEnd arc_end(const PlanningInputs& inputs, const PlannedCharge& c);

// What a plan keeps busy at each vertiport in each step, counted as the planner's charger and
// parking limits count it (docs/optimizer.md §1). Indexed i * steps + t.
struct PlanOccupancy {
  int steps = 0;
  std::vector<int> charging;  // charge sessions in progress during step t
  // Aircraft on the ground during step t: idle through the step (Plan::initial_idle carried
  // along the day), charging, boarding a departure of step t, or landing for an arrival at
  // step t + 1. Conservative: a pad that serves a departure early in the step and an arrival
  // late in it counts twice.
  std::vector<int> ground;
};
// Records outside the grid (a vertiport, step or level out of range) are skipped; verify the
// plan first to have them reported.
PlanOccupancy plan_occupancy(const PlanningInputs& inputs, const Plan& plan);

// A plan together with the grid it was made on: what a plan-driven dispatch policy reads
// (NetworkView::plan()). Step t starts at t * inputs.step_s seconds after the scenario start.
struct RunPlan {
  PlanningInputs inputs;
  Plan plan;
};

// The aircraft of a plan at the start of its day, one entry per aircraft: those idle at step 0
// (Plan::initial_idle) and those whose flight or charge session crosses the end of the periodic
// day, placed where and with the level at which that arc ends (the first simulated day begins
// in the plan's steady state). Their count is the plan's fleet size.
struct StartingAircraft {
  int vertiport = 0;
  int soc_level = 0;
  int available_step = 0;  // 0 for idle aircraft, the arc's end step for the others
};
std::vector<StartingAircraft> fleet_at_start(const RunPlan& plan);

class VERTISIM_SDK_EXPORT FleetPlanner : public Plugin {
 public:
  static constexpr PluginKind kind = PluginKind::planner;
  virtual Plan plan(const PlanningInputs& inputs) = 0;
};

}  // namespace vertisim::sdk
