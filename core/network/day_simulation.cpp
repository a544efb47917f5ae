#include "network/day_simulation.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "kernel/time.hpp"
#include "plugin/catalog.hpp"

namespace vertisim::network {

using kernel::to_seconds;
using kernel::to_ticks;
using sdk::AircraftState;

struct DaySimulation::Aircraft {
  int id = 0;
  AircraftState state = AircraftState::idle;
  int vertiport = -1;
  int destination = -1;
  double soc = 1.0;
  std::vector<int> on_board;  // passenger ids
  // Flight in progress.
  sdk::FlightEstimate flight{};
  double departure_s = 0.0;
  double soc_at_departure = 0.0;
  int origin = -1;
  // Charge in progress.
  double charge_target = 1.0;
  double charge_start_s = 0.0;
  bool holds_charger = false;
  // Time spent per state, for utilisation.
  std::array<double, 8> state_time_s{};
  double state_since_s = 0.0;
};

struct DaySimulation::Passenger {
  sdk::PassengerRequest request;
  double boarded_s = NAN;
  double departed_s = NAN;
  double delivered_s = NAN;
  int aircraft = -1;
};

struct DaySimulation::Vertiport {
  std::unique_ptr<kernel::Resource> chargers;  // null when the vertiport has none
  std::uint64_t departures = 0;
  std::uint64_t arrivals = 0;
};

namespace {

constexpr int kDispatchPriority = 10;  // policy notifications run after same-time state changes

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = static_cast<std::size_t>(std::ceil(pos));
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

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
      records_(records) {
  const std::size_t n = inputs_.network.vertiports.size();
  vertiports_.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const auto& info = inputs_.network.vertiports[v];
    if (info.chargers > 0) {
      vertiports_[v].chargers =
          std::make_unique<kernel::Resource>(sim_, info.id + ".chargers", info.chargers);
    }
  }
  queues_.resize(n * n);
  int id = 0;
  for (std::size_t v = 0; v < n && v < inputs_.fleet.aircraft_per_vertiport.size(); ++v) {
    for (int k = 0; k < inputs_.fleet.aircraft_per_vertiport[v]; ++k) {
      Aircraft a;
      a.id = id++;
      a.vertiport = static_cast<int>(v);
      a.soc = inputs_.fleet.initial_soc;
      aircraft_.push_back(std::move(a));
    }
  }
  passengers_.reserve(inputs_.passengers.size());
  for (const auto& r : inputs_.passengers) passengers_.push_back(Passenger{r});
}

DaySimulation::~DaySimulation() {
  // Queued events may refer to this object: drop them before the members they use.
  sim_.clear();
}

std::vector<sdk::TableSchema> DaySimulation::tables() {
  return {
      {"flights",
       {"flight", "aircraft", "origin", "destination", "departure_s", "arrival_s", "duration_s",
        "passengers", "energy_kwh", "soc_departure", "soc_arrival", "repositioning"}},
      {"passengers",
       {"passenger", "origin", "destination", "arrival_s", "boarded_s", "departed_s", "delivered_s",
        "wait_s", "trip_s", "aircraft"}},
      {"charges",
       {"aircraft", "vertiport", "start_s", "end_s", "soc_from", "soc_to", "energy_kwh"}},
  };
}

// ------------------------------------------------------------------ view

double DaySimulation::now_s() const {
  return to_seconds(sim_.now());
}
int DaySimulation::aircraft_count() const {
  return static_cast<int>(aircraft_.size());
}

sdk::AircraftStatus DaySimulation::aircraft(int id) const {
  if (id < 0 || id >= aircraft_count()) return {};
  const Aircraft& a = aircraft_[static_cast<std::size_t>(id)];
  return sdk::AircraftStatus{a.id,          a.state, a.vertiport,
                             a.destination, a.soc,   static_cast<int>(a.on_board.size())};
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

sdk::FlightEstimate DaySimulation::estimate_flight(int origin, int destination, int passengers,
                                                   double departure_s) const {
  return flights_(origin, destination, passengers, departure_s);
}

int DaySimulation::free_chargers(int vertiport) const {
  if (vertiport < 0 || vertiport >= static_cast<int>(vertiports_.size())) return 0;
  const auto& c = vertiports_[static_cast<std::size_t>(vertiport)].chargers;
  return c ? c->capacity() - c->in_use() : 0;
}

double DaySimulation::charge_time_s(double soc_from, double soc_to) const {
  return plugin::guarded_call(charger_name_, "plugins.charger", "time_to_charge_s", [&] {
    return charger_.time_to_charge_s(soc_from, soc_to, inputs_.aircraft.battery_capacity_j);
  });
}

// ------------------------------------------------------------------ commands

sdk::CommandResult DaySimulation::reject(std::string reason) {
  ++rejected_commands_;
  spdlog::debug("t={:.0f}s command rejected: {}", now_s(), reason);
  return sdk::CommandResult{false, std::move(reason)};
}

sdk::CommandResult DaySimulation::fly(const sdk::FlyCommand& c) {
  if (c.aircraft < 0 || c.aircraft >= aircraft_count()) {
    return reject("fly: unknown aircraft " + std::to_string(c.aircraft));
  }
  Aircraft& a = aircraft_[static_cast<std::size_t>(c.aircraft)];
  const int n = static_cast<int>(vertiports_.size());
  if (c.destination < 0 || c.destination >= n) {
    return reject("fly: unknown destination vertiport " + std::to_string(c.destination));
  }
  if (a.state != AircraftState::idle) {
    return reject("fly: aircraft " + std::to_string(a.id) + " is " + sdk::to_string(a.state) +
                  ", not idle");
  }
  if (c.destination == a.vertiport)
    return reject("fly: aircraft " + std::to_string(a.id) + " is already there");
  if (c.max_passengers < 0 || c.max_passengers > inputs_.aircraft.seats) {
    return reject("fly: max_passengers " + std::to_string(c.max_passengers) + " outside 0.." +
                  std::to_string(inputs_.aircraft.seats));
  }
  auto& waiting = queue(a.vertiport, c.destination);
  const int boarding = std::min<int>(c.max_passengers, static_cast<int>(waiting.size()));
  const double departure = now_s() + (boarding > 0 ? inputs_.operations.boarding_s : 0.0);
  const sdk::FlightEstimate estimate =
      estimate_flight(a.vertiport, c.destination, boarding, departure);
  if (a.soc - estimate.soc_used < inputs_.aircraft.reserve_soc - 1e-12) {
    return reject("fly: aircraft " + std::to_string(a.id) + " has SoC " + std::to_string(a.soc) +
                  " but the flight uses " + std::to_string(estimate.soc_used) +
                  " and the reserve is " + std::to_string(inputs_.aircraft.reserve_soc));
  }

  for (int k = 0; k < boarding; ++k) {
    const int p = waiting.front();
    waiting.pop_front();
    passengers_[static_cast<std::size_t>(p)].boarded_s = now_s();
    passengers_[static_cast<std::size_t>(p)].aircraft = a.id;
    a.on_board.push_back(p);
  }
  passengers_in_flight_ += boarding;
  a.destination = c.destination;
  a.origin = a.vertiport;
  a.flight = estimate;
  const int id = a.id;
  if (boarding > 0) {
    set_state(a, AircraftState::boarding);
    sim_.schedule_in(to_ticks(inputs_.operations.boarding_s), [this, id] { depart(id); });
  } else {
    depart(id);
  }
  return sdk::CommandResult{true, {}};
}

sdk::CommandResult DaySimulation::charge(const sdk::ChargeCommand& c) {
  if (c.aircraft < 0 || c.aircraft >= aircraft_count()) {
    return reject("charge: unknown aircraft " + std::to_string(c.aircraft));
  }
  Aircraft& a = aircraft_[static_cast<std::size_t>(c.aircraft)];
  if (a.state != AircraftState::idle) {
    return reject("charge: aircraft " + std::to_string(a.id) + " is " + sdk::to_string(a.state) +
                  ", not idle");
  }
  if (!(c.target_soc > a.soc) || c.target_soc > 1.0) {
    return reject("charge: target SoC " + std::to_string(c.target_soc) + " must lie in (" +
                  std::to_string(a.soc) + ", 1]");
  }
  auto& chargers = vertiports_[static_cast<std::size_t>(a.vertiport)].chargers;
  if (!chargers) {
    return reject("charge: vertiport " +
                  inputs_.network.vertiports[static_cast<std::size_t>(a.vertiport)].id +
                  " has no charger");
  }
  a.charge_target = c.target_soc;
  set_state(a, AircraftState::charging);
  const int id = a.id;
  chargers->request([this, id] { start_charging(id); });
  return sdk::CommandResult{true, {}};
}

void DaySimulation::wake_at(double time_s) {
  const kernel::Tick t = std::max(sim_.now(), to_ticks(time_s));
  sim_.schedule_at(
      t,
      [this] {
        notify({sdk::NetworkEventType::wakeup, now_s()});
      },
      kDispatchPriority);
}

// ------------------------------------------------------------------ processes

void DaySimulation::notify(const sdk::NetworkEvent& event) {
  plugin::guarded_call(dispatch_name_, "plugins.dispatch", "on_event",
                       [&] { dispatch_.on_event(event, *this, *this); });
}

void DaySimulation::set_state(Aircraft& a, AircraftState state) {
  const double now = now_s();
  a.state_time_s[static_cast<std::size_t>(a.state)] += now - a.state_since_s;
  a.state_since_s = now;
  a.state = state;
}

void DaySimulation::passenger_arrives(int p) {
  const auto& r = passengers_[static_cast<std::size_t>(p)].request;
  queue(r.origin, r.destination).push_back(p);
  notify({sdk::NetworkEventType::passenger_arrived, now_s(), -1, r.origin, r.destination});
}

void DaySimulation::depart(int id) {
  Aircraft& a = aircraft_[static_cast<std::size_t>(id)];
  // The energy is the one estimated at the command for this departure time and load.
  a.departure_s = now_s();
  a.soc_at_departure = a.soc;
  ++vertiports_[static_cast<std::size_t>(a.vertiport)].departures;
  a.vertiport = -1;
  set_state(a, AircraftState::flying);
  for (int p : a.on_board) passengers_[static_cast<std::size_t>(p)].departed_s = a.departure_s;
  sim_.schedule_in(to_ticks(a.flight.duration_s), [this, id] { land(id); });
}

void DaySimulation::land(int id) {
  Aircraft& a = aircraft_[static_cast<std::size_t>(id)];
  a.soc -= a.flight.soc_used;
  min_soc_seen_ = std::min(min_soc_seen_, a.soc);
  if (a.soc < inputs_.aircraft.reserve_soc - 1e-9) {
    ++reserve_violations_;
    spdlog::warn("t={:.0f}s aircraft {} landed with SoC {:.4f}, below the reserve {:.4f}", now_s(),
                 a.id, a.soc, inputs_.aircraft.reserve_soc);
  }
  a.vertiport = a.destination;
  a.destination = -1;
  ++vertiports_[static_cast<std::size_t>(a.vertiport)].arrivals;
  ++flights_flown_;
  if (a.on_board.empty()) ++repositioning_flights_;
  flight_energy_j_ += a.flight.energy_j;
  if (records_) {
    const sdk::Value row[] = {static_cast<std::int64_t>(flights_flown_),
                              static_cast<std::int64_t>(a.id),
                              inputs_.network.vertiports[static_cast<std::size_t>(a.origin)].id,
                              inputs_.network.vertiports[static_cast<std::size_t>(a.vertiport)].id,
                              a.departure_s,
                              now_s(),
                              now_s() - a.departure_s,
                              static_cast<std::int64_t>(a.on_board.size()),
                              a.flight.energy_j / 3.6e6,
                              a.soc_at_departure,
                              a.soc,
                              static_cast<std::int64_t>(a.on_board.empty() ? 1 : 0)};
    records_->row(kFlights, row);
  }
  if (a.on_board.empty()) {
    finish_deboarding(id);
    return;
  }
  set_state(a, AircraftState::deboarding);
  sim_.schedule_in(to_ticks(inputs_.operations.deboarding_s),
                   [this, id] { finish_deboarding(id); });
}

void DaySimulation::finish_deboarding(int id) {
  Aircraft& a = aircraft_[static_cast<std::size_t>(id)];
  for (int p : a.on_board) {
    Passenger& passenger = passengers_[static_cast<std::size_t>(p)];
    passenger.delivered_s = now_s();
    if (records_) {
      const auto& r = passenger.request;
      const sdk::Value row[] = {
          static_cast<std::int64_t>(p),
          inputs_.network.vertiports[static_cast<std::size_t>(r.origin)].id,
          inputs_.network.vertiports[static_cast<std::size_t>(r.destination)].id,
          r.arrival_time_s,
          passenger.boarded_s,
          passenger.departed_s,
          passenger.delivered_s,
          passenger.boarded_s - r.arrival_time_s,
          passenger.delivered_s - r.arrival_time_s,
          static_cast<std::int64_t>(a.id)};
      records_->row(kPassengers, row);
    }
  }
  passengers_in_flight_ -= static_cast<int>(a.on_board.size());
  a.on_board.clear();
  set_state(a, AircraftState::idle);
  notify({sdk::NetworkEventType::aircraft_idle, now_s(), id, a.vertiport});
}

void DaySimulation::start_charging(int id) {
  Aircraft& a = aircraft_[static_cast<std::size_t>(id)];
  a.holds_charger = true;
  a.charge_start_s = now_s();
  const double duration = charge_time_s(a.soc, a.charge_target);
  if (!std::isfinite(duration) || duration < 0.0) {
    throw plugin::PluginError("plugin '" + charger_name_ +
                              "' (plugins.charger) returned charging time " +
                              std::to_string(duration) + " s from SoC " + std::to_string(a.soc) +
                              " to " + std::to_string(a.charge_target));
  }
  sim_.schedule_in(to_ticks(duration), [this, id] { finish_charging(id); });
}

void DaySimulation::finish_charging(int id) {
  Aircraft& a = aircraft_[static_cast<std::size_t>(id)];
  const double from = a.soc;
  a.soc = a.charge_target;
  charged_energy_j_ += (a.soc - from) * inputs_.aircraft.battery_capacity_j;
  ++charge_sessions_;
  vertiports_[static_cast<std::size_t>(a.vertiport)].chargers->release();
  a.holds_charger = false;
  if (records_) {
    const sdk::Value row[] = {static_cast<std::int64_t>(a.id),
                              inputs_.network.vertiports[static_cast<std::size_t>(a.vertiport)].id,
                              a.charge_start_s,
                              now_s(),
                              from,
                              a.soc,
                              (a.soc - from) * inputs_.aircraft.battery_capacity_j / 3.6e6};
    records_->row(kCharges, row);
  }
  set_state(a, AircraftState::idle);
  notify({sdk::NetworkEventType::charge_finished, now_s(), id, a.vertiport});
}

// ------------------------------------------------------------------ run

DayResult DaySimulation::run() {
  for (std::size_t p = 0; p < passengers_.size(); ++p) {
    const double t = passengers_[p].request.arrival_time_s;
    if (t < 0.0 || t >= inputs_.horizon_s) continue;  // outside the period: never arrives
    const int id = static_cast<int>(p);
    sim_.schedule_at(to_ticks(t), [this, id] { passenger_arrives(id); });
  }
  sim_.schedule_at(
      0,
      [this] {
        notify({sdk::NetworkEventType::start, 0.0});
      },
      -1);
  sim_.run_until(to_ticks(inputs_.horizon_s + inputs_.operations.drain_s));
  for (auto& a : aircraft_) set_state(a, a.state);  // close the state-time accounts

  DayResult result;
  result.events = sim_.executed();
  result.audit = audit();
  result.summary = summarize();
  return result;
}

AuditResult DaySimulation::audit() const {
  AuditResult r;
  auto fail = [&](std::string what) {
    r.passed = false;
    r.failures.push_back(std::move(what));
  };
  // Aircraft: each is at exactly one vertiport or in the air.
  std::size_t placed = 0;
  for (const auto& a : aircraft_) {
    if (a.vertiport >= 0 || a.state == AircraftState::flying) ++placed;
    if (a.soc < 0.0)
      fail("aircraft " + std::to_string(a.id) + " has negative SoC " + std::to_string(a.soc));
  }
  const std::size_t fleet = static_cast<std::size_t>(std::accumulate(
      inputs_.fleet.aircraft_per_vertiport.begin(), inputs_.fleet.aircraft_per_vertiport.end(), 0));
  if (placed != aircraft_.size() || aircraft_.size() != fleet) {
    fail("aircraft not conserved: fleet " + std::to_string(fleet) + ", accounted for " +
         std::to_string(placed));
  }
  // Passengers: arrived = delivered + waiting + on board.
  std::size_t arrived = 0, delivered = 0, waiting = 0;
  for (const auto& p : passengers_) {
    if (p.request.arrival_time_s >= 0.0 && p.request.arrival_time_s < inputs_.horizon_s) ++arrived;
    if (!std::isnan(p.delivered_s)) ++delivered;
  }
  for (const auto& q : queues_) waiting += q.size();
  std::size_t on_board = 0;
  for (const auto& a : aircraft_) on_board += a.on_board.size();
  if (arrived != delivered + waiting + on_board) {
    fail("passengers not conserved: arrived " + std::to_string(arrived) + " != delivered " +
         std::to_string(delivered) + " + waiting " + std::to_string(waiting) + " + on board " +
         std::to_string(on_board));
  }
  // Chargers: every unit held belongs to an aircraft that is charging.
  for (std::size_t v = 0; v < vertiports_.size(); ++v) {
    if (!vertiports_[v].chargers) continue;
    int holding = 0;
    for (const auto& a : aircraft_) {
      if (a.holds_charger && a.vertiport == static_cast<int>(v)) ++holding;
    }
    if (vertiports_[v].chargers->in_use() != holding) {
      fail("chargers at " + inputs_.network.vertiports[v].id + ": " +
           std::to_string(vertiports_[v].chargers->in_use()) + " in use but " +
           std::to_string(holding) + " aircraft charging");
    }
  }
  return r;
}

sdk::RunSummary DaySimulation::summarize() const {
  sdk::RunSummary s;
  auto metric = [&](std::string name, double value, std::string unit) {
    s.metrics.push_back({std::move(name), value, std::move(unit)});
  };
  std::vector<double> waits, trips;
  std::size_t arrived = 0, waiting_at_end = 0;
  for (const auto& p : passengers_) {
    if (p.request.arrival_time_s < 0.0 || p.request.arrival_time_s >= inputs_.horizon_s) continue;
    ++arrived;
    if (!std::isnan(p.delivered_s)) {
      waits.push_back(p.boarded_s - p.request.arrival_time_s);
      trips.push_back(p.delivered_s - p.request.arrival_time_s);
    }
  }
  for (const auto& q : queues_) waiting_at_end += q.size();
  const double end_s = now_s();
  metric("passengers.arrived", static_cast<double>(arrived), "1");
  metric("passengers.delivered", static_cast<double>(waits.size()), "1");
  metric("passengers.unserved",
         static_cast<double>(waiting_at_end + static_cast<std::size_t>(passengers_in_flight_)),
         "1");
  metric("passengers.wait_s.mean", mean(waits), "s");
  metric("passengers.wait_s.p50", percentile(waits, 0.5), "s");
  metric("passengers.wait_s.p95", percentile(waits, 0.95), "s");
  metric("passengers.wait_s.max",
         waits.empty() ? 0.0 : *std::max_element(waits.begin(), waits.end()), "s");
  metric("passengers.trip_s.mean", mean(trips), "s");
  metric("fleet.size", static_cast<double>(aircraft_.size()), "1");
  metric("flights.flown", static_cast<double>(flights_flown_), "1");
  metric("flights.repositioning", static_cast<double>(repositioning_flights_), "1");
  metric("flights.load_factor",
         flights_flown_ == 0 ? 0.0
                             : static_cast<double>(waits.size()) /
                                   (static_cast<double>(flights_flown_) * inputs_.aircraft.seats),
         "1");
  metric("energy.flight_kwh", flight_energy_j_ / 3.6e6, "kWh");
  metric("energy.charged_kwh", charged_energy_j_ / 3.6e6, "kWh");
  metric("charging.sessions", static_cast<double>(charge_sessions_), "1");
  metric("aircraft.min_soc", min_soc_seen_, "1");
  metric("aircraft.reserve_violations", static_cast<double>(reserve_violations_), "1");
  metric("dispatch.rejected_commands", static_cast<double>(rejected_commands_), "1");
  // Fleet-wide time shares per state.
  std::array<double, 8> total{};
  for (const auto& a : aircraft_) {
    for (std::size_t k = 0; k < total.size(); ++k) total[k] += a.state_time_s[k];
  }
  const double fleet_time = end_s * static_cast<double>(aircraft_.size());
  for (std::size_t k = 0; k < total.size(); ++k) {
    metric(std::string("aircraft.share.") + sdk::to_string(static_cast<AircraftState>(k)),
           fleet_time > 0 ? total[k] / fleet_time : 0.0, "1");
  }
  for (std::size_t v = 0; v < vertiports_.size(); ++v) {
    const auto& id = inputs_.network.vertiports[v].id;
    metric("vertiport." + id + ".departures", static_cast<double>(vertiports_[v].departures), "1");
    metric("vertiport." + id + ".arrivals", static_cast<double>(vertiports_[v].arrivals), "1");
    if (vertiports_[v].chargers) {
      metric("vertiport." + id + ".charger_utilization",
             vertiports_[v].chargers->utilization(sim_.now()), "1");
    }
  }
  metric("simulation.events", static_cast<double>(sim_.executed()), "1");
  return s;
}

}  // namespace vertisim::network
