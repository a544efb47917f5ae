#include "planning/plan_profile.hpp"

#include <cstddef>

namespace vertisim::planning {

PlanProfile plan_profile(const sdk::RunPlan& run) {
  const sdk::PlanningInputs& in = run.inputs;
  PlanProfile p;
  const int V = in.vertiports;
  if (V < 1 || in.steps < 1) return p;
  p.vertiports = V;
  const auto v = static_cast<std::size_t>(V);
  p.fleet_at_start.assign(v, 0);
  for (const sdk::StartingAircraft& a : sdk::fleet_at_start(run))
    if (a.vertiport >= 0 && a.vertiport < V)
      ++p.fleet_at_start[static_cast<std::size_t>(a.vertiport)];
  p.flights_planned.assign(v * v, 0);
  p.flights_demanded.assign(v * v, 0);
  for (const sdk::PlannedFlight& f : run.plan.flights)
    if (f.origin >= 0 && f.origin < V && f.destination >= 0 && f.destination < V)
      p.flights_planned[static_cast<std::size_t>(f.origin) * v +
                        static_cast<std::size_t>(f.destination)] += f.count;
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j) {
      if (i == j) continue;
      long long n = 0;
      for (int t = 0; t < in.steps; ++t) n += in.flight_demand[in.index(i, j, t)];
      p.flights_demanded[static_cast<std::size_t>(i) * v + static_cast<std::size_t>(j)] = n;
    }
  const sdk::PlanOccupancy occ = sdk::plan_occupancy(in, run.plan);
  auto peak = [&](const std::vector<int>& counts, std::vector<int>& value, std::vector<int>& step) {
    value.assign(v, 0);
    step.assign(v, 0);
    for (int i = 0; i < V; ++i)
      for (int t = 0; t < in.steps; ++t) {
        const int n = counts[static_cast<std::size_t>(i) * static_cast<std::size_t>(in.steps) +
                             static_cast<std::size_t>(t)];
        if (n > value[static_cast<std::size_t>(i)]) {
          value[static_cast<std::size_t>(i)] = n;
          step[static_cast<std::size_t>(i)] = t;
        }
      }
  };
  if (occ.steps == in.steps) {
    peak(occ.charging, p.charger_peak, p.charger_peak_step);
    peak(occ.ground, p.ground_peak, p.ground_peak_step);
  }
  return p;
}

}  // namespace vertisim::planning
