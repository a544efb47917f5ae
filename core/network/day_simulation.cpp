#include "network/day_simulation.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "geo/great_circle.hpp"
#include "kernel/time.hpp"
#include "plugin/catalog.hpp"

namespace vertisim::network {

using flight::FlightPhase;
using flight::phase_index;
using kernel::to_seconds;
using kernel::to_ticks;

namespace {

constexpr int kDispatchPriority = 10;  // policy wakeups run after same-time state changes
static_assert(sdk::kTickS == 1.0 / kernel::kTicksPerSecond, "the SDK states the kernel's tick");
constexpr double kSocTolerance = 1e-9;

std::string fmt_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// En-route phases: everything between the hover climb and the hover descent.
constexpr std::array<FlightPhase, 5> kEnRoute = {FlightPhase::climb_transition, FlightPhase::climb,
                                                 FlightPhase::cruise, FlightPhase::descent,
                                                 FlightPhase::descent_transition};

double en_route_duration_s(const FlightLeg& leg) {
  double t = 0.0;
  for (FlightPhase p : kEnRoute) t += leg.duration(p);
  return t;
}

double en_route_energy_j(const FlightLeg& leg) {
  double e = 0.0;
  for (FlightPhase p : kEnRoute) e += leg.energy(p);
  return e;
}

}  // namespace

// ------------------------------------------------------------------ construction

DaySimulation::DaySimulation(DayInputs inputs, sdk::DispatchPolicy& dispatch,
                             std::string dispatch_name, const sdk::ChargerModel& charger,
                             std::string charger_name, FlightCalculator flights,
                             RecordSink* records)
    : inputs_(std::move(inputs)),
      dispatch_(dispatch),
      dispatch_name_(std::move(dispatch_name)),
      charger_(charger),
      charger_name_(std::move(charger_name)),
      flights_(std::move(flights)),
      records_(records),
      airspace_(static_cast<int>(inputs_.network.vertiports.size()), inputs_.airspace) {
  if (!flights_.leg) throw std::invalid_argument("DaySimulation: the flight calculator is empty");
  const std::size_t n = inputs_.network.vertiports.size();
  if (inputs_.fleet.aircraft_per_vertiport.size() > n) {
    throw std::invalid_argument("DaySimulation: fleet placement lists " +
                                std::to_string(inputs_.fleet.aircraft_per_vertiport.size()) +
                                " vertiports, the network has " + std::to_string(n));
  }
  if (!(inputs_.fleet.initial_soc >= 0.0 && inputs_.fleet.initial_soc <= 1.0)) {
    throw std::invalid_argument("DaySimulation: initial SoC must lie in [0, 1]");
  }
  vertiports_.reserve(n);
  for (std::size_t v = 0; v < n; ++v) {
    const VertiportLayout& layout =
        v < inputs_.layouts.size() ? inputs_.layouts[v] : inputs_.layout;
    vertiports_.emplace_back(sim_, inputs_.network.vertiports[v], layout,
                             inputs_.operations.arrivals_first);
  }
  queues_.resize(n * n);
  std::vector<FleetPlacement::Aircraft> fleet =
      inputs_.fleet.aircraft.value_or(std::vector<FleetPlacement::Aircraft>{});
  if (!inputs_.fleet.aircraft) {
    for (std::size_t v = 0; v < inputs_.fleet.aircraft_per_vertiport.size(); ++v) {
      const int count = inputs_.fleet.aircraft_per_vertiport[v];
      if (count < 0) throw std::invalid_argument("DaySimulation: negative aircraft count");
      for (int k = 0; k < count; ++k)
        fleet.push_back({static_cast<int>(v), inputs_.fleet.initial_soc});
    }
  }
  // Aircraft still on an arc of the starting state park at once where a pad is left after the
  // idle ones (earliest arc end first), and enter when their arc ends otherwise.
  std::vector<bool> delayed(fleet.size(), false);
  {
    std::vector<int> free(n, 0);
    for (std::size_t v = 0; v < n; ++v) free[v] = inputs_.network.vertiports[v].parking_pads;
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
  std::vector<int> placed(n, 0);
  min_soc_seen_ = 1.0;
  for (std::size_t i = 0; i < fleet.size(); ++i) {
    const FleetPlacement::Aircraft& f = fleet[i];
    if (f.vertiport < 0 || static_cast<std::size_t>(f.vertiport) >= n)
      throw std::invalid_argument("DaySimulation: aircraft placed at an unknown vertiport");
    if (!(f.soc >= 0.0 && f.soc <= 1.0))
      throw std::invalid_argument("DaySimulation: initial SoC must lie in [0, 1]");
    const auto v = static_cast<std::size_t>(f.vertiport);
    if (delayed[i]) {
      AircraftAgent a;
      a.id = static_cast<int>(aircraft_.size());
      a.vertiport = f.vertiport;
      a.destination = f.vertiport;
      a.soc = a.soc_liftoff = f.soc;
      a.activity = Activity::flying;
      const int id = a.id;
      sim_.schedule_at(to_ticks(f.available_s), [this, id] { enter_network(id); });
      aircraft_.push_back(std::move(a));
      min_soc_seen_ = std::min(min_soc_seen_, f.soc);
      continue;
    }
    if (++placed[v] > inputs_.network.vertiports[v].parking_pads) {
      std::size_t count = 0;
      for (const auto& g : fleet) count += g.vertiport == f.vertiport ? 1 : 0;
      throw std::invalid_argument(
          "DaySimulation: " + std::to_string(count) + " aircraft placed at vertiport " +
          port_id(f.vertiport) + ", which has " +
          std::to_string(inputs_.network.vertiports[v].parking_pads) + " parking pads");
    }
    AircraftAgent a;
    a.id = static_cast<int>(aircraft_.size());
    a.vertiport = f.vertiport;
    a.soc = f.soc;
    a.pad_at = a.vertiport;
    vertiports_[v].pads->request([] {});  // granted at once: parked at the start
    aircraft_.push_back(std::move(a));
    min_soc_seen_ = std::min(min_soc_seen_, f.soc);
  }
  passengers_.reserve(inputs_.passengers.size());
  for (const auto& r : inputs_.passengers) passengers_.push_back(PassengerAgent{r});
}

DaySimulation::~DaySimulation() {
  // Queued events may refer to this object: drop them before the members they use.
  sim_.clear();
}

std::vector<sdk::TableSchema> DaySimulation::tables() {
  return {
      {"flights",
       {"flight",
        "aircraft",
        "origin",
        "destination",
        "passengers",
        "repositioning",
        "command_s",
        "departure_s",
        "fix_s",
        "landing_s",
        "arrival_s",
        "duration_s",
        "hold_s",
        "airspace_delay_s",
        "energy_kwh",
        "hover_climb_kwh",
        "climb_transition_kwh",
        "climb_kwh",
        "cruise_kwh",
        "descent_kwh",
        "descent_transition_kwh",
        "hover_descent_kwh",
        "hold_kwh",
        "airspace_delay_kwh",
        "soc_departure",
        "soc_arrival",
        "below_reserve"}},
      {"passengers",
       {"passenger", "origin", "destination", "arrival_s", "boarded_s", "departed_s", "landed_s",
        "delivered_s", "wait_s", "boarding_s", "flight_s", "trip_s", "aircraft", "flight"}},
      {"charges",
       {"aircraft", "vertiport", "request_s", "start_s", "end_s", "wait_s", "soc_from", "soc_to",
        "energy_kwh"}},
      {"events", {"time_s", "event", "aircraft", "vertiport", "other", "detail"}},
      {"trajectory",
       {"time_s", "aircraft", "state", "vertiport", "lat", "lon", "altitude_m", "soc"}},
  };
}

// ------------------------------------------------------------------ view

double DaySimulation::now_s() const {
  return to_seconds(sim_.now());
}

int DaySimulation::aircraft_count() const {
  return static_cast<int>(aircraft_.size());
}

const std::string& DaySimulation::port_id(int v) const {
  static const std::string none;
  if (v < 0 || v >= static_cast<int>(inputs_.network.vertiports.size())) return none;
  return inputs_.network.vertiports[static_cast<std::size_t>(v)].id;
}

double DaySimulation::flight_energy_until(const AircraftAgent& a, double t) const {
  // Energy drawn from lift-off until `t` seconds later, linear within each phase; the airspace
  // delay is flown as part of the cruise.
  double e = 0.0;
  double left = t;
  const auto step = [&](double duration, double energy) {
    if (left <= 0.0) return;
    if (left >= duration) {
      e += energy;
      left -= duration;
    } else {
      e += energy * (left / duration);
      left = 0.0;
    }
  };
  step(a.leg.duration(FlightPhase::hover_climb), a.leg.energy(FlightPhase::hover_climb));
  step(a.leg.duration(FlightPhase::climb_transition), a.leg.energy(FlightPhase::climb_transition));
  step(a.leg.duration(FlightPhase::climb), a.leg.energy(FlightPhase::climb));
  step(a.leg.duration(FlightPhase::cruise) + a.airspace_delay_s,
       a.leg.energy(FlightPhase::cruise) + a.delay_energy_j);
  step(a.leg.duration(FlightPhase::descent), a.leg.energy(FlightPhase::descent));
  step(a.leg.duration(FlightPhase::descent_transition),
       a.leg.energy(FlightPhase::descent_transition));
  return e;
}

double DaySimulation::soc_now(const AircraftAgent& a) const {
  const double cap = inputs_.aircraft.battery_capacity_j;
  if (!(cap > 0.0)) return a.soc;
  switch (a.activity) {
    case Activity::takeoff:
    case Activity::flying:
      return a.soc_liftoff - flight_energy_until(a, now_s() - a.liftoff_s) / cap;
    case Activity::holding:
      return a.soc - std::max(0.0, a.hold_power_w) * (now_s() - a.fix_s) / cap;
    case Activity::landing: {
      const double d = a.leg.duration(FlightPhase::hover_descent);
      const double f = d > 0.0 ? std::min(1.0, (now_s() - a.landing_s) / d) : 0.0;
      return a.soc - f * a.leg.energy(FlightPhase::hover_descent) / cap;
    }
    default: return a.soc;
  }
}

sdk::AircraftStatus DaySimulation::aircraft(int id) const {
  if (id < 0 || id >= aircraft_count()) return {};
  const AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  const bool airborne = a.activity == Activity::flying || a.activity == Activity::holding;
  return sdk::AircraftStatus{a.id,
                             sdk_state(a.activity),
                             airborne ? -1 : a.vertiport,
                             a.destination,
                             soc_now(a),
                             static_cast<int>(a.on_board.size())};
}

std::deque<int>& DaySimulation::queue(int origin, int destination) {
  return queues_[static_cast<std::size_t>(origin) * vertiports_.size() +
                 static_cast<std::size_t>(destination)];
}
const std::deque<int>& DaySimulation::queue(int origin, int destination) const {
  return queues_[static_cast<std::size_t>(origin) * vertiports_.size() +
                 static_cast<std::size_t>(destination)];
}

int DaySimulation::waiting_passengers(int origin, int destination) const {
  const int n = static_cast<int>(vertiports_.size());
  if (origin < 0 || origin >= n || destination < 0 || destination >= n) return 0;
  return static_cast<int>(queue(origin, destination).size());
}

double DaySimulation::longest_waiting_since_s(int origin, int destination) const {
  if (waiting_passengers(origin, destination) == 0) return std::numeric_limits<double>::quiet_NaN();
  return passengers_[static_cast<std::size_t>(queue(origin, destination).front())]
      .request.arrival_time_s;
}

FlightLeg DaySimulation::leg(int origin, int destination, int passengers,
                             double departure_s) const {
  FlightLeg l = flights_.leg(origin, destination, passengers, departure_s);
  bool ok = std::isfinite(l.soc_used) && std::isfinite(l.energy_j) && l.energy_j >= 0.0;
  for (std::size_t k = 0; k < kPhases; ++k) {
    ok = ok && std::isfinite(l.phase_duration_s[k]) && l.phase_duration_s[k] >= 0.0 &&
         std::isfinite(l.phase_energy_j[k]) && l.phase_energy_j[k] >= 0.0;
  }
  if (!ok) {
    throw std::runtime_error("flight calculator returned an invalid leg " + port_id(origin) +
                             " -> " + port_id(destination) + " at " + fmt_double(departure_s) +
                             " s: negative or non-finite duration or energy");
  }
  return l;
}

sdk::FlightEstimate DaySimulation::estimate_flight(int origin, int destination, int passengers,
                                                   double departure_s) const {
  const int n = static_cast<int>(vertiports_.size());
  if (origin < 0 || origin >= n || destination < 0 || destination >= n || origin == destination ||
      passengers < 0 || passengers > inputs_.aircraft.seats) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
            std::numeric_limits<double>::quiet_NaN()};
  }
  sdk::FlightEstimate e = leg(origin, destination, passengers, departure_s).estimate();
  e.duration_s += vertiports_[static_cast<std::size_t>(origin)].layout.taxi_out_s +
                  vertiports_[static_cast<std::size_t>(destination)].layout.taxi_in_s;
  return e;
}

int DaySimulation::free_chargers(int vertiport) const {
  if (vertiport < 0 || vertiport >= static_cast<int>(vertiports_.size())) return 0;
  return vertiports_[static_cast<std::size_t>(vertiport)].free_chargers();
}

double DaySimulation::charge_time_s(double soc_from, double soc_to) const {
  return plugin::guarded_call(charger_name_, "plugins.charger", "time_to_charge_s", [&] {
    return charger_.time_to_charge_s(soc_from, soc_to, inputs_.aircraft.battery_capacity_j);
  });
}

// ------------------------------------------------------------------ commands

sdk::CommandResult DaySimulation::reject(int aircraft, std::string reason) {
  ++rejected_commands_;
  spdlog::debug("t={:.0f}s command rejected: {}", now_s(), reason);
  if (records_) event_row("rejected", aircraft, -1, -1, reason);
  return sdk::CommandResult{false, std::move(reason)};
}

sdk::CommandResult DaySimulation::fly(const sdk::FlyCommand& c) {
  ++commands_fly_;
  if (c.aircraft < 0 || c.aircraft >= aircraft_count()) {
    return reject(-1, "fly: unknown aircraft " + std::to_string(c.aircraft));
  }
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(c.aircraft)];
  const std::string who = "fly: aircraft " + std::to_string(a.id);
  const int n = static_cast<int>(vertiports_.size());
  if (c.destination < 0 || c.destination >= n) {
    return reject(a.id, "fly: unknown destination vertiport " + std::to_string(c.destination));
  }
  if (a.activity != Activity::idle) {
    return reject(a.id, who + " is " + sdk::to_string(sdk_state(a.activity)) + " (" +
                            to_string(a.activity) + "), not idle");
  }
  if (c.destination == a.vertiport) return reject(a.id, who + " is already there");
  if (c.max_passengers < 0 || c.max_passengers > inputs_.aircraft.seats) {
    return reject(a.id, "fly: max_passengers " + std::to_string(c.max_passengers) + " outside 0.." +
                            std::to_string(inputs_.aircraft.seats));
  }
  if (!vertiports_[static_cast<std::size_t>(c.destination)].pads) {
    return reject(a.id, "fly: vertiport " + port_id(c.destination) + " has no parking pad");
  }
  auto& waiting = queue(a.vertiport, c.destination);
  const int boarding = std::min<int>(c.max_passengers, static_cast<int>(waiting.size()));
  const FlightLeg estimate = leg(a.vertiport, c.destination, boarding, now_s());
  if (!(a.soc - estimate.soc_used >= inputs_.aircraft.reserve_soc - 1e-12)) {
    return reject(a.id, who + " has SoC " + fmt_double(a.soc) + " but the flight uses " +
                            fmt_double(estimate.soc_used) + " and the reserve is " +
                            fmt_double(inputs_.aircraft.reserve_soc));
  }

  for (int k = 0; k < boarding; ++k) {
    const int p = waiting.front();
    waiting.pop_front();
    PassengerAgent& passenger = passengers_[static_cast<std::size_t>(p)];
    passenger.status = PassengerStatus::on_board;
    passenger.boarded_s = now_s();
    passenger.aircraft = a.id;
    a.on_board.push_back(p);
  }
  a.origin = a.vertiport;
  a.destination = c.destination;
  a.repositioning = c.max_passengers == 0;
  a.command_s = now_s();
  if (a.repositioning) ++repositioning_flights_;
  if (records_) {
    event_row("fly", a.id, a.origin, a.destination,
              "passengers=" + std::to_string(boarding) + (a.repositioning ? " repositioning" : ""));
  }
  const int id = a.id;
  if (boarding > 0) {
    set_activity(a, Activity::boarding);
    sim_.schedule_in(to_ticks(inputs_.operations.boarding_s), [this, id] { start_taxi_out(id); });
  } else {
    start_taxi_out(id);
  }
  return sdk::CommandResult{true, {}};
}

sdk::CommandResult DaySimulation::charge(const sdk::ChargeCommand& c) {
  ++commands_charge_;
  if (c.aircraft < 0 || c.aircraft >= aircraft_count()) {
    return reject(-1, "charge: unknown aircraft " + std::to_string(c.aircraft));
  }
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(c.aircraft)];
  if (a.activity != Activity::idle) {
    return reject(a.id, "charge: aircraft " + std::to_string(a.id) + " is " +
                            sdk::to_string(sdk_state(a.activity)) + " (" + to_string(a.activity) +
                            "), not idle");
  }
  if (!(c.target_soc > a.soc) || c.target_soc > 1.0) {
    return reject(a.id, "charge: target SoC " + fmt_double(c.target_soc) + " must lie in (" +
                            fmt_double(a.soc) + ", 1]");
  }
  Vertiport& v = vertiports_[static_cast<std::size_t>(a.vertiport)];
  if (!v.chargers) {
    return reject(a.id, "charge: vertiport " + port_id(a.vertiport) + " has no charger");
  }
  a.charge_target = c.target_soc;
  a.charge_request_s = now_s();
  a.waiting = Waiting::charger;
  if (records_) event_row("charge", a.id, a.vertiport, -1, "target=" + fmt_double(c.target_soc));
  set_activity(a, Activity::charge_queue);
  const int id = a.id;
  v.chargers->request([this, id] { start_charging(id); });
  return sdk::CommandResult{true, {}};
}

sdk::WakeupResult DaySimulation::wake_at(double time_s) {
  if (!std::isfinite(time_s)) {
    sdk::CommandResult r = reject(-1, "wake_at: time " + fmt_double(time_s) + " is not finite");
    return sdk::WakeupResult{false, std::numeric_limits<double>::quiet_NaN(), std::move(r.reason)};
  }
  // A wakeup never asks for its own tick again (that would keep the clock from advancing): from
  // inside one, a time at or before now runs at the next tick. From any other event it runs in
  // this tick, after this tick's state changes (kDispatchPriority).
  const kernel::Tick earliest = in_wakeup_ ? sim_.now() + 1 : sim_.now();
  const kernel::Tick end = to_ticks(inputs_.horizon_s + inputs_.operations.drain_s);
  if (time_s > to_seconds(end) + 1.0) {
    // After the end of the run: it never comes (and may not fit a Tick).
    const double rounded = std::round(time_s * kernel::kTicksPerSecond) / kernel::kTicksPerSecond;
    return sdk::WakeupResult{true, std::isfinite(rounded) ? rounded : time_s, {}};
  }
  const kernel::Tick t = time_s <= now_s() ? earliest : std::max(earliest, to_ticks(time_s));
  if (t > end) return sdk::WakeupResult{true, to_seconds(t), {}};
  if (pending_wakeups_.insert(t).second) {  // one wakeup per distinct tick
    sim_.schedule_at(
        t,
        [this, t] {
          pending_wakeups_.erase(t);
          in_wakeup_ = true;
          try {
            notify({sdk::NetworkEventType::wakeup, now_s()});
          } catch (...) {
            in_wakeup_ = false;
            throw;
          }
          in_wakeup_ = false;
        },
        kDispatchPriority);
  }
  return sdk::WakeupResult{true, to_seconds(t), {}};
}

// ------------------------------------------------------------------ processes

void DaySimulation::notify(const sdk::NetworkEvent& event) {
  plugin::guarded_call(dispatch_name_, "plugins.dispatch", "on_event",
                       [&] { dispatch_.on_event(event, *this, *this); });
}

void DaySimulation::set_activity(AircraftAgent& a, Activity activity) {
  const double now = now_s();
  a.time_s[static_cast<std::size_t>(a.activity)] += now - a.since_s;
  a.since_s = now;
  a.activity = activity;
  if (records_ && activity != Activity::flying && activity != Activity::holding) trace_ground(a);
}

void DaySimulation::settle_soc(AircraftAgent& a, double new_soc, const char* where) {
  a.soc = new_soc;
  if (new_soc < min_soc_seen_) min_soc_seen_ = new_soc;
  if (new_soc < 0.0) {
    ++negative_soc_events_;
    spdlog::error("t={:.0f}s aircraft {} has SoC {:.4f} below zero after {}", now_s(), a.id,
                  new_soc, where);
    if (records_) event_row("soc_below_zero", a.id, a.vertiport, -1, where);
  }
}

void DaySimulation::passenger_arrives(int p) {
  PassengerAgent& passenger = passengers_[static_cast<std::size_t>(p)];
  const auto& r = passenger.request;
  passenger.status = PassengerStatus::waiting;
  ++passengers_arrived_;
  queue(r.origin, r.destination).push_back(p);
  if (records_) event_row("passenger_arrived", -1, r.origin, r.destination, std::to_string(p));
  notify({sdk::NetworkEventType::passenger_arrived, now_s(), -1, r.origin, r.destination});
}

void DaySimulation::start_taxi_out(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  set_activity(a, Activity::taxi_out);
  sim_.schedule_in(to_ticks(vertiports_[static_cast<std::size_t>(a.origin)].layout.taxi_out_s),
                   [this, id] { request_departure(id); });
}

void DaySimulation::request_departure(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  Vertiport& v = vertiports_[static_cast<std::size_t>(a.origin)];
  set_activity(a, Activity::departure_queue);
  a.waiting = Waiting::fato;
  v.fato->request([this, id] { take_off(id); }, v.fato_priority_departure);
}

void DaySimulation::take_off(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  Vertiport& v = vertiports_[static_cast<std::size_t>(a.origin)];
  const double now = now_s();
  a.waiting = Waiting::none;
  v.departure_queue_s += now - a.since_s;
  v.pads->release();
  a.pad_at = -1;
  a.fato_at = a.origin;
  a.flight = static_cast<std::int64_t>(++flights_started_);
  a.liftoff_s = now;
  a.soc_liftoff = a.soc;
  const int passengers = static_cast<int>(a.on_board.size());
  // The energy drawn is the flight engine's for the real lift-off time and load.
  a.leg = leg(a.origin, a.destination, passengers, now);
  const double climb_s = a.leg.duration(FlightPhase::hover_climb) +
                         a.leg.duration(FlightPhase::climb_transition) +
                         a.leg.duration(FlightPhase::climb);
  a.airspace_delay_s = airspace_.reserve(a.origin, a.destination, a.id, a.leg, now + climb_s);
  a.delay_energy_j = a.airspace_delay_s * a.leg.mean_power_w(FlightPhase::cruise);
  a.hold_energy_j = 0.0;
  a.hold_power_w = -1.0;
  for (int p : a.on_board) {
    passengers_[static_cast<std::size_t>(p)].departed_s = now;
    passengers_[static_cast<std::size_t>(p)].flight = a.flight;
  }
  ++v.departures;
  v.passengers_departed += static_cast<std::uint64_t>(passengers);
  v.count_movement(now);
  if (records_) {
    event_row("takeoff", a.id, a.origin, a.destination,
              "flight=" + std::to_string(a.flight) +
                  (a.airspace_delay_s > 0 ? " airspace_delay_s=" + fmt_double(a.airspace_delay_s)
                                          : std::string()));
  }
  set_activity(a, Activity::takeoff);
  const kernel::Tick liftoff = sim_.now();
  sim_.schedule_at(liftoff + to_ticks(a.leg.duration(FlightPhase::hover_climb)),
                   [this, id] { leave_fato_after_takeoff(id); });
  const double to_fix =
      a.leg.duration(FlightPhase::hover_climb) + en_route_duration_s(a.leg) + a.airspace_delay_s;
  sim_.schedule_at(liftoff + to_ticks(to_fix), [this, id] { reach_fix(id); });
}

void DaySimulation::leave_fato_after_takeoff(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  a.fato_at = -1;
  a.vertiport = -1;
  set_activity(a, Activity::flying);
  block_fato(a.origin);
}

void DaySimulation::block_fato(int vertiport) {
  Vertiport& v = vertiports_[static_cast<std::size_t>(vertiport)];
  if (v.layout.fato_separation_s <= 0.0) {
    v.fato->release();
    return;
  }
  ++v.fato_in_separation;
  sim_.schedule_in(to_ticks(v.layout.fato_separation_s), [this, vertiport] {
    Vertiport& w = vertiports_[static_cast<std::size_t>(vertiport)];
    --w.fato_in_separation;
    w.fato->release();
  });
}

void DaySimulation::reach_fix(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  const double cap = inputs_.aircraft.battery_capacity_j;
  a.fix_s = now_s();
  const double used =
      a.leg.energy(FlightPhase::hover_climb) + en_route_energy_j(a.leg) + a.delay_energy_j;
  settle_soc(a, a.soc_liftoff - used / cap, "the flight to the approach fix");
  a.soc_fix = a.soc;
  const int passengers = static_cast<int>(a.on_board.size());
  a.hold_power_w =
      flights_.hold_power_w ? flights_.hold_power_w(a.destination, passengers, a.fix_s) : 0.0;
  if (!std::isfinite(a.hold_power_w) || a.hold_power_w < 0.0) {
    throw std::runtime_error("flight calculator returned hold power " + fmt_double(a.hold_power_w) +
                             " W");
  }
  if (records_) trace_flight_phases(a);
  set_activity(a, Activity::holding);
  a.waiting = Waiting::pad;
  vertiports_[static_cast<std::size_t>(a.destination)].pads->request(
      [this, id] { pad_assigned(id); });
}

void DaySimulation::pad_assigned(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  Vertiport& v = vertiports_[static_cast<std::size_t>(a.destination)];
  a.pad_at = a.destination;
  a.waiting = Waiting::fato;
  v.fato->request([this, id] { start_landing(id); }, v.fato_priority_arrival);
}

void DaySimulation::start_landing(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  Vertiport& v = vertiports_[static_cast<std::size_t>(a.destination)];
  const double now = now_s();
  const double hold = now - a.fix_s;
  a.waiting = Waiting::none;
  if (hold > 0.0) {
    ++holds_;
    ++v.holds;
    hold_s_ += hold;
    v.hold_s += hold;
    max_hold_s_ = std::max(max_hold_s_, hold);
    v.max_hold_s = std::max(v.max_hold_s, hold);
    a.hold_energy_j = a.hold_power_w * hold;
    settle_soc(a, a.soc - a.hold_energy_j / inputs_.aircraft.battery_capacity_j, "holding");
    if (records_) {
      const auto& pos =
          inputs_.network.vertiports[static_cast<std::size_t>(a.destination)].position;
      trace(a, "holding", a.fix_s, pos.lat_deg, pos.lon_deg,
            a.leg.phase_altitude_change_m[phase_index(FlightPhase::hover_descent)], a.soc_fix);
      event_row("hold", a.id, a.destination, -1,
                "hold_s=" + fmt_double(hold) + " power_kw=" + fmt_double(a.hold_power_w / 1e3));
    }
  }
  a.fato_at = a.destination;
  a.vertiport = a.destination;
  a.landing_s = now;
  v.count_movement(now);
  set_activity(a, Activity::landing);
  sim_.schedule_in(to_ticks(a.leg.duration(FlightPhase::hover_descent)),
                   [this, id] { touch_down(id); });
}

void DaySimulation::touch_down(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  Vertiport& v = vertiports_[static_cast<std::size_t>(a.destination)];
  const double cap = inputs_.aircraft.battery_capacity_j;
  const double now = now_s();
  settle_soc(a, a.soc - a.leg.energy(FlightPhase::hover_descent) / cap, "landing");
  const auto passengers = static_cast<std::uint64_t>(a.on_board.size());
  ++flights_completed_;
  passengers_flown_ += passengers;
  if (passengers == 0) ++empty_flights_;
  for (std::size_t k = 0; k < kPhases; ++k) phase_energy_j_[k] += a.leg.phase_energy_j[k];
  hold_energy_j_ += a.hold_energy_j;
  delay_energy_j_ += a.delay_energy_j;
  const double energy = a.leg.energy_j + a.hold_energy_j + a.delay_energy_j;
  flight_energy_j_ += energy;
  max_flight_energy_j_ = std::max(max_flight_energy_j_, energy);
  flight_time_s_ += now - a.liftoff_s;
  ++v.arrivals;
  v.passengers_arrived += passengers;
  for (int p : a.on_board) passengers_[static_cast<std::size_t>(p)].landed_s = now;
  const bool below = a.soc < inputs_.aircraft.reserve_soc - kSocTolerance;
  if (below) {
    ++reserve_violations_;
    spdlog::warn("t={:.0f}s aircraft {} landed at {} with SoC {:.4f}, below the reserve {:.4f}",
                 now, a.id, port_id(a.destination), a.soc, inputs_.aircraft.reserve_soc);
    if (records_) event_row("reserve_violation", a.id, a.destination, -1, fmt_double(a.soc));
  }
  if (records_) {
    event_row("landing", a.id, a.destination, a.origin, "flight=" + std::to_string(a.flight));
    flight_row(a);
  }
  a.fato_at = -1;
  block_fato(a.destination);
  set_activity(a, Activity::taxi_in);
  sim_.schedule_in(to_ticks(v.layout.taxi_in_s), [this, id] { reach_pad(id); });
}

void DaySimulation::reach_pad(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  if (a.on_board.empty()) {
    park(id);
    return;
  }
  set_activity(a, Activity::deboarding);
  sim_.schedule_in(to_ticks(inputs_.operations.deboarding_s),
                   [this, id] { finish_deboarding(id); });
}

void DaySimulation::finish_deboarding(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  for (int p : a.on_board) {
    PassengerAgent& passenger = passengers_[static_cast<std::size_t>(p)];
    passenger.status = PassengerStatus::delivered;
    passenger.delivered_s = now_s();
    if (records_) {
      const auto& r = passenger.request;
      const sdk::Value row[] = {static_cast<std::int64_t>(p),
                                port_id(r.origin),
                                port_id(r.destination),
                                r.arrival_time_s,
                                passenger.boarded_s,
                                passenger.departed_s,
                                passenger.landed_s,
                                passenger.delivered_s,
                                passenger.boarded_s - r.arrival_time_s,
                                passenger.departed_s - passenger.boarded_s,
                                passenger.landed_s - passenger.departed_s,
                                passenger.delivered_s - r.arrival_time_s,
                                static_cast<std::int64_t>(a.id),
                                passenger.flight};
      records_->row(kPassengers, row);
    }
  }
  a.on_board.clear();
  park(id);
}

void DaySimulation::enter_network(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  a.waiting = Waiting::pad;
  vertiports_[static_cast<std::size_t>(a.destination)].pads->request([this, id] {
    AircraftAgent& b = aircraft_[static_cast<std::size_t>(id)];
    b.waiting = Waiting::none;
    b.pad_at = b.vertiport = b.destination;
    park(id);
  });
}

void DaySimulation::park(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  a.destination = -1;
  set_activity(a, Activity::idle);
  notify({sdk::NetworkEventType::aircraft_idle, now_s(), id, a.vertiport});
}

void DaySimulation::start_charging(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  a.waiting = Waiting::none;
  a.charger_at = a.vertiport;
  a.charge_start_s = now_s();
  charge_wait_s_ += a.charge_start_s - a.charge_request_s;
  const double duration = charge_time_s(a.soc, a.charge_target);
  if (!std::isfinite(duration) || duration < 0.0) {
    throw plugin::PluginError("plugin '" + charger_name_ +
                              "' (plugins.charger) returned charging time " +
                              std::to_string(duration) + " s from SoC " + std::to_string(a.soc) +
                              " to " + std::to_string(a.charge_target));
  }
  set_activity(a, Activity::charging);
  sim_.schedule_in(to_ticks(duration), [this, id] { finish_charging(id); });
}

void DaySimulation::finish_charging(int id) {
  AircraftAgent& a = aircraft_[static_cast<std::size_t>(id)];
  const double from = a.soc;
  settle_soc(a, a.charge_target, "charging");
  charged_energy_j_ += (a.soc - from) * inputs_.aircraft.battery_capacity_j;
  ++charge_sessions_;
  vertiports_[static_cast<std::size_t>(a.vertiport)].chargers->release();
  a.charger_at = -1;
  if (records_) {
    const sdk::Value row[] = {static_cast<std::int64_t>(a.id),
                              port_id(a.vertiport),
                              a.charge_request_s,
                              a.charge_start_s,
                              now_s(),
                              a.charge_start_s - a.charge_request_s,
                              from,
                              a.soc,
                              (a.soc - from) * inputs_.aircraft.battery_capacity_j / 3.6e6};
    records_->row(kCharges, row);
  }
  set_activity(a, Activity::idle);
  notify({sdk::NetworkEventType::charge_finished, now_s(), id, a.vertiport});
}

// ------------------------------------------------------------------ records

void DaySimulation::event_row(const char* type, int aircraft, int vertiport, int other,
                              std::string detail) {
  const sdk::Value row[] = {
      now_s(),        std::string(type), static_cast<std::int64_t>(aircraft), port_id(vertiport),
      port_id(other), std::move(detail)};
  records_->row(kEvents, row);
}

void DaySimulation::trace(const AircraftAgent& a, const char* state, double time_s, double lat,
                          double lon, double altitude_m, double soc) {
  const bool airborne = a.activity == Activity::flying || a.activity == Activity::holding;
  const sdk::Value row[] = {time_s,
                            static_cast<std::int64_t>(a.id),
                            std::string(state),
                            port_id(airborne ? -1 : a.vertiport),
                            lat,
                            lon,
                            altitude_m,
                            soc};
  records_->row(kTrajectory, row);
}

void DaySimulation::trace_ground(const AircraftAgent& a) {
  const int at = a.vertiport >= 0 ? a.vertiport : a.destination;
  if (at < 0) return;
  const auto& pos = inputs_.network.vertiports[static_cast<std::size_t>(at)].position;
  const double altitude =
      a.activity == Activity::landing
          ? a.leg.phase_altitude_change_m[phase_index(FlightPhase::hover_descent)]
          : 0.0;
  trace(a, to_string(a.activity), now_s(), pos.lat_deg, pos.lon_deg, altitude, soc_now(a));
}

void DaySimulation::trace_flight_phases(const AircraftAgent& a) {
  // The start of each en-route phase, from the leg (positions along the great circle).
  const auto& o = inputs_.network.vertiports[static_cast<std::size_t>(a.origin)].position;
  const auto& d = inputs_.network.vertiports[static_cast<std::size_t>(a.destination)].position;
  const double cap = inputs_.aircraft.battery_capacity_j;
  const double route = a.leg.route_distance_m();
  const double en_route_s = a.fix_s - a.liftoff_s;
  double t = a.liftoff_s + a.leg.duration(FlightPhase::hover_climb);
  double s = a.leg.distance(FlightPhase::hover_climb);
  double alt = a.leg.phase_altitude_change_m[phase_index(FlightPhase::hover_climb)];
  double e = a.leg.energy(FlightPhase::hover_climb);
  for (FlightPhase p : kEnRoute) {
    const double f =
        route > 0.0 ? s / route : (en_route_s > 0.0 ? (t - a.liftoff_s) / en_route_s : 0.0);
    const sdk::GeoPoint at = geo::intermediate(o, d, std::clamp(f, 0.0, 1.0));
    trace(a, sdk::to_string(p), t, at.lat_deg, at.lon_deg, alt, a.soc_liftoff - e / cap);
    const bool cruise = p == FlightPhase::cruise;
    t += a.leg.duration(p) + (cruise ? a.airspace_delay_s : 0.0);
    s += a.leg.distance(p);
    const double dz = a.leg.phase_altitude_change_m[phase_index(p)];
    alt += (p == FlightPhase::climb_transition || p == FlightPhase::climb) ? dz : -dz;
    e += a.leg.energy(p) + (cruise ? a.delay_energy_j : 0.0);
  }
}

void DaySimulation::flight_row(const AircraftAgent& a) {
  const double now = now_s();
  const auto kwh = [](double j) { return j / 3.6e6; };
  const auto phase = [&](FlightPhase p) { return kwh(a.leg.energy(p)); };
  const sdk::Value row[] = {
      a.flight,
      static_cast<std::int64_t>(a.id),
      port_id(a.origin),
      port_id(a.destination),
      static_cast<std::int64_t>(a.on_board.size()),
      static_cast<std::int64_t>(a.repositioning ? 1 : 0),
      a.command_s,
      a.liftoff_s,
      a.fix_s,
      a.landing_s,
      now,
      now - a.liftoff_s,
      a.landing_s - a.fix_s,
      a.airspace_delay_s,
      kwh(a.leg.energy_j + a.hold_energy_j + a.delay_energy_j),
      phase(FlightPhase::hover_climb),
      phase(FlightPhase::climb_transition),
      phase(FlightPhase::climb),
      phase(FlightPhase::cruise),
      phase(FlightPhase::descent),
      phase(FlightPhase::descent_transition),
      phase(FlightPhase::hover_descent),
      kwh(a.hold_energy_j),
      kwh(a.delay_energy_j),
      a.soc_liftoff,
      a.soc,
      static_cast<std::int64_t>(a.soc < inputs_.aircraft.reserve_soc - kSocTolerance ? 1 : 0)};
  records_->row(kFlights, row);
}

// ------------------------------------------------------------------ run

// An error during the day names the simulation time it happened at, keeping its type (callers
// tell bad input from a failing plugin by it); a located configuration error stays as it is.
void DaySimulation::run_events() {
  auto when = [this] {
    const double t = now_s();
    char buf[96];
    std::snprintf(buf, sizeof buf,
                  "at simulation time %.3f s (%02d:%02d:%06.3f after the start): ", t,
                  static_cast<int>(t / 3600.0), static_cast<int>(std::fmod(t, 3600.0) / 60.0),
                  std::fmod(t, 60.0));
    return std::string(buf);
  };
  try {
    sim_.run_until(to_ticks(inputs_.horizon_s + inputs_.operations.drain_s));
  } catch (const sdk::ParamError&) {
    throw;
  } catch (const plugin::PluginError& e) {
    throw plugin::PluginError(when() + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(when() + e.what());
  } catch (const std::logic_error& e) {
    throw std::logic_error(when() + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(when() + e.what());
  }
}

DayResult DaySimulation::run() {
  if (ran_) throw std::logic_error("DaySimulation::run: a day runs once");
  ran_ = true;
  for (std::size_t p = 0; p < passengers_.size(); ++p) {
    const double t = passengers_[p].request.arrival_time_s;
    if (!(t >= 0.0 && t < inputs_.horizon_s)) continue;  // outside the period: never arrives
    const auto& r = passengers_[p].request;
    const int n = static_cast<int>(vertiports_.size());
    if (r.origin < 0 || r.origin >= n || r.destination < 0 || r.destination >= n ||
        r.origin == r.destination) {
      throw std::invalid_argument("DaySimulation: passenger " + std::to_string(p) +
                                  " has an unknown vertiport or origin == destination");
    }
    const int id = static_cast<int>(p);
    // The passenger arrives on the kernel's clock (ms): waits and records count from there.
    const kernel::Tick tick = to_ticks(t);
    passengers_[p].request.arrival_time_s = to_seconds(tick);
    sim_.schedule_at(tick, [this, id] { passenger_arrives(id); });
  }
  sim_.schedule_at(
      0,
      [this] {
        notify({sdk::NetworkEventType::start, 0.0});
      },
      -1);
  run_events();
  for (auto& a : aircraft_) {
    // Close the time accounts, and account for energy drawn but not yet settled (an aircraft
    // still flying or holding at the end).
    a.time_s[static_cast<std::size_t>(a.activity)] += now_s() - a.since_s;
    a.since_s = now_s();
    const double soc = soc_now(a);
    if (soc < min_soc_seen_) min_soc_seen_ = soc;
    if (soc < 0.0 && a.soc >= 0.0) {
      ++negative_soc_events_;
      spdlog::error("t={:.0f}s aircraft {} is still {} with SoC {:.4f}, below zero", now_s(), a.id,
                    to_string(a.activity), soc);
    }
  }

  DayResult result;
  result.events = sim_.executed();
  result.audit = audit();
  result.summary = summarize();
  // The policy's own figures (e.g. plan adherence) follow the simulation's.
  plugin::guarded_call(dispatch_name_, "plugins.dispatch", "metrics", [&] {
    for (sdk::Metric& m : dispatch_.metrics()) result.summary.metrics.push_back(std::move(m));
  });
  return result;
}

}  // namespace vertisim::network
