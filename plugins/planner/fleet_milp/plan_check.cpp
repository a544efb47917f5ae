#include "plan_check.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "fleet_model.hpp"
#include "text.hpp"

namespace vertisim::plugins::planner {

Flows compute_flows(const sdk::PlanningInputs& in, const sdk::Plan& plan,
                    std::size_t max_problems) {
  Flows f;
  f.S = in.steps;
  f.V = in.vertiports;
  f.L = in.soc_levels + 1;
  const std::size_t nodes =
      static_cast<std::size_t>(f.V) * static_cast<std::size_t>(f.L) * static_cast<std::size_t>(f.S);
  f.in.assign(nodes, 0);
  f.out.assign(nodes, 0);
  f.spanning.assign(static_cast<std::size_t>(f.S), 0);
  f.occupancy.assign(static_cast<std::size_t>(f.V) * static_cast<std::size_t>(f.S), 0);
  f.ground.assign(f.occupancy.size(), 0);
  auto ground = [&](int i, long long t) -> long long& {
    return f.ground[static_cast<std::size_t>(i) * static_cast<std::size_t>(f.S) +
                    static_cast<std::size_t>(wrap(t, f.S))];
  };
  f.served.assign(in.flight_demand.size(), 0);
  auto problem = [&](std::string s) {
    if (f.problems.size() < max_problems) f.problems.push_back(std::move(s));
  };
  auto span = [&](int t, int length, long long count) {
    for (int s = 1; s <= length; ++s)
      f.spanning[static_cast<std::size_t>(wrap(static_cast<long long>(t) + s, f.S))] += count;
  };
  const int K = in.soc_levels;
  for (const sdk::PlannedFlight& p : plan.flights) {
    const std::string what = "flight " + route(p.origin, p.destination) + " at step " +
                             std::to_string(p.departure_step) + " level " +
                             std::to_string(p.soc_level);
    if (p.origin < 0 || p.origin >= f.V || p.destination < 0 || p.destination >= f.V ||
        p.origin == p.destination || p.departure_step < 0 || p.departure_step >= f.S) {
      problem(what + ": vertiport or step out of range");
      continue;
    }
    if (p.count < 1) {
      problem(what + ": count " + std::to_string(p.count) + " < 1");
      continue;
    }
    if (p.soc_level < 0 || p.soc_level > K) {
      problem(what + ": level outside [0, " + std::to_string(K) + "]");
      continue;
    }
    const std::size_t ix = in.index(p.origin, p.destination, p.departure_step);
    const int kappa = in.flight_levels[ix];
    if (p.soc_level == 0) problem(what + ": departs at level 0 (the reserve)");
    if (p.soc_level < kappa)
      problem(what + ": uses " + std::to_string(kappa) + " levels and would land " +
              std::to_string(kappa - p.soc_level) + " level(s) below the reserve");
    const sdk::ArcEnd end = sdk::arc_end(in, p);
    f.out[f.node(p.origin, p.soc_level, p.departure_step)] += p.count;
    f.in[f.node(end.vertiport, end.soc_level, end.step)] += p.count;
    f.served[ix] += p.count;
    f.flights += p.count;
    ground(p.origin, p.departure_step) += p.count;
    ground(end.vertiport, static_cast<long long>(end.end_step) - 1) += p.count;  // landing
    span(p.departure_step, end.length, p.count);
  }
  for (const sdk::PlannedCharge& c : plan.charges) {
    const std::string what = "charge at " + std::to_string(c.vertiport) + " step " +
                             std::to_string(c.start_step) + " levels " +
                             std::to_string(c.from_level) + "->" + std::to_string(c.to_level);
    if (c.vertiport < 0 || c.vertiport >= f.V || c.start_step < 0 || c.start_step >= f.S ||
        c.from_level < 0 || c.to_level > K || c.from_level >= c.to_level) {
      problem(what + ": vertiport, step or levels out of range");
      continue;
    }
    if (c.count < 1) {
      problem(what + ": count " + std::to_string(c.count) + " < 1");
      continue;
    }
    const int d = in.charge_steps(c.from_level, c.to_level);
    if (d < 0) {
      problem(what + ": target level unreachable (a charge time is not finite)");
      continue;
    }
    if (!charging_allowed(in, c.vertiport)) problem(what + ": vertiport has no charger");
    const sdk::ArcEnd end = sdk::arc_end(in, c);  // end.length == d (>= 1)
    f.out[f.node(c.vertiport, c.from_level, c.start_step)] += c.count;
    f.in[f.node(end.vertiport, end.soc_level, end.step)] += c.count;
    for (int s = 0; s < d; ++s) {
      f.occupancy[static_cast<std::size_t>(c.vertiport) * static_cast<std::size_t>(f.S) +
                  static_cast<std::size_t>(wrap(static_cast<long long>(c.start_step) + s, f.S))] +=
          c.count;
      ground(c.vertiport, static_cast<long long>(c.start_step) + s) += c.count;
    }
    span(c.start_step, d, c.count);
  }
  return f;
}

// Smallest initial idle per (i, k) that keeps every n(i, k, t) >= 0.
std::vector<int> minimal_initial_idle(const Flows& f) {
  std::vector<int> idle(static_cast<std::size_t>(f.V) * static_cast<std::size_t>(f.L), 0);
  for (int i = 0; i < f.V; ++i)
    for (int k = 0; k < f.L; ++k) {
      long long bal = 0, low = 0;
      for (int t = 0; t < f.S; ++t) {
        bal += f.in[f.node(i, k, t)] - f.out[f.node(i, k, t)];
        low = std::min(low, bal);
      }
      idle[static_cast<std::size_t>(i) * static_cast<std::size_t>(f.L) +
           static_cast<std::size_t>(k)] = static_cast<int>(-low);
    }
  return idle;
}

std::vector<int> cut_counts(const sdk::PlanningInputs& in, const sdk::Plan& plan, const Flows& f) {
  std::vector<long long> idle(static_cast<std::size_t>(f.V) * static_cast<std::size_t>(f.L), 0);
  for (std::size_t q = 0; q < idle.size() && q < plan.initial_idle.size(); ++q)
    idle[q] = plan.initial_idle[q];
  std::vector<int> counts(static_cast<std::size_t>(in.steps), 0);
  for (int t = 0; t < f.S; ++t) {
    long long total = f.spanning[static_cast<std::size_t>(t)];
    for (long long v : idle) total += v;
    counts[static_cast<std::size_t>(t)] = static_cast<int>(total);
    for (int i = 0; i < f.V; ++i)
      for (int k = 0; k < f.L; ++k)
        idle[static_cast<std::size_t>(i) * static_cast<std::size_t>(f.L) +
             static_cast<std::size_t>(k)] += f.in[f.node(i, k, t)] - f.out[f.node(i, k, t)];
  }
  return counts;
}

std::vector<std::string> check_inputs(const sdk::PlanningInputs& in) {
  std::vector<std::string> p;
  if (in.vertiports < 1)
    p.push_back("vertiports must be >= 1, got " + std::to_string(in.vertiports));
  if (in.steps < 1) p.push_back("steps must be >= 1, got " + std::to_string(in.steps));
  if (!(in.step_s > 0.0) || !(in.step_s <= kMaxStepSeconds))
    p.push_back("step_s must lie in (0, " + fmt("%g", kMaxStepSeconds) + "] s (a week), got " +
                fmt("%g", in.step_s) + " s");
  if (in.soc_levels < 1)
    p.push_back("soc_levels must be >= 1, got " + std::to_string(in.soc_levels));
  if (!p.empty()) return p;
  const std::size_t n = static_cast<std::size_t>(in.vertiports) *
                        static_cast<std::size_t>(in.vertiports) *
                        static_cast<std::size_t>(in.steps);
  auto size_check = [&](const std::vector<int>& v, const char* name) {
    if (v.size() != n)
      p.push_back(std::string(name) + " has " + std::to_string(v.size()) +
                  " entries, expected vertiports^2 * steps = " + std::to_string(n));
  };
  size_check(in.flight_demand, "flight_demand");
  size_check(in.flight_steps, "flight_steps");
  size_check(in.flight_levels, "flight_levels");
  if (in.charge_time_s.size() != static_cast<std::size_t>(in.soc_levels))
    p.push_back("charge_time_s has " + std::to_string(in.charge_time_s.size()) +
                " entries, expected soc_levels = " + std::to_string(in.soc_levels));
  if (!in.chargers.empty() && in.chargers.size() != static_cast<std::size_t>(in.vertiports))
    p.push_back("chargers has " + std::to_string(in.chargers.size()) +
                " entries, expected vertiports = " + std::to_string(in.vertiports) +
                " (or none: no limit)");
  if (!in.parking_pads.empty() && in.parking_pads.size() != static_cast<std::size_t>(in.vertiports))
    p.push_back("parking_pads has " + std::to_string(in.parking_pads.size()) +
                " entries, expected vertiports = " + std::to_string(in.vertiports) +
                " (or none: no limit)");
  if (!p.empty()) return p;
  for (std::size_t k = 0; k < in.charge_time_s.size(); ++k)
    if (std::isnan(in.charge_time_s[k]) || in.charge_time_s[k] < 0.0)
      p.push_back("charge_time_s[" + std::to_string(k) + "] (level " + std::to_string(k) + "->" +
                  std::to_string(k + 1) + ") must be >= 0 (or infinite: unreachable), got " +
                  fmt("%g", in.charge_time_s[k]));
  for (int i = 0; i < in.vertiports; ++i)
    for (int j = 0; j < in.vertiports; ++j)
      for (int t = 0; t < in.steps; ++t) {
        const std::size_t ix = in.index(i, j, t);
        const std::string where = route(i, j) + " at " + at_step(in, t);
        if (in.flight_demand[ix] < 0) p.push_back("flight_demand " + where + " is negative");
        if (i == j) {
          if (in.flight_demand[ix] != 0)
            p.push_back("flight_demand " + where + " is on the diagonal");
          continue;
        }
        if (in.flight_steps[ix] < 1)
          p.push_back("flight_steps " + where + " must be >= 1, got " +
                      std::to_string(in.flight_steps[ix]));
        if (in.flight_levels[ix] < 0)
          p.push_back("flight_levels " + where + " must be >= 0, got " +
                      std::to_string(in.flight_levels[ix]));
        if (p.size() >= 20) return p;
      }
  return p;
}

std::vector<std::string> structural_infeasibilities(const sdk::PlanningInputs& in,
                                                    bool forbid_below_reserve) {
  std::vector<std::string> p;
  if (!check_inputs(in).empty()) return p;
  const int K = in.soc_levels;
  bool any_charger = false;
  for (int i = 0; i < in.vertiports; ++i) any_charger = any_charger || charging_allowed(in, i);
  std::size_t more = 0;
  auto add = [&](std::string s) {
    if (p.size() < 10)
      p.push_back(std::move(s));
    else
      ++more;
  };
  for (int i = 0; i < in.vertiports; ++i)
    for (int j = 0; j < in.vertiports; ++j)
      for (int t = 0; t < in.steps; ++t) {
        const std::size_t ix = in.index(i, j, t);
        const int f = i == j ? 0 : in.flight_demand[ix];
        if (f <= 0) continue;
        const int kappa = in.flight_levels[ix];
        const std::string what = "demand of " + std::to_string(f) + " flight(s) " + route(i, j) +
                                 " at " + at_step(in, t) +
                                 " uses kappa = " + std::to_string(kappa) + " level(s)";
        const int padless =
            parking_limited(in, i) && in.parking_pads[static_cast<std::size_t>(i)] == 0   ? i
            : parking_limited(in, j) && in.parking_pads[static_cast<std::size_t>(j)] == 0 ? j
                                                                                          : -1;
        if (padless >= 0) {
          add(what + " but vertiport " + std::to_string(padless) +
              " has no parking pad: no aircraft can board or land there");
          continue;
        }
        if (forbid_below_reserve && kappa > K) {
          add(what + " but only K = " + std::to_string(K) +
              " levels lie above the reserve: no SoC level can serve it without landing below the "
              "reserve");
          continue;
        }
        if (kappa >= 1 && !any_charger) {
          add(what + " and no vertiport has a charger: a periodic day cannot restore the energy");
          continue;
        }
        // A departure at level k must later be recharged through levels k-kappa+1..k.
        bool servable = !forbid_below_reserve || kappa == 0;
        for (int k = std::max(1, kappa); k <= K && !servable; ++k) {
          bool finite = true;
          for (int l = std::max(1, k - kappa + 1); l <= k; ++l)
            finite = finite && std::isfinite(in.charge_time_s[static_cast<std::size_t>(l - 1)]);
          servable = finite;
        }
        if (!servable)
          add(what +
              " but every departure level needs a recharge through a level whose charge "
              "time is infinite");
      }
  if (more > 0)
    p.push_back("... and " + std::to_string(more) + " more demanded step(s) like these");
  return p;
}

std::vector<int> aircraft_at_cuts(const sdk::PlanningInputs& in, const sdk::Plan& plan) {
  if (!check_inputs(in).empty()) return {};
  const Flows f = compute_flows(in, plan, 0);
  return cut_counts(in, plan, f);
}

namespace {

// verify_plan()'s list of problems, at most `max` of them.
struct Problems {
  std::vector<std::string>& lines;
  std::size_t max;
  void add(std::string s) {
    if (lines.size() < max) lines.push_back(std::move(s));
  }
};

void check_demand(const sdk::PlanningInputs& in, const Flows& f, Problems& problems) {
  for (int i = 0; i < in.vertiports; ++i)
    for (int j = 0; j < in.vertiports; ++j)
      for (int t = 0; t < in.steps; ++t) {
        const std::size_t ix = in.index(i, j, t);
        if (i != j && f.served[ix] < in.flight_demand[ix])
          problems.add("demand " + route(i, j) + " at " + at_step(in, t) + ": " +
                       std::to_string(f.served[ix]) + " flight(s) planned, " +
                       std::to_string(in.flight_demand[ix]) + " demanded");
      }
}

// Conservation at every (i, k, t) and closure of the periodic day. Returns the aircraft on the
// ground per i * S + t: f.ground plus those idle through the step.
std::vector<long long> check_conservation(const sdk::PlanningInputs& in, const sdk::Plan& plan,
                                          const Flows& f, Problems& problems) {
  const int S = in.steps, V = in.vertiports, L = in.soc_levels + 1;
  std::vector<long long> idle(plan.initial_idle.begin(), plan.initial_idle.end());
  std::vector<long long> parked = f.ground;  // + idle through each step, below
  for (int t = 0; t < S; ++t)
    for (int i = 0; i < V; ++i)
      for (int k = 0; k < L; ++k) {
        long long& n = idle[static_cast<std::size_t>(i) * static_cast<std::size_t>(L) +
                            static_cast<std::size_t>(k)];
        const long long available = n + f.in[f.node(i, k, t)];
        const long long used = f.out[f.node(i, k, t)];
        if (used > available)
          problems.add("vertiport " + std::to_string(i) + " level " + std::to_string(k) + " " +
                       at_step(in, t) + ": " + std::to_string(used) +
                       " aircraft depart or start charging but only " + std::to_string(available) +
                       " are there");
        n = available - used;
        parked[static_cast<std::size_t>(i) * static_cast<std::size_t>(S) +
               static_cast<std::size_t>(t)] += n;
      }
  for (int i = 0; i < V; ++i)
    for (int k = 0; k < L; ++k) {
      const std::size_t q =
          static_cast<std::size_t>(i) * static_cast<std::size_t>(L) + static_cast<std::size_t>(k);
      if (idle[q] != plan.initial_idle[q])
        problems.add("the day does not close at vertiport " + std::to_string(i) + " level " +
                     std::to_string(k) + ": " + std::to_string(idle[q]) + " idle after step " +
                     std::to_string(S - 1) + ", " + std::to_string(plan.initial_idle[q]) +
                     " at step 0");
    }
  return parked;
}

// The same number of aircraft at every cut, equal to the fleet.
void check_cuts(const sdk::PlanningInputs& in, const sdk::Plan& plan, const Flows& f,
                Problems& problems) {
  const std::vector<int> cuts = cut_counts(in, plan, f);
  for (int c = 0; c < in.steps; ++c)
    if (cuts[static_cast<std::size_t>(c)] != plan.fleet_size) {
      problems.add("fleet_size is " + std::to_string(plan.fleet_size) + " but " +
                   std::to_string(cuts[static_cast<std::size_t>(c)]) +
                   " aircraft are present at the cut before " + at_step(in, c) +
                   " (idle + in flight + charging)");
      break;
    }
  if (!cuts.empty()) {
    const auto [lo, hi] = std::minmax_element(cuts.begin(), cuts.end());
    if (*lo != *hi)
      problems.add("aircraft are not conserved over the day: between " + std::to_string(*lo) +
                   " and " + std::to_string(*hi) + " present at the cuts");
  }
}

// Sessions in progress within the chargers (the first step over, per vertiport).
void check_chargers(const sdk::PlanningInputs& in, const Flows& f, Problems& problems) {
  if (in.chargers.empty()) return;
  for (int i = 0; i < in.vertiports; ++i) {
    const int cap = in.chargers[static_cast<std::size_t>(i)];
    if (cap < 0) continue;
    for (int t = 0; t < in.steps; ++t) {
      const long long busy =
          f.occupancy[static_cast<std::size_t>(i) * static_cast<std::size_t>(in.steps) +
                      static_cast<std::size_t>(t)];
      if (busy > cap) {
        problems.add("vertiport " + std::to_string(i) + " " + at_step(in, t) + ": " +
                     std::to_string(busy) + " charge sessions in progress, " + std::to_string(cap) +
                     " charger(s)");
        break;
      }
    }
  }
}

// Aircraft on the ground (`parked`, per i * S + t) within the pads (the first step over, per
// vertiport).
void check_parking(const sdk::PlanningInputs& in, const std::vector<long long>& parked,
                   Problems& problems) {
  for (int i = 0; i < in.vertiports; ++i) {
    if (!parking_limited(in, i)) continue;
    const int cap = in.parking_pads[static_cast<std::size_t>(i)];
    for (int t = 0; t < in.steps; ++t) {
      const long long n = parked[static_cast<std::size_t>(i) * static_cast<std::size_t>(in.steps) +
                                 static_cast<std::size_t>(t)];
      if (n > cap) {
        problems.add("vertiport " + std::to_string(i) + " " + at_step(in, t) + ": " +
                     std::to_string(n) +
                     " aircraft on the ground (idle, charging, boarding or landing), " +
                     std::to_string(cap) + " parking pad(s)");
        break;
      }
    }
  }
}

}  // namespace

std::vector<std::string> verify_plan(const sdk::PlanningInputs& in, const sdk::Plan& plan,
                                     std::size_t max_problems) {
  std::vector<std::string> p = check_inputs(in);
  if (!p.empty()) {
    p.insert(p.begin(), "inputs are malformed");
    return p;
  }
  Problems problems{p, max_problems};
  const int L = in.soc_levels + 1;
  const std::size_t cells = static_cast<std::size_t>(in.vertiports) * static_cast<std::size_t>(L);
  if (plan.initial_idle.size() != cells) {
    problems.add("initial_idle has " + std::to_string(plan.initial_idle.size()) +
                 " entries, expected vertiports * (K + 1) = " + std::to_string(cells));
    return p;
  }
  for (std::size_t q = 0; q < cells; ++q)
    if (plan.initial_idle[q] < 0)
      problems.add("initial_idle at vertiport " + std::to_string(q / static_cast<std::size_t>(L)) +
                   " level " + std::to_string(q % static_cast<std::size_t>(L)) + " is negative");
  Flows f = compute_flows(in, plan, max_problems);
  for (std::string& s : f.problems) problems.add(std::move(s));
  check_demand(in, f, problems);
  const std::vector<long long> parked = check_conservation(in, plan, f, problems);
  check_cuts(in, plan, f, problems);
  check_chargers(in, f, problems);
  check_parking(in, parked, problems);
  return p;
}

// Merges and sorts the records, then derives initial idle (the least that keeps every idle
// count >= 0), the fleet (aircraft at the cut before step 0, or the paper's count) and the
// objective.
void assemble_plan(const sdk::PlanningInputs& in, const MilpOptions& opt, Schedule s,
                   sdk::Plan& plan) {
  std::sort(s.flights.begin(), s.flights.end(), [](const auto& p, const auto& q) {
    return std::tie(p.departure_step, p.origin, p.destination, p.soc_level) <
           std::tie(q.departure_step, q.origin, q.destination, q.soc_level);
  });
  std::sort(s.charges.begin(), s.charges.end(), [](const auto& p, const auto& q) {
    return std::tie(p.start_step, p.vertiport, p.from_level, p.to_level) <
           std::tie(q.start_step, q.vertiport, q.from_level, q.to_level);
  });
  plan.flights.clear();
  plan.charges.clear();
  for (const sdk::PlannedFlight& f : s.flights) {
    if (!plan.flights.empty()) {
      sdk::PlannedFlight& b = plan.flights.back();
      if (b.departure_step == f.departure_step && b.origin == f.origin &&
          b.destination == f.destination && b.soc_level == f.soc_level) {
        b.count += f.count;
        continue;
      }
    }
    plan.flights.push_back(f);
  }
  for (const sdk::PlannedCharge& c : s.charges) {
    if (!plan.charges.empty()) {
      sdk::PlannedCharge& b = plan.charges.back();
      if (b.start_step == c.start_step && b.vertiport == c.vertiport &&
          b.from_level == c.from_level && b.to_level == c.to_level) {
        b.count += c.count;
        continue;
      }
    }
    plan.charges.push_back(c);
  }
  const Flows flows = compute_flows(in, plan, 0);
  plan.initial_idle = minimal_initial_idle(flows);
  if (opt.count_boundary_aircraft) {
    const std::vector<int> cuts = cut_counts(in, plan, flows);
    plan.fleet_size = cuts.empty() ? 0 : cuts.front();
  } else {
    // The paper's count: idle during step 0 (carried into step 1) plus sessions starting in 0.
    long long naive = 0;
    for (int i = 0; i < flows.V; ++i)
      for (int k = 0; k < flows.L; ++k)
        naive += plan.initial_idle[static_cast<std::size_t>(i) * static_cast<std::size_t>(flows.L) +
                                   static_cast<std::size_t>(k)] +
                 flows.in[flows.node(i, k, 0)] - flows.out[flows.node(i, k, 0)];
    for (const sdk::PlannedCharge& c : plan.charges)
      if (c.start_step == 0) naive += c.count;
    plan.fleet_size = static_cast<int>(naive);
  }
  plan.objective = plan.fleet_size + opt.flight_weight * static_cast<double>(flows.flights);
}

long long flight_count(const sdk::Plan& plan) {
  long long n = 0;
  for (const sdk::PlannedFlight& f : plan.flights) n += f.count;
  return n;
}

}  // namespace vertisim::plugins::planner
