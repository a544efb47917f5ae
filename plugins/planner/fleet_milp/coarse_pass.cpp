#include "coarse_pass.hpp"

#include <algorithm>
#include <deque>
#include <unordered_map>
#include <utility>

namespace vertisim::plugins::planner {

sdk::PlanningInputs coarse_inputs(const sdk::PlanningInputs& in) {
  sdk::PlanningInputs c = in;
  c.soc_levels = in.soc_levels / 2;
  c.level_soc = 2.0 * in.level_soc;
  for (int& kappa : c.flight_levels) kappa = (kappa + 1) / 2;
  c.charge_time_s.assign(static_cast<std::size_t>(c.soc_levels), 0.0);
  for (int k = 1; k <= c.soc_levels; ++k)
    c.charge_time_s[static_cast<std::size_t>(k - 1)] =
        in.charge_time_s[static_cast<std::size_t>(2 * k - 2)] +
        in.charge_time_s[static_cast<std::size_t>(2 * k - 1)];
  return c;
}

// Aircraft follow the coarse arcs from pools per (vertiport, coarse level), first in first out;
// each keeps a fine level of at least twice its coarse one.
std::optional<LiftedSchedule> lift_schedule(const sdk::PlanningInputs& fine,
                                            const sdk::PlanningInputs& coarse,
                                            const sdk::Plan& plan) {
  const int S = fine.steps, V = fine.vertiports, Kc = coarse.soc_levels;
  sdk::RunPlan run;
  run.inputs = coarse;
  run.plan = plan;
  const std::vector<sdk::StartingAircraft> start = sdk::fleet_at_start(run);
  std::vector<std::vector<const sdk::PlannedFlight*>> flights_at(static_cast<std::size_t>(S));
  std::vector<std::vector<const sdk::PlannedCharge*>> charges_at(static_cast<std::size_t>(S));
  for (const sdk::PlannedFlight& f : plan.flights)
    flights_at[static_cast<std::size_t>(f.departure_step)].push_back(&f);
  for (const sdk::PlannedCharge& c : plan.charges)
    charges_at[static_cast<std::size_t>(c.start_step)].push_back(&c);
  struct Craft {
    int vertiport, coarse, fine, free_step;
  };
  auto key = [&](int i, int k, int avail) {
    return (static_cast<long long>(i) * (Kc + 1) + k) * (2LL * S + 1) + avail;
  };
  for (const sdk::StartingAircraft& a : start)
    if (a.available_step < 0 || a.available_step >= S) return std::nullopt;  // an arc over a day
  std::vector<int> fine_start(start.size());
  for (std::size_t a = 0; a < start.size(); ++a) fine_start[a] = 2 * start[a].soc_level;
  LiftedSchedule out;
  for (int pass = 0; pass <= fine.soc_levels + 1; ++pass) {
    out = LiftedSchedule{};
    std::vector<Craft> craft(start.size());
    for (std::size_t a = 0; a < start.size(); ++a)
      craft[a] = {start[a].vertiport, start[a].soc_level, fine_start[a], start[a].available_step};
    // pool[(i * (Kc + 1) + k')]: aircraft idle there, in arrival order.
    std::vector<std::deque<int>> pool(static_cast<std::size_t>(V) *
                                      static_cast<std::size_t>(Kc + 1));
    auto pool_of = [&](int i, int k) -> std::deque<int>& {
      return pool[static_cast<std::size_t>(i) * static_cast<std::size_t>(Kc + 1) +
                  static_cast<std::size_t>(k)];
    };
    std::vector<std::vector<int>> arriving(static_cast<std::size_t>(S));
    for (std::size_t a = 0; a < craft.size(); ++a)
      arriving[static_cast<std::size_t>(craft[a].free_step)].push_back(static_cast<int>(a));
    auto take = [&](int i, int k) -> int {
      std::deque<int>& q = pool_of(i, k);
      if (q.empty()) return -1;
      const int a = q.front();
      q.pop_front();
      return a;
    };
    auto leave = [&](int a, int step) {  // the aircraft becomes idle again at `step`
      craft[static_cast<std::size_t>(a)].free_step = step;
      if (step < S) arriving[static_cast<std::size_t>(step)].push_back(a);
    };
    for (int t = 0; t < S; ++t) {
      for (int a : arriving[static_cast<std::size_t>(t)]) {
        const Craft& c = craft[static_cast<std::size_t>(a)];
        pool_of(c.vertiport, c.coarse).push_back(a);
      }
      for (const sdk::PlannedFlight* f : flights_at[static_cast<std::size_t>(t)])
        for (int n = 0; n < f->count; ++n) {
          const int a = take(f->origin, f->soc_level);
          if (a < 0) return std::nullopt;
          Craft& c = craft[static_cast<std::size_t>(a)];
          const std::size_t ix = fine.index(f->origin, f->destination, t);
          const int kappa = fine.flight_levels[ix];
          if (c.fine < std::max(1, kappa)) return std::nullopt;
          out.flights.push_back({f->origin, f->destination, t, c.fine, 1});
          c.vertiport = f->destination;
          c.fine -= kappa;
          c.coarse = f->soc_level - coarse.flight_levels[ix];
          leave(a, t + fine.flight_steps[ix]);
        }
      for (const sdk::PlannedCharge* g : charges_at[static_cast<std::size_t>(t)])
        for (int n = 0; n < g->count; ++n) {
          const int a = take(g->vertiport, g->from_level);
          if (a < 0) return std::nullopt;
          Craft& c = craft[static_cast<std::size_t>(a)];
          const int d = coarse.charge_steps(g->from_level, g->to_level);
          const int target = std::min(fine.soc_levels, 2 * g->to_level);
          if (c.fine < target) {
            const int df = fine.charge_steps(c.fine, target);
            if (df < 0 || df > d) return std::nullopt;
            out.charges.push_back({g->vertiport, t, c.fine, target, 1});
            c.fine = target;
          }
          c.coarse = g->to_level;
          leave(a, t + d);
        }
    }
    // The day's end states against the start states: the same multiset in coarse terms.
    std::unordered_multimap<long long, std::size_t> starts;
    for (std::size_t a = 0; a < start.size(); ++a)
      starts.emplace(key(start[a].vertiport, start[a].soc_level, start[a].available_step), a);
    std::vector<int> next = fine_start;
    for (const Craft& c : craft) {
      const int avail = c.free_step >= S ? c.free_step - S : 0;
      const auto it = starts.find(key(c.vertiport, c.coarse, avail));
      if (it == starts.end()) return std::nullopt;
      next[it->second] = std::max(next[it->second], c.fine);
      starts.erase(it);
    }
    if (next == fine_start) return out;
    fine_start = std::move(next);
  }
  return std::nullopt;
}

}  // namespace vertisim::plugins::planner
