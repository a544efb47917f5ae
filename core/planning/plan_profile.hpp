#pragma once
// What a plan asks of each vertiport and each route: the aircraft whose day starts there, the
// flights per ordered pair against those demanded (the rest reposition aircraft), and the peak
// use of chargers and parking pads against the limits. `vertisim plan` prints it and writes it to
// plan_summary.json; it reads the plan alone (no solver).

#include <vector>

#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::planning {

struct PlanProfile {
  int vertiports = 0;
  // Per vertiport: aircraft idle there at step 0 plus those whose arc across the day's end
  // ends there (sdk::fleet_at_start); they add up to the fleet.
  std::vector<int> fleet_at_start;
  // Per ordered pair, i * vertiports + j (0 on the diagonal).
  std::vector<long long> flights_planned;
  std::vector<long long> flights_demanded;
  // Per vertiport: the most charge sessions in progress in one step and the most aircraft on
  // the ground in one step (sdk::plan_occupancy's counts), with the step where each peak first
  // occurs.
  std::vector<int> charger_peak, charger_peak_step;
  std::vector<int> ground_peak, ground_peak_step;
};

PlanProfile plan_profile(const sdk::RunPlan& run);

}  // namespace vertisim::planning
