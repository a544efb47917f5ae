#include "on_demand.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace vertisim::plugins {

using sdk::AircraftState;

namespace {
constexpr double kReadinessPeriodS = 600.0;
}  // namespace

// What one on_event call knows and has decided so far.
struct OnDemandDispatch::Round {
  Round(const sdk::NetworkView& v, sdk::CommandSink& c) : view(v), commands(c) {}
  const sdk::NetworkView& view;
  sdk::CommandSink& commands;
  int ports = 0;
  int seats = 0;
  sdk::TripRule rule;
  double now = 0.0;
  double reserve = 0.0;
  std::vector<sdk::AircraftStatus> fleet;
  std::vector<bool> used;    // aircraft commanded or counted for a trip in this round
  std::vector<double> need;  // exact-time cache for this round, NaN = not asked
  // Parking pads not yet promised, per vertiport: pads − aircraft staying there or bound there.
  std::vector<int> room;
  bool loaded = false;

  // Takes the snapshot of the fleet, only when a decision needs it (most passenger arrivals and
  // wakeups find no trip due).
  void load() {
    if (loaded) return;
    loaded = true;
    const auto pairs = static_cast<std::size_t>(ports) * static_cast<std::size_t>(ports);
    need.assign(pairs * static_cast<std::size_t>(seats + 1),
                std::numeric_limits<double>::quiet_NaN());
    const int count = view.aircraft_count();
    fleet.reserve(static_cast<std::size_t>(count));
    for (int id = 0; id < count; ++id) fleet.push_back(view.aircraft(id));
    used.assign(static_cast<std::size_t>(count), false);
    room.resize(static_cast<std::size_t>(ports));
    for (int v = 0; v < ports; ++v)
      room[static_cast<std::size_t>(v)] =
          view.network().vertiports[static_cast<std::size_t>(v)].parking_pads;
    for (const auto& a : fleet) {
      const int at = a.destination >= 0 ? a.destination : a.vertiport;
      if (at >= 0 && at < ports) --room[static_cast<std::size_t>(at)];
    }
  }
};

sdk::ParamSpecList OnDemandDispatch::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"max_wait", K::quantity, "min", "5 min", ">= 0",
       "set by the host to the scenario's `planning.max_wait` (the one trip-formation wait); "
       "a value here is a deprecated alias of it"},
      {"charge_to", K::fraction, "", "100 %", "(0, 1]", "target SoC of every charge and top-up"},
      {"top_up_below", K::fraction, "", "60 %", "[0, `charge_to`]",
       "a ready idle aircraft below this SoC tops up where a charger is free"},
      {"keep_ready", K::integer, "", "1", "[0, 1000000]",
       "ready idle aircraft a top-up must leave at its vertiport"},
      {"reposition", K::boolean, "", "true", "",
       "reposition aircraft to a due trip with none to fly it, and swap to make room"},
      {"energy_margin", K::fraction, "", "0 %", "[0, 1]",
       "SoC kept above flight + reserve when choosing or judging an aircraft"},
  };
  return sdk::param_list(specs);
}

void OnDemandDispatch::configure(const sdk::PluginContext& context) {
  const auto& params = context.params;
  const double inf = std::numeric_limits<double>::infinity();
  p_.max_wait_s = params.quantity("max_wait", "5 min", {0.0, inf});
  p_.charge_to = params.fraction("charge_to", 1.0);
  p_.top_up_below = params.fraction("top_up_below", 0.6);
  p_.keep_ready = static_cast<int>(params.integer("keep_ready", 1, {0.0, 1e6}));
  p_.reposition = params.boolean("reposition", true);
  p_.energy_margin = params.fraction("energy_margin", 0.0);
  if (p_.charge_to <= 0.0) params.fail("charge_to", "must be above 0 %");
  if (p_.top_up_below > p_.charge_to) params.fail("top_up_below", "must not exceed charge_to");
  log_ = context.log;
}

double OnDemandDispatch::need(Round& r, int origin, int destination, int passengers) {
  const auto k = (static_cast<std::size_t>(origin) * static_cast<std::size_t>(r.ports) +
                  static_cast<std::size_t>(destination)) *
                     static_cast<std::size_t>(r.seats + 1) +
                 static_cast<std::size_t>(passengers);
  if (std::isnan(r.need[k])) {
    r.need[k] = r.view.estimate_flight(origin, destination, passengers, r.now).soc_used;
  }
  return r.need[k];
}

double OnDemandDispatch::full_need(Round& r, int vertiport) {
  // Readiness only steers charging, so it is re-evaluated every kReadinessPeriodS of simulated
  // time (the flight energy changes with the wind, hourly in typical data).
  const auto minute = static_cast<std::int64_t>(std::floor(r.now / kReadinessPeriodS));
  const auto v = static_cast<std::size_t>(vertiport);
  if (full_need_minute_[v] != minute) {
    double worst = 0.0;
    for (int d = 0; d < r.ports; ++d) {
      if (d == vertiport) continue;
      worst = std::max(worst, r.view.estimate_flight(vertiport, d, r.seats, r.now).soc_used);
    }
    full_need_cache_[v] = worst;
    full_need_minute_[v] = minute;
  }
  return full_need_cache_[v];
}

void OnDemandDispatch::on_event(const sdk::NetworkEvent& event, const sdk::NetworkView& view,
                                sdk::CommandSink& commands) {
  Round r{view, commands};
  r.ports = static_cast<int>(view.network().vertiports.size());
  r.seats = view.aircraft_spec().seats;
  r.rule = sdk::TripRule{r.seats, p_.max_wait_s};
  r.now = view.now_s();
  r.reserve = view.aircraft_spec().reserve_soc;
  const auto pairs = static_cast<std::size_t>(r.ports) * static_cast<std::size_t>(r.ports);
  if (wake_requested_.size() != pairs || event.type == sdk::NetworkEventType::start) {
    wake_requested_.assign(pairs, std::numeric_limits<double>::quiet_NaN());
    full_need_cache_.assign(static_cast<std::size_t>(r.ports), 0.0);
    full_need_minute_.assign(static_cast<std::size_t>(r.ports),
                             std::numeric_limits<std::int64_t>::min());
  }
  if (r.seats <= 0 || r.ports < 2) return;
  // Trips, origin by origin, destination by destination.
  for (int o = 0; o < r.ports; ++o) {
    for (int d = 0; d < r.ports; ++d) {
      if (d == o) continue;
      // Passengers of this pair already provided for by an aircraft counted (not boarded).
      int covered = 0;
      for (;;) {
        const int queued = view.waiting_passengers(o, d);
        const int waiting = queued - covered;
        if (waiting <= 0) break;
        // The project's trip rule (sdk::TripRule): full, or the first has waited max_wait; a
        // backlog behind a trip already provided for leaves only when full.
        bool due = r.rule.full(waiting);
        if (covered == 0 && !due) {
          const double first = view.longest_waiting_since_s(o, d);
          const double deadline = r.rule.deadline_s(first);
          due = r.rule.deadline_reached(first, r.now);
          double& asked = wake_requested_[static_cast<std::size_t>(o * r.ports + d)];
          if (!due && !(asked == deadline)) {
            commands.wake_at(deadline);
            asked = deadline;
          }
        }
        if (!due) break;
        if (!serve_trip(r, o, d)) break;  // nothing more can be done for this pair now
        if (view.waiting_passengers(o, d) == queued) covered += std::min(waiting, r.seats);
      }
    }
  }
  // Charging changes only when an aircraft becomes idle or a charger frees up.
  if (event.type == sdk::NetworkEventType::start ||
      event.type == sdk::NetworkEventType::aircraft_idle ||
      event.type == sdk::NetworkEventType::charge_finished)
    charge_idle(r);
}

// Returns true if the trip was provided for (flown, or an aircraft counted/commanded for it).
bool OnDemandDispatch::serve_trip(Round& r, int o, int d) {
  r.load();
  const int load = std::min(r.view.waiting_passengers(o, d), r.seats);
  // 1. Fly with the fullest idle aircraft at o that has the energy.
  const double required = need(r, o, d, load) + r.reserve + p_.energy_margin;
  int best = -1;
  for (const auto& a : r.fleet) {
    if (r.used[static_cast<std::size_t>(a.id)] || a.state != AircraftState::idle ||
        a.vertiport != o)
      continue;
    if (a.soc < required) continue;
    if (best < 0 || a.soc > r.fleet[static_cast<std::size_t>(best)].soc) best = a.id;
  }
  if (best >= 0) {
    // Never send an aircraft where no parking pad will be left for it: make room first by
    // sending one of the aircraft parked there to o (where this trip takes one away).
    if (r.room[static_cast<std::size_t>(d)] <= 0) {
      // A swap: the trip frees a pad at o for the aircraft coming from d (both leave long before
      // either arrives).
      ++r.room[static_cast<std::size_t>(o)];
      const bool made = p_.reposition && make_room(r, d, o);
      --r.room[static_cast<std::size_t>(o)];
      if (!made) return false;
    }
    if (command_fly(r, best, d, r.seats)) {
      ++trips_;
      return true;
    }
    return false;
  }
  // 2. An aircraft getting ready at o or bound for it.
  for (const auto& a : r.fleet) {
    if (r.used[static_cast<std::size_t>(a.id)]) continue;
    const bool charging_here = a.state == AircraftState::charging && a.vertiport == o;
    const bool inbound =
        a.destination == o && a.state != AircraftState::idle && a.state != AircraftState::charging;
    if (charging_here || inbound) {
      r.used[static_cast<std::size_t>(a.id)] = true;
      return true;
    }
  }
  // 3. Charge an idle aircraft at o that lacks the energy (the fullest: it is ready soonest).
  int low = -1;
  for (const auto& a : r.fleet) {
    if (r.used[static_cast<std::size_t>(a.id)] || a.state != AircraftState::idle ||
        a.vertiport != o)
      continue;
    if (low < 0 || a.soc > r.fleet[static_cast<std::size_t>(low)].soc) low = a.id;
  }
  if (low >= 0 && r.view.network().vertiports[static_cast<std::size_t>(o)].chargers > 0) {
    return command_charge(r, low);
  }
  // 4. Reposition one from where it can be spared.
  if (p_.reposition) return reposition_to(r, o);
  return false;
}

bool OnDemandDispatch::reposition_to(Round& r, int o) {
  if (r.room[static_cast<std::size_t>(o)] <= 0) return false;  // no pad left for it at o
  int best_source = -1, best_spare = 0, best_aircraft = -1;
  for (int v = 0; v < r.ports; ++v) {
    if (v == o) continue;
    bool any_idle = false;
    for (const auto& a : r.fleet)
      any_idle = any_idle || (!r.used[static_cast<std::size_t>(a.id)] &&
                              a.state == AircraftState::idle && a.vertiport == v);
    if (!any_idle) continue;
    const int carry = std::min(r.view.waiting_passengers(v, o), r.seats);
    const double required = need(r, v, o, carry) + r.reserve + p_.energy_margin;
    int ready = 0, fullest = -1;
    for (const auto& a : r.fleet) {
      if (r.used[static_cast<std::size_t>(a.id)] || a.state != AircraftState::idle ||
          a.vertiport != v || a.soc < required)
        continue;
      ++ready;
      if (fullest < 0 || a.soc > r.fleet[static_cast<std::size_t>(fullest)].soc) fullest = a.id;
    }
    if (ready == 0) continue;
    // Trips due at v need its aircraft first.
    int due = 0;
    for (int d = 0; d < r.ports; ++d) {
      if (d == v) continue;
      const int w = r.view.waiting_passengers(v, d);
      if (w == 0) continue;
      if (r.rule.due(w, r.view.longest_waiting_since_s(v, d), r.now)) due += r.rule.trips(w);
    }
    const int spare = ready - due;
    if (spare > best_spare) {
      best_spare = spare;
      best_source = v;
      best_aircraft = fullest;
    }
  }
  if (best_source < 0) return false;
  // Take along whoever waits at the source for o (a trip formed early); empty otherwise.
  const int carry = std::min(r.view.waiting_passengers(best_source, o), r.seats);
  if (!command_fly(r, best_aircraft, o, carry > 0 ? r.seats : 0)) return false;
  ++repositionings_;
  if (log_.enabled(sdk::LogLevel::debug)) {
    const auto& ports = r.view.network().vertiports;
    log_.debug("reposition aircraft " + std::to_string(best_aircraft) + " " +
               ports[static_cast<std::size_t>(best_source)].id + " -> " +
               ports[static_cast<std::size_t>(o)].id + " with " + std::to_string(carry) +
               " passengers");
  }
  return true;
}

bool OnDemandDispatch::make_room(Round& r, int full, int to) {
  // The fullest idle aircraft at `full` that can fly to `to` (taking along whoever waits there
  // for `to`), if `to` has a pad left for it.
  if (r.room[static_cast<std::size_t>(to)] <= 0) return false;
  const int carry = std::min(r.view.waiting_passengers(full, to), r.seats);
  const double required = need(r, full, to, carry) + r.reserve + p_.energy_margin;
  int best = -1;
  for (const auto& a : r.fleet) {
    if (r.used[static_cast<std::size_t>(a.id)] || a.state != AircraftState::idle ||
        a.vertiport != full || a.soc < required)
      continue;
    if (best < 0 || a.soc > r.fleet[static_cast<std::size_t>(best)].soc) best = a.id;
  }
  if (best < 0 || !command_fly(r, best, to, carry > 0 ? r.seats : 0)) return false;
  ++repositionings_;
  return true;
}

bool OnDemandDispatch::command_fly(Round& r, int aircraft, int destination, int max_passengers) {
  r.used[static_cast<std::size_t>(aircraft)] = true;
  const auto result = r.commands.fly({aircraft, destination, max_passengers});
  if (!result) {
    rejected(r, "fly", aircraft, result);
    return false;
  }
  const int from = r.fleet[static_cast<std::size_t>(aircraft)].vertiport;
  if (from >= 0) ++r.room[static_cast<std::size_t>(from)];
  --r.room[static_cast<std::size_t>(destination)];
  return true;
}

bool OnDemandDispatch::command_charge(Round& r, int aircraft) {
  r.used[static_cast<std::size_t>(aircraft)] = true;
  if (r.fleet[static_cast<std::size_t>(aircraft)].soc >= p_.charge_to) return false;
  const auto result = r.commands.charge({aircraft, p_.charge_to});
  if (!result) {
    rejected(r, "charge", aircraft, result);
    return false;
  }
  ++charges_;
  return true;
}

void OnDemandDispatch::charge_idle(Round& r) {
  r.load();
  const auto& ports = r.view.network().vertiports;
  std::vector<int> free(static_cast<std::size_t>(r.ports), -1);   // -1: not asked yet
  std::vector<int> ready(static_cast<std::size_t>(r.ports), -1);  // idle ready aircraft, lazily
  const auto is_ready = [&](const sdk::AircraftStatus& a) {
    return a.soc >= full_need(r, a.vertiport) + r.reserve + p_.energy_margin;
  };
  const auto idle_here = [&](const sdk::AircraftStatus& a) {
    return !r.used[static_cast<std::size_t>(a.id)] && a.state == AircraftState::idle &&
           a.vertiport >= 0;
  };
  for (const auto& a : r.fleet) {
    if (!idle_here(a) || a.soc >= p_.charge_to) continue;
    const auto v = static_cast<std::size_t>(a.vertiport);
    if (ports[v].chargers <= 0) continue;
    if (free[v] < 0) free[v] = r.view.free_chargers(a.vertiport);
    if (!is_ready(a)) {
      if (command_charge(r, a.id) && free[v] > 0) --free[v];  // queues when none is free
      continue;
    }
    if (a.soc >= p_.top_up_below || free[v] == 0) continue;
    if (ready[v] < 0) {
      ready[v] = 0;
      for (const auto& b : r.fleet)
        if (idle_here(b) && b.vertiport == a.vertiport && is_ready(b)) ++ready[v];
    }
    if (ready[v] - 1 >= p_.keep_ready && command_charge(r, a.id)) {
      ++top_ups_;
      --free[v];
      --ready[v];
    }
  }
}

void OnDemandDispatch::rejected(const Round& r, const char* what, int aircraft,
                                const sdk::CommandResult& result) {
  ++rejected_;
  if (log_.enabled(sdk::LogLevel::debug)) {
    log_.debug(std::string(what) + " of aircraft " + std::to_string(aircraft) +
               " at t=" + std::to_string(r.now) + " s rejected: " + result.reason);
  }
}

}  // namespace vertisim::plugins
