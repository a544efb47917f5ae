#include "plan_itineraries.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace vertisim::plugins {
namespace {

[[noreturn]] void outside(const char* what, std::size_t record, const std::string& why) {
  throw std::runtime_error(std::string("the plan's ") + what + " " + std::to_string(record) +
                           " lies outside its grid: " + why);
}

// The plan's records as units of their counts, checked against the grid.
std::vector<PlanArc> units(const sdk::RunPlan& run) {
  const sdk::PlanningInputs& in = run.inputs;
  const sdk::Plan& plan = run.plan;
  const int V = in.vertiports, S = in.steps, K = in.soc_levels;
  const std::size_t cells = static_cast<std::size_t>(V > 0 ? V : 0) *
                            static_cast<std::size_t>(V > 0 ? V : 0) *
                            static_cast<std::size_t>(S > 0 ? S : 0);
  if (V < 1 || S < 1 || K < 1 || in.flight_steps.size() < cells || in.flight_levels.size() < cells)
    throw std::runtime_error(
        "the plan's grid is malformed (vertiports, steps, levels or the "
        "flight tables)");
  if (plan.initial_idle.size() > static_cast<std::size_t>(V) * static_cast<std::size_t>(K + 1))
    throw std::runtime_error("the plan's initial_idle has more entries than vertiports * (K + 1)");
  auto in_range = [](int x, int lo, int hi) { return x >= lo && x <= hi; };
  std::vector<PlanArc> arcs;
  for (std::size_t q = 0; q < plan.flights.size(); ++q) {
    const sdk::PlannedFlight& f = plan.flights[q];
    if (!in_range(f.origin, 0, V - 1) || !in_range(f.destination, 0, V - 1) ||
        f.origin == f.destination)
      outside(
          "flight", q,
          "origin " + std::to_string(f.origin) + ", destination " + std::to_string(f.destination));
    if (!in_range(f.departure_step, 0, S - 1) || !in_range(f.soc_level, 0, K) || f.count < 0)
      outside("flight", q,
              "step " + std::to_string(f.departure_step) + ", level " +
                  std::to_string(f.soc_level) + ", count " + std::to_string(f.count));
    PlanArc a;
    a.flight = true;
    a.record = static_cast<int>(q);
    a.vertiport = f.origin;
    a.destination = f.destination;
    a.step = f.departure_step;
    a.level = f.soc_level;
    a.end = sdk::arc_end(in, f);
    if (a.end.end_step <= a.step) outside("flight", q, "it lasts no step (tau below 1)");
    arcs.insert(arcs.end(), static_cast<std::size_t>(f.count), a);
  }
  for (std::size_t q = 0; q < plan.charges.size(); ++q) {
    const sdk::PlannedCharge& c = plan.charges[q];
    if (!in_range(c.vertiport, 0, V - 1) || !in_range(c.start_step, 0, S - 1) ||
        !in_range(c.from_level, 0, K) || !in_range(c.to_level, c.from_level + 1, K) || c.count < 0)
      outside("charge session", q,
              "vertiport " + std::to_string(c.vertiport) + ", step " +
                  std::to_string(c.start_step) + ", levels " + std::to_string(c.from_level) +
                  " -> " + std::to_string(c.to_level) + ", count " + std::to_string(c.count));
    PlanArc a;
    a.flight = false;
    a.record = static_cast<int>(q);
    a.vertiport = c.vertiport;
    a.step = c.start_step;
    a.level = c.from_level;
    a.to_level = c.to_level;
    a.end = sdk::arc_end(in, c);
    arcs.insert(arcs.end(), static_cast<std::size_t>(c.count), a);
  }
  // The walk's order: by step, node, flights before sessions, then the records' order.
  std::stable_sort(arcs.begin(), arcs.end(), [](const PlanArc& a, const PlanArc& b) {
    if (a.step != b.step) return a.step < b.step;
    if (a.vertiport != b.vertiport) return a.vertiport < b.vertiport;
    if (a.level != b.level) return a.level < b.level;
    return a.flight && !b.flight;
  });
  return arcs;
}

}  // namespace

PlanItineraries decompose_plan(const sdk::RunPlan& run) {
  PlanItineraries out;
  out.arcs = units(run);
  out.start = sdk::fleet_at_start(run);
  out.itineraries.assign(out.start.size(), {});
  const sdk::PlanningInputs& in = run.inputs;
  const int S = in.steps, L = in.soc_levels + 1;
  auto node = [L](int vertiport, int level) {
    return static_cast<std::size_t>(vertiport) * static_cast<std::size_t>(L) +
           static_cast<std::size_t>(level);
  };
  struct Arrival {
    int aircraft;
    std::size_t node;
  };
  std::vector<std::vector<Arrival>> arrivals(static_cast<std::size_t>(S));
  for (std::size_t a = 0; a < out.start.size(); ++a) {
    const sdk::StartingAircraft& s = out.start[a];
    const int step = std::max(0, s.available_step);
    if (step < S)
      arrivals[static_cast<std::size_t>(step)].push_back(
          {static_cast<int>(a), node(s.vertiport, s.soc_level)});
  }
  // Per node: the aircraft present, ordered by (arrival step, index).
  std::vector<std::vector<std::pair<int, int>>> present(static_cast<std::size_t>(in.vertiports) *
                                                        static_cast<std::size_t>(L));
  std::size_t next = 0;  // the first arc of the current step
  for (int t = 0; t < S; ++t) {
    std::vector<Arrival>& now = arrivals[static_cast<std::size_t>(t)];
    std::stable_sort(now.begin(), now.end(),
                     [](const Arrival& a, const Arrival& b) { return a.aircraft < b.aircraft; });
    for (const Arrival& a : now) present[a.node].emplace_back(t, a.aircraft);
    while (next < out.arcs.size() && out.arcs[next].step == t) {
      // The units leaving one node in this step.
      std::size_t last = next;
      const std::size_t at = node(out.arcs[next].vertiport, out.arcs[next].level);
      while (last < out.arcs.size() && out.arcs[last].step == t &&
             node(out.arcs[last].vertiport, out.arcs[last].level) == at)
        ++last;
      std::vector<std::pair<int, int>>& here = present[at];
      if (here.size() < last - next) {
        throw std::runtime_error("the plan's flow does not balance at vertiport " +
                                 std::to_string(out.arcs[next].vertiport) + ", level " +
                                 std::to_string(out.arcs[next].level) + ", step " +
                                 std::to_string(t) + ": " + std::to_string(last - next) +
                                 " departures and sessions, " + std::to_string(here.size()) +
                                 " aircraft; solve it again with `vertisim plan`, which verifies "
                                 "every plan it writes (a plan.json is read without that check)");
      }
      for (std::size_t q = next; q < last; ++q) {
        PlanArc& arc = out.arcs[q];
        arc.aircraft = here[q - next].second;
        out.itineraries[static_cast<std::size_t>(arc.aircraft)].push_back(static_cast<int>(q));
        if (arc.end.end_step < S) {
          arrivals[static_cast<std::size_t>(arc.end.end_step)].push_back(
              {arc.aircraft, node(arc.end.vertiport, arc.end.soc_level)});
        }
      }
      here.erase(here.begin(), here.begin() + static_cast<std::ptrdiff_t>(last - next));
      next = last;
    }
  }
  return out;
}

}  // namespace vertisim::plugins
