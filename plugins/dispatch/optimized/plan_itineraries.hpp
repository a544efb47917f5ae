#pragma once
// The exact decomposition of a fleet plan's flow into aircraft itineraries (docs/plugins.md,
// dispatch.optimized; docs/architecture.md §5.5, "Replay").
//
// A verified plan is an integer circulation on the (vertiport i, SoC level k, step t) network:
// flights u_ij^k(t) from (i, k, t) to (j, k - κ, t + τ), charge sessions from (i, x, t) to
// (i, y, t + d) and idle arcs (i, k, t) -> (i, k, t + 1). decompose_plan() walks the steps
// t = 0 .. steps - 1 with one itinerary per aircraft of sdk::fleet_at_start() (itinerary a is
// starting entry a). At a node (i, k, t) the aircraft present are those idle there since an
// earlier step, those whose arc ends there at t (end_step == t) and the starting aircraft whose
// available_step is t. Every unit of a flight's or charge's count that starts at (i, k, t) takes
// one of them, exactly at level k: the one that arrived there first, then the lowest index; the
// others stay idle. Within a node, flights go first (in the plan's record order), then charge
// sessions. An arc whose end_step is at or past the day's end (it crosses into the next day) ends
// its itinerary.
//
// A node with fewer aircraft than units leaving it means the plan's flows do not balance: a
// std::runtime_error names the vertiport index, level, step and both counts. A record outside
// the plan's grid (vertiport, step or level out of range, a flight that goes nowhere, a session
// that does not raise the level) is a std::runtime_error too.
//
// For a balanced plan the itineraries use every planned arc exactly as often as the plan says,
// and each begins where its aircraft starts and goes on from where its previous arc ended.

#include <vector>

#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::plugins {

// One unit of a planned flight's or charge session's count.
struct PlanArc {
  bool flight = true;
  int record = 0;  // index into Plan::flights (flight) or Plan::charges (session)
  int vertiport = 0;
  int destination = -1;  // flights only
  int step = 0;          // departure or session start
  int level = 0;         // level at the start (a flight's level, a session's from_level)
  int to_level = 0;      // sessions only
  sdk::ArcEnd end;       // sdk::arc_end() of the record
  int aircraft = -1;     // the itinerary that flies it
};

struct PlanItineraries {
  std::vector<sdk::StartingAircraft> start;   // itinerary a starts as sdk::fleet_at_start()[a]
  std::vector<PlanArc> arcs;                  // every unit, by start step (the walk's order)
  std::vector<std::vector<int>> itineraries;  // per aircraft: indices into `arcs`, in time order
};

PlanItineraries decompose_plan(const sdk::RunPlan& run);

}  // namespace vertisim::plugins
