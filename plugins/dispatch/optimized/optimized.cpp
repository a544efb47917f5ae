#include "optimized.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "vertisim/sdk/statistics.hpp"

namespace vertisim::plugins {
namespace {

constexpr double kTimeEps = 1e-6;  // s
constexpr double kSocEps = 1e-9;   // SoC values of planned levels are compared exactly

}  // namespace

sdk::ParamSpecList OptimizedDispatch::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"late_after", K::quantity, "min", "1 min", ">= 0",
       "a flight commanded later than this after its planned time counts as late"},
  };
  return sdk::param_list(specs);
}

void OptimizedDispatch::configure(const sdk::PluginContext& context) {
  const auto& params = context.params;
  late_after_s_ =
      params.quantity("late_after", "1 min", {0.0, std::numeric_limits<double>::infinity()});
  params.check_no_unknown_keys();
  horizon_s_ = context.scenario.horizon_s;
  log_ = context.log;
}

void OptimizedDispatch::build_tasks(const sdk::RunPlan& run) {
  const sdk::PlanningInputs& in = run.inputs;
  grid_ = in;
  fleet_ = run.plan.fleet_size;
  tasks_.clear();
  for (const sdk::PlannedFlight& f : run.plan.flights) {
    Task t;
    t.flight = true;
    t.due_s = f.departure_step * in.step_s;
    t.vertiport = f.origin;
    t.destination = f.destination;
    t.level = f.soc_level;
    for (int n = 0; n < f.count; ++n) tasks_.push_back(t);
    // The next day's flights that carry demand: flown after the horizon if passengers wait.
    const int demanded = in.flight_demand[in.index(f.origin, f.destination, f.departure_step)];
    t.next_day = true;
    t.due_s += in.steps * in.step_s;
    for (int n = 0; n < std::min(f.count, demanded); ++n) tasks_.push_back(t);
  }
  for (const sdk::PlannedCharge& c : run.plan.charges) {
    Task t;
    t.flight = false;
    t.due_s = c.start_step * in.step_s;
    t.vertiport = c.vertiport;
    t.level = c.from_level;
    t.to_level = c.to_level;
    for (int n = 0; n < c.count; ++n) tasks_.push_back(t);
  }
  std::stable_sort(tasks_.begin(), tasks_.end(), [](const Task& a, const Task& b) {
    if (a.due_s != b.due_s) return a.due_s < b.due_s;
    if (a.flight != b.flight) return a.flight;
    return a.level > b.level;
  });
  first_open_ = 0;
}

void OptimizedDispatch::assign_rotations(const sdk::RunPlan& run, const sdk::NetworkView& view) {
  const sdk::PlanningInputs& in = run.inputs;
  struct Token {
    int vertiport, level, available_step;
  };
  // Tokens of the starting state, matched to the real aircraft by vertiport and level (the host
  // places them in this order; the match makes no assumption about it).
  const std::vector<sdk::StartingAircraft> start = sdk::fleet_at_start(run);
  std::vector<Token> token(static_cast<std::size_t>(view.aircraft_count()), Token{-1, -1, 0});
  std::vector<bool> taken(token.size(), false);
  for (const sdk::StartingAircraft& s : start) {
    int best = -1;
    double best_gap = 0.0;
    for (int id = 0; id < view.aircraft_count(); ++id) {
      const sdk::AircraftStatus a = view.aircraft(id);
      if (taken[static_cast<std::size_t>(id)] || a.vertiport != s.vertiport) continue;
      const double gap = std::abs(a.soc - in.soc_of_level(s.soc_level));
      if (best < 0 || gap < best_gap - kSocEps) best = id, best_gap = gap;
    }
    if (best < 0) continue;
    taken[static_cast<std::size_t>(best)] = true;
    token[static_cast<std::size_t>(best)] = {s.vertiport, s.soc_level, s.available_step};
  }
  // Walk the day: tasks are sorted by due time.
  for (Task& t : tasks_) {
    if (t.next_day) continue;
    const int step = static_cast<int>(std::lround(t.due_s / in.step_s));
    int best = -1;
    for (std::size_t id = 0; id < token.size(); ++id) {
      const Token& k = token[id];
      if (k.vertiport != t.vertiport || k.available_step > step || k.level < t.level) continue;
      if (best < 0 || k.level < token[static_cast<std::size_t>(best)].level)
        best = static_cast<int>(id);
    }
    if (best < 0) {
      ++unassigned_;
      continue;
    }
    t.aircraft = best;
    Token& k = token[static_cast<std::size_t>(best)];
    // The aircraft flies from its own level; a session ends at its target level.
    const sdk::ArcEnd e =
        t.flight ? sdk::arc_end(in, sdk::PlannedFlight{t.vertiport, t.destination, step, k.level})
                 : sdk::arc_end(in, sdk::PlannedCharge{t.vertiport, step, t.level, t.to_level});
    k = {e.vertiport, e.soc_level, e.end_step};
  }
  if (unassigned_ > 0 && log_.enabled(sdk::LogLevel::warn)) {
    log_.warn(std::to_string(unassigned_) +
              " planned tasks found no aircraft in the plan's own flow; they go to any eligible "
              "aircraft");
  }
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
    assign_rotations(*plan, view);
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
  }
  // Passenger arrivals change nothing the plan depends on; every other event may free an
  // aircraft or make a task due.
  if (event.type == sdk::NetworkEventType::passenger_arrived) return;
  serve(view, commands);
}

void OptimizedDispatch::serve(const sdk::NetworkView& view, sdk::CommandSink& commands) {
  const double now = view.now_s();
  while (first_open_ < tasks_.size() && (tasks_[first_open_].done || tasks_[first_open_].skipped))
    ++first_open_;
  if (first_open_ == tasks_.size() || tasks_[first_open_].due_s > now + kTimeEps) return;

  struct Idle {
    int id;
    int vertiport;
    double soc;
    bool used;
  };
  std::vector<Idle> idle;
  for (int id = 0; id < view.aircraft_count(); ++id) {
    const sdk::AircraftStatus a = view.aircraft(id);
    if (a.state == sdk::AircraftState::idle && a.vertiport >= 0)
      idle.push_back({id, a.vertiport, a.soc, false});
  }
  // Least charge first: the best fit for a task is the first eligible one.
  std::stable_sort(idle.begin(), idle.end(),
                   [](const Idle& a, const Idle& b) { return a.soc < b.soc; });
  const int seats = view.aircraft_spec().seats;

  for (std::size_t q = first_open_; q < tasks_.size() && tasks_[q].due_s <= now + kTimeEps; ++q) {
    Task& t = tasks_[q];
    if (t.done || t.skipped) continue;
    const double need = grid_.soc_of_level(t.level) - kSocEps;
    const double target = grid_.soc_of_level(t.to_level);
    if (t.flight && t.next_day && view.waiting_passengers(t.vertiport, t.destination) == 0) {
      t.skipped = true;  // nobody carried over: the next day's flight is not needed
      continue;
    }
    // Its own aircraft when it is idle there; without a rotation, the best eligible one.
    bool holds_target = false;
    for (Idle& a : idle) {
      if (a.used || a.vertiport != t.vertiport) continue;
      if (t.aircraft >= 0 ? a.id != t.aircraft : a.soc < need) continue;
      if (!t.flight && a.soc >= target - kSocEps) {
        holds_target = true;  // holds the planned SoC already
        continue;
      }
      const sdk::CommandResult r =
          t.flight ? commands.fly({a.id, t.destination, seats}) : commands.charge({a.id, target});
      if (!r) {
        ++rejected_;
        if (log_.enabled(sdk::LogLevel::debug)) {
          log_.debug(std::string(t.flight ? "planned flight" : "planned charge") +
                     " refused for aircraft " + std::to_string(a.id) + ": " + r.reason);
        }
        continue;
      }
      a.used = true;
      t.done = true;
      t.commanded_s = now;
      break;
    }
    // A charge whose aircraft (without a rotation: an eligible one) already holds the target
    // is not needed; a refused one stays pending.
    if (!t.flight && !t.done && holds_target) t.skipped = true;
  }
}

std::vector<sdk::Metric> OptimizedDispatch::metrics() const {
  std::int64_t planned = 0, flown = 0, pending = 0, after = 0, late = 0;
  std::int64_t charges = 0, started = 0, skipped = 0, charges_pending = 0;
  std::vector<double> delays, charge_delays;
  for (const Task& t : tasks_) {
    if (t.flight && t.next_day) {
      after += t.done ? 1 : 0;
      continue;
    }
    if (t.flight) {
      ++planned;
      if (t.done) {
        ++flown;
        delays.push_back(t.commanded_s - t.due_s);
        if (delays.back() > late_after_s_) ++late;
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
  };
}

}  // namespace vertisim::plugins
