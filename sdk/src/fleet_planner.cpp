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

PlanOccupancy plan_occupancy(const PlanningInputs& in, const Plan& plan) {
  PlanOccupancy occ;
  const int S = in.steps, V = in.vertiports, L = in.soc_levels + 1;
  if (S < 1 || V < 1 || L < 1) return occ;
  occ.steps = S;
  const auto cells = static_cast<std::size_t>(V) * static_cast<std::size_t>(S);
  occ.charging.assign(cells, 0);
  occ.ground.assign(cells, 0);
  auto at = [&](int i, long long t) {
    const long long r = t % S;
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(S) +
           static_cast<std::size_t>(r < 0 ? r + S : r);
  };
  // Net idle change per (vertiport, level, step): arcs ending there minus arcs leaving.
  std::vector<long long> net(
      static_cast<std::size_t>(V) * static_cast<std::size_t>(L) * static_cast<std::size_t>(S), 0);
  auto node = [&](int i, int k, int t) {
    return (static_cast<std::size_t>(i) * static_cast<std::size_t>(L) +
            static_cast<std::size_t>(k)) *
               static_cast<std::size_t>(S) +
           static_cast<std::size_t>(t);
  };
  auto vertiport_ok = [&](int i) { return i >= 0 && i < V; };
  auto step_ok = [&](int t) { return t >= 0 && t < S; };
  auto level_ok = [&](int k) { return k >= 0 && k < L; };
  for (const PlannedFlight& f : plan.flights) {
    if (!vertiport_ok(f.origin) || !vertiport_ok(f.destination) || f.origin == f.destination ||
        !step_ok(f.departure_step) || !level_ok(f.soc_level) || f.count < 1)
      continue;
    const ArcEnd e = arc_end(in, f);
    occ.ground[at(f.origin, f.departure_step)] += f.count;
    occ.ground[at(e.vertiport, static_cast<long long>(e.end_step) - 1)] += f.count;
    net[node(f.origin, f.soc_level, f.departure_step)] -= f.count;
    net[node(e.vertiport, e.soc_level, e.step)] += f.count;
  }
  for (const PlannedCharge& c : plan.charges) {
    if (!vertiport_ok(c.vertiport) || !step_ok(c.start_step) || !level_ok(c.from_level) ||
        !level_ok(c.to_level) || c.from_level >= c.to_level || c.count < 1 ||
        in.charge_steps(c.from_level, c.to_level) < 0)
      continue;
    const ArcEnd e = arc_end(in, c);
    for (int s = 0; s < e.length; ++s) {
      occ.charging[at(c.vertiport, static_cast<long long>(c.start_step) + s)] += c.count;
      occ.ground[at(c.vertiport, static_cast<long long>(c.start_step) + s)] += c.count;
    }
    net[node(c.vertiport, c.from_level, c.start_step)] -= c.count;
    net[node(c.vertiport, c.to_level, e.step)] += c.count;
  }
  // Idle through step t: what was idle at its start, plus what arrived, minus what left.
  for (int i = 0; i < V; ++i)
    for (int k = 0; k < L; ++k) {
      const std::size_t q =
          static_cast<std::size_t>(i) * static_cast<std::size_t>(L) + static_cast<std::size_t>(k);
      long long idle = q < plan.initial_idle.size() ? plan.initial_idle[q] : 0;
      for (int t = 0; t < S; ++t) {
        idle += net[node(i, k, t)];
        occ.ground[at(i, t)] += static_cast<int>(idle);
      }
    }
  return occ;
}

}  // namespace vertisim::sdk
