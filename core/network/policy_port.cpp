#include "network/policy_port.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vertisim::network {

using kernel::to_seconds;
using kernel::to_ticks;

namespace {
constexpr int kDispatchPriority = 10;  // policy wakeups run after same-time state changes
static_assert(sdk::kTickS == 1.0 / kernel::kTicksPerSecond, "the SDK states the kernel's tick");
}  // namespace

// ------------------------------------------------------------------ view

sdk::AircraftStatus PolicyPort::aircraft(int id) const {
  if (id < 0 || id >= aircraft_count()) return {};
  const AircraftAgent& a = day_.aircraft[static_cast<std::size_t>(id)];
  const bool airborne = a.activity == Activity::flying || a.activity == Activity::holding;
  return sdk::AircraftStatus{
      a.id,          sdk_state(a.activity), airborne ? -1 : a.vertiport,
      a.destination, day_.soc_now(a),       static_cast<int>(a.on_board.size())};
}

int PolicyPort::waiting_passengers(int origin, int destination) const {
  const int n = day_.vertiport_count();
  if (origin < 0 || origin >= n || destination < 0 || destination >= n) return 0;
  return static_cast<int>(day_.queue(origin, destination).size());
}

double PolicyPort::longest_waiting_since_s(int origin, int destination) const {
  if (waiting_passengers(origin, destination) == 0) return std::numeric_limits<double>::quiet_NaN();
  return day_.passengers[static_cast<std::size_t>(day_.queue(origin, destination).front())]
      .request.arrival_time_s;
}

sdk::FlightEstimate PolicyPort::estimate_flight(int origin, int destination, int passengers,
                                                double departure_s) const {
  const int n = day_.vertiport_count();
  if (origin < 0 || origin >= n || destination < 0 || destination >= n || origin == destination ||
      passengers < 0 || passengers > day_.inputs.aircraft.seats) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
            std::numeric_limits<double>::quiet_NaN()};
  }
  sdk::FlightEstimate e =
      day_.flight_leg(origin, destination, passengers, departure_s, departure_s).estimate();
  e.duration_s += day_.vertiports[static_cast<std::size_t>(origin)].layout.taxi_out_s +
                  day_.vertiports[static_cast<std::size_t>(destination)].layout.taxi_in_s;
  return e;
}

int PolicyPort::free_chargers(int vertiport) const {
  if (vertiport < 0 || vertiport >= day_.vertiport_count()) return 0;
  return day_.vertiports[static_cast<std::size_t>(vertiport)].free_chargers();
}

// ------------------------------------------------------------------ commands

sdk::CommandResult PolicyPort::reject(int aircraft, std::string reason) {
  ++day_.counters.rejected_commands;
  spdlog::debug("t={:.0f}s command rejected: {}", now_s(), reason);
  recorder_.rejected(aircraft, reason);
  return sdk::CommandResult{false, std::move(reason)};
}

sdk::CommandResult PolicyPort::fly(const sdk::FlyCommand& c) {
  ++day_.counters.commands_fly;
  if (c.aircraft < 0 || c.aircraft >= aircraft_count()) {
    return reject(-1, "fly: unknown aircraft " + std::to_string(c.aircraft));
  }
  AircraftAgent& a = day_.agent(c.aircraft);
  const std::string who = "fly: aircraft " + std::to_string(a.id);
  const int n = day_.vertiport_count();
  if (c.destination < 0 || c.destination >= n) {
    return reject(a.id, "fly: unknown destination vertiport " + std::to_string(c.destination));
  }
  if (a.activity != Activity::idle) {
    return reject(a.id, who + " is " + sdk::to_string(sdk_state(a.activity)) + " (" +
                            to_string(a.activity) + "), not idle");
  }
  if (c.destination == a.vertiport) return reject(a.id, who + " is already there");
  if (c.max_passengers < 0 || c.max_passengers > day_.inputs.aircraft.seats) {
    return reject(a.id, "fly: max_passengers " + std::to_string(c.max_passengers) + " outside 0.." +
                            std::to_string(day_.inputs.aircraft.seats));
  }
  if (!day_.port(c.destination).pads) {
    return reject(a.id, "fly: vertiport " + day_.port_id(c.destination) + " has no parking pad");
  }
  auto& waiting = day_.queue(a.vertiport, c.destination);
  const int boarding = std::min<int>(c.max_passengers, static_cast<int>(waiting.size()));
  const FlightLeg estimate =
      day_.flight_leg(a.vertiport, c.destination, boarding, now_s(), now_s());
  if (!(a.soc - estimate.soc_used >= day_.inputs.aircraft.reserve_soc - 1e-12)) {
    return reject(a.id, who + " has SoC " + fmt_double(a.soc) + " but the flight uses " +
                            fmt_double(estimate.soc_used) + " and the reserve is " +
                            fmt_double(day_.inputs.aircraft.reserve_soc));
  }

  // The hold to expect at the destination: its FATO sequencing behind the aircraft holding
  // there now (each a landing plus the separation), at the hold power there.
  int holding = 0;
  for (const AircraftAgent& b : day_.aircraft)
    holding += b.activity == Activity::holding && b.destination == c.destination ? 1 : 0;
  if (holding > 0) {
    const double hold_s = holding * (estimate.duration(flight::FlightPhase::hover_descent) +
                                     day_.port(c.destination).layout.fato_separation_s);
    const double arrival_s = now_s() + estimate.duration_s;
    const double hold_soc = hold_s * day_.hold_power_w(c.destination, boarding, arrival_s) /
                            day_.inputs.aircraft.battery_capacity_j;
    if (!(a.soc - estimate.soc_used - hold_soc >= day_.inputs.aircraft.reserve_soc - 1e-12)) {
      ++day_.counters.expected_hold_refusals;
      return reject(a.id, who + " has SoC " + fmt_double(a.soc) + ", the flight uses " +
                              fmt_double(estimate.soc_used) + " and the expected hold at " +
                              day_.port_id(c.destination) + " (" + fmt_double(hold_s) + " s, " +
                              std::to_string(holding) + " holding) " + fmt_double(hold_soc) +
                              ": it would land below the reserve " +
                              fmt_double(day_.inputs.aircraft.reserve_soc));
    }
  }

  // The longest-waiting passengers for that destination board.
  for (int k = 0; k < boarding; ++k) {
    const int p = waiting.front();
    waiting.pop_front();
    PassengerAgent& passenger = day_.passengers[static_cast<std::size_t>(p)];
    passenger.status = PassengerStatus::on_board;
    passenger.boarded_s = now_s();
    passenger.aircraft = a.id;
    a.on_board.push_back(p);
  }
  a.origin = a.vertiport;
  a.destination = c.destination;
  a.repositioning = c.max_passengers == 0;
  a.command_s = now_s();
  if (a.repositioning) ++day_.counters.repositioning_flights;
  recorder_.fly(a, boarding);
  operations_.start_flight(a.id);
  return sdk::CommandResult{true, {}};
}

sdk::CommandResult PolicyPort::charge(const sdk::ChargeCommand& c) {
  ++day_.counters.commands_charge;
  if (c.aircraft < 0 || c.aircraft >= aircraft_count()) {
    return reject(-1, "charge: unknown aircraft " + std::to_string(c.aircraft));
  }
  AircraftAgent& a = day_.agent(c.aircraft);
  if (a.activity != Activity::idle) {
    return reject(a.id, "charge: aircraft " + std::to_string(a.id) + " is " +
                            sdk::to_string(sdk_state(a.activity)) + " (" + to_string(a.activity) +
                            "), not idle");
  }
  if (!(c.target_soc > a.soc) || c.target_soc > 1.0) {
    return reject(a.id, "charge: target SoC " + fmt_double(c.target_soc) + " must lie in (" +
                            fmt_double(a.soc) + ", 1]");
  }
  if (!day_.port(a.vertiport).chargers) {
    return reject(a.id, "charge: vertiport " + day_.port_id(a.vertiport) + " has no charger");
  }
  a.charge_target = c.target_soc;
  a.charge_request_s = now_s();
  recorder_.charge(a);
  operations_.start_charge(a.id);
  return sdk::CommandResult{true, {}};
}

sdk::WakeupResult PolicyPort::wake_at(double time_s) {
  if (!std::isfinite(time_s)) {
    sdk::CommandResult r = reject(-1, "wake_at: time " + fmt_double(time_s) + " is not finite");
    return sdk::WakeupResult{false, std::numeric_limits<double>::quiet_NaN(), std::move(r.reason)};
  }
  kernel::Simulator& sim = day_.sim;
  // A wakeup never asks for its own tick again (that would keep the clock from advancing): from
  // inside one, a time at or before now runs at the next tick. From any other event it runs in
  // this tick, after this tick's state changes (kDispatchPriority).
  const kernel::Tick earliest = in_wakeup_ ? sim.now() + 1 : sim.now();
  const kernel::Tick end = to_ticks(day_.inputs.horizon_s + day_.inputs.operations.drain_s);
  if (time_s > to_seconds(end) + 1.0) {
    // After the end of the run: it never comes (and may not fit a Tick).
    const double rounded = std::round(time_s * kernel::kTicksPerSecond) / kernel::kTicksPerSecond;
    return sdk::WakeupResult{true, std::isfinite(rounded) ? rounded : time_s, {}};
  }
  const kernel::Tick t = time_s <= now_s() ? earliest : std::max(earliest, to_ticks(time_s));
  if (t > end) return sdk::WakeupResult{true, to_seconds(t), {}};
  if (pending_wakeups_.insert(t).second) {  // one wakeup per distinct tick
    sim.schedule_at(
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

}  // namespace vertisim::network
