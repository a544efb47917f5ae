#include "optimized.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "vertisim/sdk/statistics.hpp"

namespace vertisim::plugins {
namespace {

constexpr double kTimeEps = 1e-6;  // s
constexpr double kSocEps = 1e-9;   // SoC values of planned levels are compared exactly
constexpr double kInf = std::numeric_limits<double>::infinity();

// Where an aircraft is for the plan: its vertiport, or the one it is bound for while airborne
// (an aircraft of the starting state still on its arc).
int place_of(const sdk::AircraftStatus& a) {
  return a.vertiport >= 0 ? a.vertiport : a.destination;
}

}  // namespace

sdk::ParamSpecList OptimizedDispatch::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"late_after", K::quantity, "min", "1 min", ">= 0",
       "a flight commanded later than this after its planned time counts as late"},
      {"energy_margin", K::fraction, "", "0.5 %", "[0, 1]",
       "SoC kept above flight + reserve when a charge is sized for a flight"},
  };
  return sdk::param_list(specs);
}

void OptimizedDispatch::configure(const sdk::PluginContext& context) {
  const auto& params = context.params;
  late_after_s_ = params.quantity("late_after", "1 min", {0.0, kInf});
  energy_margin_ = params.fraction("energy_margin", 0.005);
  params.check_no_unknown_keys();
  horizon_s_ = context.scenario.horizon_s;
  log_ = context.log;
}

void OptimizedDispatch::build_tasks(const sdk::RunPlan& run) {
  const sdk::PlanningInputs& in = run.inputs;
  decomposition_ = decompose_plan(run);  // throws for a plan whose flows do not balance
  grid_ = in;
  fleet_ = run.plan.fleet_size;
  tasks_.clear();
  for (const PlanArc& a : decomposition_.arcs) {
    Task t;
    t.flight = a.flight;
    t.due_s = a.step * in.step_s;
    t.vertiport = a.vertiport;
    t.destination = a.destination;
    t.level = a.level;
    t.to_level = a.to_level;
    t.itinerary = a.aircraft;
    tasks_.push_back(t);
  }
  // The next day, flown in the drain period: the plan is periodic, so the aircraft that ends the
  // day on itinerary a stands where itinerary successor[a] starts and goes on with its tasks one
  // day later (its flights carry whoever waits, and free the pads the plan's arrivals after
  // midnight need).
  const std::vector<int> successor = next_day_itineraries(in);
  const double day_s = in.steps * in.step_s;
  for (std::size_t a = 0; a < successor.size(); ++a) {
    const int b = successor[a];
    if (b < 0) continue;
    for (int arc : decomposition_.itineraries[static_cast<std::size_t>(b)]) {
      Task t = tasks_[static_cast<std::size_t>(arc)];  // tasks_[k] is arc k (made above)
      t.next_day = true;
      t.due_s += day_s;
      t.itinerary = static_cast<int>(a);
      tasks_.push_back(t);
    }
  }
  std::stable_sort(tasks_.begin(), tasks_.end(), [](const Task& a, const Task& b) {
    if (a.due_s != b.due_s) return a.due_s < b.due_s;
    if (a.flight != b.flight) return a.flight;
    return a.level > b.level;
  });
  // An itinerary's arcs start at increasing steps, so the sort keeps their order.
  rotation_.assign(decomposition_.itineraries.size(), {});
  for (std::size_t q = 0; q < tasks_.size(); ++q) {
    Task& t = tasks_[q];
    if (t.itinerary < 0) continue;
    auto& r = rotation_[static_cast<std::size_t>(t.itinerary)];
    t.position = r.size();
    r.push_back(static_cast<int>(q));
  }
  next_.assign(rotation_.size(), 0);
  first_open_ = 0;
}

// Where each itinerary ends the day — the node after its last arc (an arc into the next day:
// its end, available from end_step - steps), else idle where its last arc ended or it started —
// is where one starting entry of the plan begins: the periodic plan's state at the cut. Equal
// nodes pair in index order; -1 where none matches (a plan that is not periodic).
std::vector<int> OptimizedDispatch::next_day_itineraries(const sdk::PlanningInputs& in) const {
  const auto& start = decomposition_.start;
  struct Node {
    int vertiport, level, available_step;
    bool operator==(const Node&) const = default;
  };
  std::vector<bool> taken(start.size(), false);
  std::vector<int> successor(decomposition_.itineraries.size(), -1);
  for (std::size_t a = 0; a < decomposition_.itineraries.size(); ++a) {
    const auto& r = decomposition_.itineraries[a];
    Node end{start[a].vertiport, start[a].soc_level, 0};
    if (!r.empty()) {
      const sdk::ArcEnd& e = decomposition_.arcs[static_cast<std::size_t>(r.back())].end;
      end = {e.vertiport, e.soc_level, e.crosses_day_end ? e.end_step - in.steps : 0};
    }
    for (std::size_t b = 0; b < start.size(); ++b) {
      if (taken[b] ||
          !(Node{start[b].vertiport, start[b].soc_level, start[b].available_step} == end))
        continue;
      taken[b] = true;
      successor[a] = static_cast<int>(b);
      break;
    }
  }
  return successor;
}

void OptimizedDispatch::match_aircraft(const sdk::NetworkView& view) {
  const std::vector<sdk::StartingAircraft>& start = decomposition_.start;
  const int n = view.aircraft_count();
  holder_.assign(start.size(), -1);
  itinerary_of_.assign(static_cast<std::size_t>(std::max(n, 0)), -1);
  std::vector<sdk::AircraftStatus> status;
  for (int id = 0; id < n; ++id) status.push_back(view.aircraft(id));
  auto bind = [&](std::size_t itinerary, int id) {
    holder_[itinerary] = id;
    itinerary_of_[static_cast<std::size_t>(id)] = static_cast<int>(itinerary);
  };
  // The host's order: aircraft id a is starting entry a.
  for (std::size_t a = 0; a < start.size() && a < status.size(); ++a) {
    const sdk::AircraftStatus& s = status[a];
    if (place_of(s) == start[a].vertiport &&
        std::abs(s.soc - grid_.soc_of_level(start[a].soc_level)) <= kSocEps)
      bind(a, static_cast<int>(a));
  }
  // Otherwise by vertiport and nearest SoC (then the lowest id).
  for (std::size_t a = 0; a < start.size(); ++a) {
    if (holder_[a] >= 0) continue;
    int best = -1;
    double best_gap = 0.0;
    for (int id = 0; id < n; ++id) {
      const sdk::AircraftStatus& s = status[static_cast<std::size_t>(id)];
      if (itinerary_of_[static_cast<std::size_t>(id)] >= 0 || place_of(s) != start[a].vertiport)
        continue;
      const double gap = std::abs(s.soc - grid_.soc_of_level(start[a].soc_level));
      if (best < 0 || gap < best_gap - kSocEps) best = id, best_gap = gap;
    }
    if (best >= 0) bind(a, best);
  }
  for (Task& t : tasks_) {
    if (t.itinerary < 0) continue;
    t.aircraft = holder_[static_cast<std::size_t>(t.itinerary)];
    if (t.aircraft < 0) ++unassigned_;
  }
}

int OptimizedDispatch::open_task(int itinerary) {
  if (itinerary < 0) return -1;
  const auto& r = rotation_[static_cast<std::size_t>(itinerary)];
  std::size_t& p = next_[static_cast<std::size_t>(itinerary)];
  while (p < r.size() && (tasks_[static_cast<std::size_t>(r[p])].done ||
                          tasks_[static_cast<std::size_t>(r[p])].skipped))
    ++p;
  return p < r.size() ? r[p] : -1;
}

bool OptimizedDispatch::own_task_due(int aircraft, double now) {
  const int q = open_task(itinerary_of_[static_cast<std::size_t>(aircraft)]);
  return q >= 0 && tasks_[static_cast<std::size_t>(q)].due_s <= now + kTimeEps;
}

void OptimizedDispatch::exchange(int itinerary, int taker) {
  const int own = holder_[static_cast<std::size_t>(itinerary)];
  const int theirs = itinerary_of_[static_cast<std::size_t>(taker)];
  holder_[static_cast<std::size_t>(itinerary)] = taker;
  itinerary_of_[static_cast<std::size_t>(taker)] = itinerary;
  if (theirs >= 0) holder_[static_cast<std::size_t>(theirs)] = own;
  if (own >= 0) itinerary_of_[static_cast<std::size_t>(own)] = theirs;
}

double OptimizedDispatch::charge_target(const sdk::NetworkView& view, const Task& c) const {
  double target = grid_.soc_of_level(c.to_level);
  const auto& r = rotation_[static_cast<std::size_t>(c.itinerary)];
  if (c.position + 1 < r.size()) {
    const Task& f = tasks_[static_cast<std::size_t>(r[c.position + 1])];
    if (f.flight) {
      const sdk::AircraftSpec& spec = view.aircraft_spec();
      const double used =
          view.estimate_flight(f.vertiport, f.destination, spec.seats, f.due_s).soc_used;
      // Longer only where the planned level would not carry the next flight above the reserve:
      // a plan flown as planned keeps its sessions as they are.
      if (std::isfinite(used) && target < used + spec.reserve_soc - kSocEps)
        target = used + spec.reserve_soc + energy_margin_;
    }
  }
  return std::min(1.0, target);
}

void OptimizedDispatch::on_event(const sdk::NetworkEvent& event, const sdk::NetworkView& view,
                                 sdk::CommandSink& commands) {
  if (!started_) {
    const sdk::RunPlan* plan = view.plan();
    if (!plan) {
      throw std::runtime_error(
          "dispatch.optimized flies a fleet plan, but the host offered none (a host without "
          "plan support?)");
    }
    build_tasks(*plan);
    match_aircraft(view);
    started_ = true;
    double last = -1.0;
    for (const Task& t : tasks_) {
      if (t.due_s > view.now_s() + kTimeEps && t.due_s != last) commands.wake_at(t.due_s);
      last = t.due_s;
    }
    if (log_.enabled(sdk::LogLevel::info)) {
      log_.info("flying a plan of " + std::to_string(plan->plan.fleet_size) + " aircraft, " +
                std::to_string(plan->plan.flights.size()) + " flight groups and " +
                std::to_string(plan->plan.charges.size()) + " charge groups");
    }
    if (unassigned_ > 0 && log_.enabled(sdk::LogLevel::warn)) {
      log_.warn(std::to_string(unassigned_) +
                " planned tasks belong to itineraries that no aircraft starts where they do; "
                "they are flown only by aircraft that swap into them");
    }
  }
  // Passenger arrivals change nothing the plan depends on; every other event may free an
  // aircraft or make a task due.
  if (event.type == sdk::NetworkEventType::passenger_arrived) return;
  // A wakeup runs after every state change of its tick: only then is an aircraft that is not
  // idle at its task's due time really late (it may still land or finish a charge in this tick).
  serve(view, commands, event.type == sdk::NetworkEventType::wakeup);
}

void OptimizedDispatch::serve(const sdk::NetworkView& view, sdk::CommandSink& commands,
                              bool tick_settled) {
  const double now = view.now_s();
  while (first_open_ < tasks_.size() && (tasks_[first_open_].done || tasks_[first_open_].skipped))
    ++first_open_;
  if (first_open_ == tasks_.size() || tasks_[first_open_].due_s > now + kTimeEps) return;

  const int n = view.aircraft_count();
  std::vector<char> free(static_cast<std::size_t>(n), 0);
  std::vector<double> soc(static_cast<std::size_t>(n), 0.0);
  std::vector<int> at(static_cast<std::size_t>(n), -1);
  for (int id = 0; id < n; ++id) {
    const sdk::AircraftStatus a = view.aircraft(id);
    const auto u = static_cast<std::size_t>(id);
    free[u] = a.state == sdk::AircraftState::idle && a.vertiport >= 0;
    soc[u] = a.soc;
    at[u] = a.vertiport;
  }
  const sdk::AircraftSpec& spec = view.aircraft_spec();
  const int seats = spec.seats;
  const double reserve = spec.reserve_soc;
  auto refused = [&](const char* what, int id, const sdk::CommandResult& r) {
    ++rejected_;
    if (log_.enabled(sdk::LogLevel::debug))
      log_.debug(std::string(what) + " refused for aircraft " + std::to_string(id) + ": " +
                 r.reason);
  };
  auto fly = [&](Task& t, int id) {
    const sdk::CommandResult r = commands.fly({id, t.destination, seats});
    if (!r) {
      refused("planned flight", id, r);
      return false;
    }
    free[static_cast<std::size_t>(id)] = 0;
    t.done = true;
    t.commanded_s = now;
    t.flown_by = id;
    return true;
  };
  auto charge = [&](int id, double target, const char* what) {
    const sdk::CommandResult r = commands.charge({id, target});
    if (!r) {
      refused(what, id, r);
      return false;
    }
    free[static_cast<std::size_t>(id)] = 0;
    return true;
  };

  for (std::size_t q = first_open_; q < tasks_.size() && tasks_[q].due_s <= now + kTimeEps; ++q) {
    Task& t = tasks_[q];
    if (t.done || t.skipped) continue;
    if (open_task(t.itinerary) != static_cast<int>(q)) continue;  // an earlier task is open
    const int own = holder_[static_cast<std::size_t>(t.itinerary)];
    const bool here = own >= 0 && free[static_cast<std::size_t>(own)] &&
                      at[static_cast<std::size_t>(own)] == t.vertiport;
    if (!t.flight) {
      if (!here) continue;  // late: the session waits for its aircraft
      const double target = charge_target(view, t);
      if (soc[static_cast<std::size_t>(own)] >= target - kSocEps) {
        t.skipped = true;  // holds the SoC already
        continue;
      }
      if (!charge(own, target, "planned charge")) continue;
      t.done = true;
      t.commanded_s = now;
      t.flown_by = own;
      t.target_soc = target;
      if (target > grid_.soc_of_level(t.to_level) + kSocEps) ++longer_charges_;
      continue;
    }
    // The host's energy rule for the passengers that would board now.
    const int boarding = std::min(seats, view.waiting_passengers(t.vertiport, t.destination));
    const double used = view.estimate_flight(t.vertiport, t.destination, boarding, now).soc_used;
    auto able = [&](int id) { return soc[static_cast<std::size_t>(id)] - used >= reserve - 1e-12; };
    // Its own aircraft; a refusal (e.g. for an energy need the estimate does not show) counts
    // as lacking the energy.
    bool refused_own = false;
    if (here && able(own)) {
      if (fly(t, own)) continue;
      refused_own = true;
    }
    // Swap: another aircraft idle there that can fly it and whose own next task is not due;
    // the one whose next task is latest (none: latest), then the lowest id.
    std::vector<std::pair<double, int>> others;  // (next task's due time, id)
    // Not idle there yet in the tick it is due: it may become so later in this tick. Already
    // down at the origin (landing, taxiing in, deboarding): it is waited for, not swapped.
    bool landed_here = false;
    if (!here && own >= 0) {
      const sdk::AircraftStatus o = view.aircraft(own);
      landed_here = o.vertiport == t.vertiport && (o.state == sdk::AircraftState::arriving ||
                                                   o.state == sdk::AircraftState::deboarding);
    }
    const bool late = here || (!landed_here && (tick_settled || now > t.due_s + kTimeEps));
    for (int id = 0; late && id < n; ++id) {
      const auto u = static_cast<std::size_t>(id);
      if (id == own || !free[u] || at[u] != t.vertiport || !able(id)) continue;
      const int o = open_task(itinerary_of_[u]);
      const double next_due = o >= 0 ? tasks_[static_cast<std::size_t>(o)].due_s : kInf;
      if (next_due > now + kTimeEps) others.emplace_back(next_due, id);
    }
    std::stable_sort(others.begin(), others.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [next_due, other] : others) {
      if (!fly(t, other)) continue;
      exchange(t.itinerary, other);
      ++swaps_;
      if (log_.enabled(sdk::LogLevel::debug)) {
        const std::string why =
            !here         ? "not idle there"
            : refused_own ? "refused"
                          : "its SoC " + std::to_string(soc[static_cast<std::size_t>(own)]) +
                                " is short of " + std::to_string(used + reserve);
        log_.debug("aircraft " + std::to_string(other) + " takes over the itinerary of " +
                   (own >= 0 ? "aircraft " + std::to_string(own) : std::string("nobody")) +
                   " for the planned flight due at " + std::to_string(t.due_s) + " s (" + why +
                   ")");
      }
      break;
    }
    if (t.done) continue;
    if (!here) continue;  // late: the flight waits for its aircraft
    // Extra charge: to what the flight needs with every seat, now and when the charge ends.
    const auto& ports = view.network().vertiports;
    if (static_cast<std::size_t>(t.vertiport) < ports.size() &&
        ports[static_cast<std::size_t>(t.vertiport)].chargers > 0) {
      const double s = soc[static_cast<std::size_t>(own)];
      const double full = view.estimate_flight(t.vertiport, t.destination, seats, now).soc_used;
      double target = std::min(1.0, full + reserve + energy_margin_);
      if (std::isfinite(target) && target > s + kSocEps) {
        const double later = now + view.charge_time_s(s, target);
        const double then = view.estimate_flight(t.vertiport, t.destination, seats, later).soc_used;
        if (std::isfinite(then))
          target = std::min(1.0, std::max(full, then) + reserve + energy_margin_);
        if (charge(own, target, "extra charge")) ++extra_charges_;
        continue;
      }
    }
    // Nothing else helps: the host says why not (counted), and it is retried at the next event.
    if (!refused_own) fly(t, own);
  }
}

std::vector<sdk::Metric> OptimizedDispatch::metrics() const {
  std::int64_t planned = 0, flown = 0, pending = 0, after = 0, late = 0, off_step = 0;
  std::int64_t charges = 0, started = 0, skipped = 0, charges_pending = 0;
  std::vector<double> delays, charge_delays;
  for (const Task& t : tasks_) {
    if (t.next_day) {  // the next day's tasks, flown in the drain period
      after += t.flight && t.done ? 1 : 0;
      continue;
    }
    if (t.flight) {
      ++planned;
      if (t.done) {
        ++flown;
        delays.push_back(t.commanded_s - t.due_s);
        if (delays.back() > late_after_s_) ++late;
        if (delays.back() >= grid_.step_s - kTimeEps) ++off_step;
      } else {
        ++pending;
      }
    } else {
      ++charges;
      if (t.done) {
        ++started;
        charge_delays.push_back(t.commanded_s - t.due_s);
      } else if (t.skipped) {
        ++skipped;
      } else {
        ++charges_pending;
      }
    }
  }
  auto mean = [](const std::vector<double>& v) {
    return v.empty() ? 0.0
                     : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  };
  auto max = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  };
  auto count = [](std::int64_t n) { return static_cast<double>(n); };
  return {
      {"plan.fleet", count(fleet_), "1"},
      {"plan.flights.planned", count(planned), "1"},
      {"plan.flights.flown", count(flown), "1"},
      {"plan.flights.pending_at_end", count(pending), "1"},
      {"plan.flights.after_horizon", count(after), "1"},
      {"plan.late_flights", count(late), "1"},
      {"plan.flight_delay_s.mean", mean(delays), "s"},
      {"plan.flight_delay_s.p95", sdk::quantile(delays, 0.95), "s"},
      {"plan.flight_delay_s.max", max(delays), "s"},
      {"plan.charges.planned", count(charges), "1"},
      {"plan.charges.started", count(started), "1"},
      {"plan.charges.skipped", count(skipped), "1"},
      {"plan.charges.pending_at_end", count(charges_pending), "1"},
      {"plan.charge_delay_s.mean", mean(charge_delays), "s"},
      {"plan.charge_delay_s.max", max(charge_delays), "s"},
      {"plan.rejected_commands", count(rejected_), "1"},
      {"plan.tasks_without_rotation", count(unassigned_), "1"},
      {"plan.flights.off_step", count(off_step), "1"},
      {"plan.recovery.swaps", count(swaps_), "1"},
      {"plan.recovery.extra_charges", count(extra_charges_), "1"},
      {"plan.recovery.longer_charges", count(longer_charges_), "1"},
  };
}

}  // namespace vertisim::plugins
