#include "network/day_simulation.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "kernel/time.hpp"

namespace vertisim::network {

using flight::FlightPhase;
using kernel::to_seconds;
using kernel::to_ticks;

namespace {

double en_route_duration_s(const FlightLeg& leg) {
  return leg.duration(FlightPhase::climb_transition) + leg.duration(FlightPhase::climb) +
         leg.duration(FlightPhase::cruise) + leg.duration(FlightPhase::descent) +
         leg.duration(FlightPhase::descent_transition);
}

double en_route_energy_j(const FlightLeg& leg) {
  return leg.energy(FlightPhase::climb_transition) + leg.energy(FlightPhase::climb) +
         leg.energy(FlightPhase::cruise) + leg.energy(FlightPhase::descent) +
         leg.energy(FlightPhase::descent_transition);
}

}  // namespace

// ------------------------------------------------------------------ construction

DaySimulation::DaySimulation(DayInputs inputs, sdk::DispatchPolicy& dispatch,
                             const sdk::ChargerModel& charger, FlightCalculator flights,
                             RecordSink* records, ErrorContext errors)
    : day_(std::move(inputs), charger, std::move(flights)),
      recorder_(day_, records),
      port_(day_, recorder_, dispatch, *this),
      errors_(errors) {
  place_fleet();
  if (day_.inputs.plan) {
    const sdk::PlanningInputs& grid = day_.inputs.plan->inputs;
    // This day and the next (flown in the drain period): the same periodic plan.
    const std::size_t day = grid.flight_demand.size();
    day_.plan_slots.assign(2 * day, 0);
    for (const sdk::PlannedFlight& f : day_.inputs.plan->plan.flights) {
      const std::size_t at = grid.index(f.origin, f.destination, f.departure_step);
      if (at >= day) continue;
      day_.plan_slots[at] += f.count;
      day_.plan_slots[day + at] += f.count;
    }
  }
  day_.passengers.reserve(day_.inputs.passengers.size());
  for (const auto& r : day_.inputs.passengers) day_.passengers.push_back(PassengerAgent{r});
}

DaySimulation::~DaySimulation() {
  // Queued events and suspended processes refer to this object: drop them before the members
  // they use.
  day_.sim.clear();
}

// The fleet at the start of the day: parked, or (a plan's steady state) still on an arc that
// crosses midnight and entering the network when it ends.
void DaySimulation::place_fleet() {
  const DayInputs& in = day_.inputs;
  const std::size_t n = in.network.vertiports.size();
  if (in.fleet.aircraft_per_vertiport.size() > n) {
    throw std::invalid_argument("DaySimulation: fleet placement lists " +
                                std::to_string(in.fleet.aircraft_per_vertiport.size()) +
                                " vertiports, the network has " + std::to_string(n));
  }
  if (!(in.fleet.initial_soc >= 0.0 && in.fleet.initial_soc <= 1.0)) {
    throw std::invalid_argument("DaySimulation: initial SoC must lie in [0, 1]");
  }
  std::vector<FleetPlacement::Aircraft> fleet =
      in.fleet.aircraft.value_or(std::vector<FleetPlacement::Aircraft>{});
  if (!in.fleet.aircraft) {
    for (std::size_t v = 0; v < in.fleet.aircraft_per_vertiport.size(); ++v) {
      const int count = in.fleet.aircraft_per_vertiport[v];
      if (count < 0) throw std::invalid_argument("DaySimulation: negative aircraft count");
      for (int k = 0; k < count; ++k) fleet.push_back({static_cast<int>(v), in.fleet.initial_soc});
    }
  }
  // Aircraft still on an arc of the starting state park at once where a pad is left after the
  // idle ones (earliest arc end first), and enter when their arc ends otherwise.
  std::vector<bool> delayed(fleet.size(), false);
  {
    std::vector<int> free(n, 0);
    for (std::size_t v = 0; v < n; ++v) free[v] = in.network.vertiports[v].parking_pads;
    std::vector<std::size_t> late;
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      const auto v = static_cast<std::size_t>(fleet[i].vertiport);
      if (fleet[i].available_s > 0.0)
        late.push_back(i);
      else if (v < n)
        --free[v];
    }
    std::stable_sort(late.begin(), late.end(), [&](std::size_t a, std::size_t b) {
      return fleet[a].available_s < fleet[b].available_s;
    });
    for (std::size_t i : late) {
      const auto v = static_cast<std::size_t>(fleet[i].vertiport);
      if (v < n && free[v] > 0)
        --free[v];
      else
        delayed[i] = true;
    }
  }
  // The processes below keep references to their aircraft: the vector never reallocates.
  day_.aircraft.reserve(fleet.size());
  std::vector<int> placed(n, 0);
  DayCounters& count = day_.counters;
  count.min_soc_seen = 1.0;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    const FleetPlacement::Aircraft& f = fleet[i];
    if (f.vertiport < 0 || static_cast<std::size_t>(f.vertiport) >= n)
      throw std::invalid_argument("DaySimulation: aircraft placed at an unknown vertiport");
    if (!(f.soc >= 0.0 && f.soc <= 1.0))
      throw std::invalid_argument("DaySimulation: initial SoC must lie in [0, 1]");
    const auto v = static_cast<std::size_t>(f.vertiport);
    AircraftAgent a;
    a.id = day_.aircraft_count();
    a.vertiport = f.vertiport;
    a.soc = f.soc;
    if (delayed[i]) {
      a.destination = f.vertiport;
      a.soc_liftoff = f.soc;
      a.activity = Activity::flying;
      day_.aircraft.push_back(std::move(a));
      count.min_soc_seen = std::min(count.min_soc_seen, f.soc);
      kernel::start(enter_from_previous_day(day_.aircraft.back().id, to_ticks(f.available_s)));
      continue;
    }
    if (++placed[v] > in.network.vertiports[v].parking_pads) {
      std::size_t at_v = 0;
      for (const auto& g : fleet) at_v += g.vertiport == f.vertiport ? 1 : 0;
      throw std::invalid_argument(
          "DaySimulation: " + std::to_string(at_v) + " aircraft placed at vertiport " +
          day_.port_id(f.vertiport) + ", which has " +
          std::to_string(in.network.vertiports[v].parking_pads) + " parking pads");
    }
    a.pad_at = a.vertiport;
    day_.vertiports[v].pads->request([] {});  // granted at once: parked at the start
    day_.aircraft.push_back(std::move(a));
    count.min_soc_seen = std::min(count.min_soc_seen, f.soc);
  }
}

// ------------------------------------------------------------------ the processes

// The flight, from the accepted fly command (passengers on board, origin and destination set)
// until the aircraft is parked at its destination.
kernel::Process DaySimulation::flight(int id) {
  AircraftAgent& a = day_.agent(id);
  Vertiport& origin = day_.port(a.origin);
  Vertiport& destination = day_.port(a.destination);
  kernel::Simulator& sim = day_.sim;

  if (!a.on_board.empty()) {  // passengers embark on the pad
    set_activity(a, Activity::boarding);
    co_await sim.delay(to_ticks(day_.inputs.operations.boarding_s));
  }
  if (day_.inputs.operations.ground_delay && !takes_plan_slot(a) &&
      !pad_in_sight(a.destination, a.origin)) {
    // Ground delay before airborne hold: released once the destination will have a pad for it.
    set_activity(a, Activity::ground_delay);
    const double since = day_.now_s();
    // In ticks: a limit reached by sums of seconds could stop a hair short of it for ever.
    const double limit_s = day_.inputs.operations.max_ground_delay_s;
    const kernel::Tick release = std::isfinite(limit_s) ? sim.now() + to_ticks(limit_s)
                                                        : std::numeric_limits<kernel::Tick>::max();
    bool at_limit = false;
    while (!pad_in_sight(a.destination, a.origin)) {
      if (sim.now() >= release) {
        at_limit = true;
        break;
      }
      co_await sim.delay(std::min(to_ticks(kGroundDelayRecheckS), release - sim.now()));
    }
    end_ground_delay(a, since, at_limit);
  }
  set_activity(a, Activity::taxi_out);  // pad -> FATO, keeping the pad
  co_await sim.delay(to_ticks(origin.layout.taxi_out_s));

  set_activity(a, Activity::departure_queue);  // behind the arrivals, by default
  a.waiting = Waiting::fato;
  co_await origin.fato->acquire(origin.fato_priority_departure);

  lift_off(a);                        // the pad is released, the airspace reserved
  kernel::start(climb_off_fato(id));  // the hover climb holds the FATO
  const double to_fix =
      a.leg.duration(FlightPhase::hover_climb) + en_route_duration_s(a.leg) + a.airspace_delay_s;
  co_await sim.delay(to_ticks(to_fix));
  kernel::start(arrival(id));
}

// From the approach fix of the destination until parked there: hold for a pad, then a FATO
// (with the energy watch of arrival_safety.cpp: minimum-energy priority, diversion, exhaustion),
// land, taxi in, deboard.
kernel::Process DaySimulation::arrival(int id) {
  AircraftAgent& a = day_.agent(id);
  Vertiport& destination = day_.port(a.destination);
  kernel::Simulator& sim = day_.sim;

  reach_fix(a);  // holds at the approach fix until a pad is assigned, then a FATO is free
  if (a.activity == Activity::out_of_service) co_return;  // the battery ran empty en route
  if (destination.free_pads() == 0 || destination.pads->queue_length() > 0) watch_energy(a);
  co_await destination.pads->acquire(a.min_energy ? kMinEnergyPriority : kPadPriority,
                                     &a.pad_request);
  a.pad_at = a.destination;
  a.waiting = Waiting::fato;
  if (!a.energy_watched && destination.fato->in_use() == destination.fato->capacity())
    watch_energy(a);
  co_await destination.fato->acquire(
      a.min_energy ? destination.fato_priority_arrival - 1 : destination.fato_priority_arrival,
      &a.fato_request);

  start_landing(a);  // the hover descent onto the FATO
  co_await sim.delay(to_ticks(a.leg.duration(FlightPhase::hover_descent)));

  touch_down(a);  // the FATO is blocked for the separation; taxi to the pad
  co_await sim.delay(to_ticks(destination.layout.taxi_in_s));

  if (!a.on_board.empty()) {  // passengers disembark
    set_activity(a, Activity::deboarding);
    co_await sim.delay(to_ticks(day_.inputs.operations.deboarding_s));
    deliver_passengers(a);
  }
  park(a);
}

// The take-off's use of the FATO: the hover climb, then the separation.
kernel::Process DaySimulation::climb_off_fato(int id) {
  AircraftAgent& a = day_.agent(id);
  co_await day_.sim.delay(to_ticks(a.leg.duration(FlightPhase::hover_climb)));
  a.fato_at = -1;
  a.vertiport = -1;
  set_activity(a, Activity::flying);
  block_fato(a.origin);
}

// A charge, from the accepted charge command: wait for a charger, charge to the target.
kernel::Process DaySimulation::charging(int id) {
  AircraftAgent& a = day_.agent(id);
  Vertiport& v = day_.port(a.vertiport);
  DayCounters& count = day_.counters;

  a.waiting = Waiting::charger;
  set_activity(a, Activity::charge_queue);
  co_await v.chargers->acquire();

  a.waiting = Waiting::none;
  a.charger_at = a.vertiport;
  a.charge_start_s = day_.now_s();
  count.charge_wait_s += a.charge_start_s - a.charge_request_s;
  const double duration = day_.session_s(a.soc, a.charge_target, a.charge_request_s);
  if (!std::isfinite(duration) || duration < 0.0) {
    throw std::runtime_error("the charger returned charging time " + std::to_string(duration) +
                             " s from SoC " + std::to_string(a.soc) + " to " +
                             std::to_string(a.charge_target));
  }
  set_activity(a, Activity::charging);
  co_await day_.sim.delay(to_ticks(duration));

  const double from = a.soc;
  settle_soc(a, a.charge_target, "charging");
  count.charged_energy_j += (a.soc - from) * day_.inputs.aircraft.battery_capacity_j;
  ++count.charge_sessions;
  v.chargers->release();
  a.charger_at = -1;
  recorder_.charge_finished(a, from);
  set_activity(a, Activity::idle);
  port_.notify({sdk::NetworkEventType::charge_finished, day_.now_s(), id, a.vertiport});
}

// An aircraft of the starting state whose arc ends at `at`: it takes a pad then.
kernel::Process DaySimulation::enter_from_previous_day(int id, kernel::Tick at) {
  AircraftAgent& a = day_.agent(id);
  co_await day_.sim.delay(at - day_.sim.now());
  a.waiting = Waiting::pad;
  co_await day_.port(a.destination).pads->acquire(kPadPriority);
  a.waiting = Waiting::none;
  a.pad_at = a.vertiport = a.destination;
  park(a);
}

// ------------------------------------------------------------------ the steps

void DaySimulation::passenger_arrives(int p) {
  PassengerAgent& passenger = day_.passengers[static_cast<std::size_t>(p)];
  const auto& r = passenger.request;
  passenger.status = PassengerStatus::waiting;
  ++day_.counters.passengers_arrived;
  day_.queue(r.origin, r.destination).push_back(p);
  recorder_.passenger_arrived(p);
  port_.notify(
      {sdk::NetworkEventType::passenger_arrived, day_.now_s(), -1, r.origin, r.destination});
}

void DaySimulation::lift_off(AircraftAgent& a) {
  Vertiport& v = day_.port(a.origin);
  const double now = day_.now_s();
  a.waiting = Waiting::none;
  v.departure_queue_s += now - a.since_s;
  v.pads->release();
  a.pad_at = -1;
  a.fato_at = a.origin;
  a.flight = static_cast<std::int64_t>(++day_.counters.flights_started);
  a.liftoff_s = now;
  a.soc_liftoff = a.soc;
  const int passengers = static_cast<int>(a.on_board.size());
  // The energy drawn is the flight engine's for the real lift-off time and load.
  a.leg = day_.flight_leg(a.origin, a.destination, passengers, a.command_s, now);
  const double climb_s = a.leg.duration(FlightPhase::hover_climb) +
                         a.leg.duration(FlightPhase::climb_transition) +
                         a.leg.duration(FlightPhase::climb);
  a.airspace_delay_s = day_.airspace.reserve(a.origin, a.destination, a.id, a.leg, now + climb_s);
  a.delay_energy_j =
      day_.replaying() ? 0.0 : a.airspace_delay_s * a.leg.mean_power_w(FlightPhase::cruise);
  a.hold_energy_j = 0.0;
  a.hold_power_w = -1.0;
  for (int p : a.on_board) {
    day_.passengers[static_cast<std::size_t>(p)].departed_s = now;
    day_.passengers[static_cast<std::size_t>(p)].flight = a.flight;
  }
  ++v.departures;
  v.passengers_departed += static_cast<std::uint64_t>(passengers);
  v.count_movement(now);
  recorder_.takeoff(a);
  set_activity(a, Activity::takeoff);
}

void DaySimulation::reach_fix(AircraftAgent& a) {
  const double cap = day_.inputs.aircraft.battery_capacity_j;
  a.fix_s = day_.now_s();
  const double used =
      a.leg.energy(FlightPhase::hover_climb) + en_route_energy_j(a.leg) + a.delay_energy_j;
  if (a.soc_liftoff - used / cap < 0.0) {
    exhaust(a, a.soc_liftoff - used / cap, "en route to the approach fix");
    return;
  }
  settle_soc(a, a.soc_liftoff - used / cap, "the flight to the approach fix");
  a.soc_fix = a.soc;
  a.energy_watched = false;
  a.min_energy = false;
  a.pad_request = {};
  a.fato_request = {};
  a.hold_power_w = day_.hold_power_w(a.destination, static_cast<int>(a.on_board.size()), a.fix_s);
  recorder_.flight_phases(a);
  set_activity(a, Activity::holding);
  a.waiting = Waiting::pad;
}

void DaySimulation::start_landing(AircraftAgent& a) {
  Vertiport& v = day_.port(a.destination);
  const double now = day_.now_s();
  a.waiting = Waiting::none;
  end_hold(a);
  a.fato_at = a.destination;
  a.vertiport = a.destination;
  a.landing_s = now;
  v.count_movement(now);
  set_activity(a, Activity::landing);
}

// The hold at the fix since fix_s, if any: counted, its energy (at the hold power) settled, and
// recorded.
void DaySimulation::end_hold(AircraftAgent& a) {
  const double hold = day_.now_s() - a.fix_s;
  if (!(hold > 0.0)) return;
  Vertiport& v = day_.port(a.destination);
  DayCounters& count = day_.counters;
  ++count.holds;
  ++v.holds;
  count.hold_s += hold;
  v.hold_s += hold;
  count.max_hold_s = std::max(count.max_hold_s, hold);
  v.max_hold_s = std::max(v.max_hold_s, hold);
  a.hold_energy_j = a.hold_power_w * hold;
  // At most to empty: the exhaustion event of the hold ends it there, unless the FATO was
  // granted in that very tick.
  settle_soc(a, std::max(0.0, a.soc - a.hold_energy_j / day_.inputs.aircraft.battery_capacity_j),
             "holding");
  recorder_.hold(a, hold);
}

void DaySimulation::touch_down(AircraftAgent& a) {
  Vertiport& v = day_.port(a.destination);
  DayCounters& count = day_.counters;
  const double cap = day_.inputs.aircraft.battery_capacity_j;
  const double now = day_.now_s();
  const double landed = a.soc - a.leg.energy(FlightPhase::hover_descent) / cap;
  if (landed < 0.0) {
    // The landing emptied the battery: it touched down (an emergency landing), with SoC 0.
    ++count.landed_empty;
    recorder_.energy_exhausted(a, "landing, short by " + fmt_double(-landed) + " of capacity");
  }
  settle_soc(a, std::max(0.0, landed), "landing");
  count.min_landing_soc = std::min(count.min_landing_soc, a.soc);
  const auto passengers = static_cast<std::uint64_t>(a.on_board.size());
  ++count.flights_completed;
  count.passengers_flown += passengers;
  if (passengers == 0) ++count.empty_flights;
  for (std::size_t k = 0; k < kPhases; ++k) count.phase_energy_j[k] += a.leg.phase_energy_j[k];
  count.hold_energy_j += a.hold_energy_j;
  count.delay_energy_j += a.delay_energy_j;
  const double energy = a.leg.energy_j + a.hold_energy_j + a.delay_energy_j;
  count.flight_energy_j += energy;
  count.max_flight_energy_j = std::max(count.max_flight_energy_j, energy);
  count.flight_time_s += now - a.liftoff_s;
  ++v.arrivals;
  v.passengers_arrived += passengers;
  for (int p : a.on_board) day_.passengers[static_cast<std::size_t>(p)].landed_s = now;
  const bool below = a.soc < day_.inputs.aircraft.reserve_soc - kSocTolerance;
  if (below) {
    ++count.reserve_violations;
    spdlog::warn("t={:.0f}s aircraft {} landed at {} with SoC {:.4f}, below the reserve {:.4f}",
                 now, a.id, day_.port_id(a.destination), a.soc, day_.inputs.aircraft.reserve_soc);
  }
  recorder_.touchdown(a, below);
  a.fato_at = -1;
  block_fato(a.destination);
  set_activity(a, Activity::taxi_in);
}

void DaySimulation::deliver_passengers(AircraftAgent& a) {
  if (a.diverted) day_.counters.diverted_passengers += a.on_board.size();
  for (int p : a.on_board) {
    PassengerAgent& passenger = day_.passengers[static_cast<std::size_t>(p)];
    passenger.status = PassengerStatus::delivered;
    passenger.delivered_s = day_.now_s();
    recorder_.delivered(a, p);
  }
  a.on_board.clear();
}

void DaySimulation::park(AircraftAgent& a) {
  a.destination = -1;
  a.diverted = false;
  a.diverted_from = -1;
  set_activity(a, Activity::idle);
  port_.notify({sdk::NetworkEventType::aircraft_idle, day_.now_s(), a.id, a.vertiport});
}

// After each take-off or landing the FATO stays blocked for the separation, then serves the next.
void DaySimulation::block_fato(int vertiport) {
  Vertiport& v = day_.port(vertiport);
  if (v.layout.fato_separation_s <= 0.0) {
    v.fato->release();
    return;
  }
  ++v.fato_in_separation;
  day_.sim.schedule_in(to_ticks(v.layout.fato_separation_s), [&v] {
    --v.fato_in_separation;
    v.fato->release();
  });
}

void DaySimulation::set_activity(AircraftAgent& a, Activity activity) {
  const double now = day_.now_s();
  a.time_s[static_cast<std::size_t>(a.activity)] += now - a.since_s;
  a.since_s = now;
  a.activity = activity;
  recorder_.state(a);
}

void DaySimulation::settle_soc(AircraftAgent& a, double new_soc, const char* where) {
  a.soc = new_soc;
  if (new_soc < day_.counters.min_soc_seen) day_.counters.min_soc_seen = new_soc;
  if (new_soc < 0.0) {
    ++day_.counters.negative_soc_events;
    spdlog::error("t={:.0f}s aircraft {} has SoC {:.4f} below zero after {}", day_.now_s(), a.id,
                  new_soc, where);
    recorder_.soc_below_zero(a, where);
  }
}

// ------------------------------------------------------------------ run

// An error during the day names the simulation time it happened at, keeping its type (callers
// tell bad input from a failing plugin by it); a located configuration error stays as it is.
void DaySimulation::run_events() {
  auto when = [this] {
    const double t = day_.now_s();
    char buf[96];
    std::snprintf(buf, sizeof buf,
                  "at simulation time %.3f s (%02d:%02d:%06.3f after the start): ", t,
                  static_cast<int>(t / 3600.0), static_cast<int>(std::fmod(t, 3600.0) / 60.0),
                  std::fmod(t, 60.0));
    return std::string(buf);
  };
  try {
    day_.sim.run_until(to_ticks(day_.inputs.horizon_s + day_.inputs.operations.drain_s));
  } catch (const sdk::ParamError&) {
    throw;
  } catch (...) {
    if (errors_) errors_(when());
    try {
      throw;
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(when() + e.what());
    } catch (const std::logic_error& e) {
      throw std::logic_error(when() + e.what());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(when() + e.what());
    }
  }
}

DayResult DaySimulation::run() {
  if (ran_) throw std::logic_error("DaySimulation::run: a day runs once");
  ran_ = true;
  kernel::Simulator& sim = day_.sim;
  for (std::size_t p = 0; p < day_.passengers.size(); ++p) {
    const double t = day_.passengers[p].request.arrival_time_s;
    if (!(t >= 0.0 && t < day_.inputs.horizon_s)) continue;  // outside the period: never arrives
    const auto& r = day_.passengers[p].request;
    const int n = day_.vertiport_count();
    if (r.origin < 0 || r.origin >= n || r.destination < 0 || r.destination >= n ||
        r.origin == r.destination) {
      throw std::invalid_argument("DaySimulation: passenger " + std::to_string(p) +
                                  " has an unknown vertiport or origin == destination");
    }
    const int id = static_cast<int>(p);
    // The passenger arrives on the kernel's clock (ms): waits and records count from there.
    const kernel::Tick tick = to_ticks(t);
    day_.passengers[p].request.arrival_time_s = to_seconds(tick);
    sim.schedule_at(tick, [this, id] { passenger_arrives(id); });
  }
  sim.schedule_at(
      0,
      [this] {
        port_.notify({sdk::NetworkEventType::start, 0.0});
      },
      -1);
  run_events();
  const double end = day_.now_s();
  for (auto& a : day_.aircraft) {
    // Close the time accounts, and account for energy drawn but not yet settled (an aircraft
    // still flying or holding at the end).
    a.time_s[static_cast<std::size_t>(a.activity)] += end - a.since_s;
    a.since_s = end;
    const double soc = day_.soc_now(a);
    if (soc < day_.counters.min_soc_seen) day_.counters.min_soc_seen = soc;
    if (soc < 0.0 && a.soc >= 0.0) {
      ++day_.counters.negative_soc_events;
      spdlog::error("t={:.0f}s aircraft {} is still {} with SoC {:.4f}, below zero", end, a.id,
                    to_string(a.activity), soc);
    }
  }

  DayResult result;
  result.events = sim.executed();
  result.audit = audit(day_);
  result.summary = summarize(day_);
  // The policy's own figures (e.g. plan adherence) follow the simulation's.
  for (sdk::Metric& m : port_.policy_metrics()) result.summary.metrics.push_back(std::move(m));
  return result;
}

}  // namespace vertisim::network
