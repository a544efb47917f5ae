#include "vertisim/sdk/fleet_planner.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vertisim::sdk {

int PlanningInputs::charge_steps(int from_level, int to_level) const {
  if (from_level < 0 || to_level > soc_levels || from_level >= to_level ||
      static_cast<int>(charge_time_s.size()) < soc_levels || !(step_s > 0.0))
    return -1;
  double sum = 0.0;
  for (int k = from_level + 1; k <= to_level; ++k)
    sum += charge_time_s[static_cast<std::size_t>(k - 1)];
  if (!std::isfinite(sum)) return -1;
  const double q = sum / step_s;
  if (!(q < 1e9)) return -1;  // beyond any day: unreachable in practice, and no int overflow
  // A relative epsilon so that 600 s on 300 s steps is 2 steps, not 3 after rounding noise.
  return std::max(1, static_cast<int>(std::ceil(q - 1e-9 * std::max(1.0, q))));
}

namespace {

ArcEnd ending(const PlanningInputs& in, int vertiport, int level, int start, int length) {
  ArcEnd e;
  e.vertiport = vertiport;
  e.soc_level = level;
  e.length = length;
  e.end_step = start + length;
  if (in.steps > 0) {
    const int r = e.end_step % in.steps;
    e.step = r < 0 ? r + in.steps : r;
  } else {
    e.step = e.end_step;
  }
  e.crosses_day_end = e.end_step >= in.steps;
  return e;
}

}  // namespace

ArcEnd arc_end(const PlanningInputs& in, const PlannedFlight& f) {
  const std::size_t q = in.index(f.origin, f.destination, f.departure_step);
  return ending(in, f.destination, std::max(0, f.soc_level - in.flight_levels[q]), f.departure_step,
                in.flight_steps[q]);
}

ArcEnd arc_end(const PlanningInputs& in, const PlannedCharge& c) {
  return ending(in, c.vertiport, c.to_level, c.start_step,
                std::max(in.charge_steps(c.from_level, c.to_level), 1));
}

std::vector<StartingAircraft> fleet_at_start(const RunPlan& run) {
  const PlanningInputs& in = run.inputs;
  const Plan& plan = run.plan;
  std::vector<StartingAircraft> fleet;
  const int levels = in.soc_levels + 1;
  for (std::size_t q = 0; q < plan.initial_idle.size(); ++q)
    for (int n = 0; n < plan.initial_idle[q]; ++n)
      fleet.push_back({static_cast<int>(q) / levels, static_cast<int>(q) % levels, 0});
  for (const auto& f : plan.flights) {
    const ArcEnd e = arc_end(in, f);
    if (!e.crosses_day_end) continue;
    for (int n = 0; n < f.count; ++n)
      fleet.push_back({e.vertiport, e.soc_level, e.end_step - in.steps});
  }
  for (const auto& c : plan.charges) {
    const ArcEnd e = arc_end(in, c);
    if (!e.crosses_day_end) continue;
    for (int n = 0; n < c.count; ++n)
      fleet.push_back({e.vertiport, e.soc_level, e.end_step - in.steps});
  }
  return fleet;
}

}  // namespace vertisim::sdk
