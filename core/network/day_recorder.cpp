#include "network/day_recorder.hpp"

#include <algorithm>

#include "geo/great_circle.hpp"

namespace vertisim::network {

using flight::FlightPhase;
using flight::phase_index;

namespace {

// En-route phases: everything between the hover climb and the hover descent.
constexpr std::array<FlightPhase, 5> kEnRoute = {FlightPhase::climb_transition, FlightPhase::climb,
                                                 FlightPhase::cruise, FlightPhase::descent,
                                                 FlightPhase::descent_transition};

}  // namespace

std::vector<sdk::TableSchema> DayRecorder::tables() {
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

void DayRecorder::event(const char* type, int aircraft, int vertiport, int other,
                        std::string detail) {
  const sdk::Value row[] = {day_.now_s(),
                            std::string(type),
                            static_cast<std::int64_t>(aircraft),
                            day_.port_id(vertiport),
                            day_.port_id(other),
                            std::move(detail)};
  sink_->row(kEvents, row);
}

void DayRecorder::trace(const AircraftAgent& a, const char* state, double time_s, double lat,
                        double lon, double altitude_m, double soc) {
  const bool airborne = a.activity == Activity::flying || a.activity == Activity::holding;
  const sdk::Value row[] = {time_s,
                            static_cast<std::int64_t>(a.id),
                            std::string(state),
                            day_.port_id(airborne ? -1 : a.vertiport),
                            lat,
                            lon,
                            altitude_m,
                            soc};
  sink_->row(kTrajectory, row);
}

void DayRecorder::ground(const AircraftAgent& a) {
  const int at = a.vertiport >= 0 ? a.vertiport : a.destination;
  if (at < 0) return;
  const auto& pos = day_.info(at).position;
  const double altitude =
      a.activity == Activity::landing
          ? a.leg.phase_altitude_change_m[phase_index(FlightPhase::hover_descent)]
          : 0.0;
  trace(a, to_string(a.activity), day_.now_s(), pos.lat_deg, pos.lon_deg, altitude,
        day_.soc_now(a));
}

void DayRecorder::record_passenger_arrived(int p) {
  const auto& r = day_.passengers[static_cast<std::size_t>(p)].request;
  event("passenger_arrived", -1, r.origin, r.destination, std::to_string(p));
}

void DayRecorder::record_fly(const AircraftAgent& a, int boarding) {
  event("fly", a.id, a.origin, a.destination,
        "passengers=" + std::to_string(boarding) + (a.repositioning ? " repositioning" : ""));
}

void DayRecorder::record_takeoff(const AircraftAgent& a) {
  event("takeoff", a.id, a.origin, a.destination,
        "flight=" + std::to_string(a.flight) +
            (a.airspace_delay_s > 0 ? " airspace_delay_s=" + fmt_double(a.airspace_delay_s)
                                    : std::string()));
}

void DayRecorder::record_hold(const AircraftAgent& a, double hold_s) {
  const auto& pos = day_.info(a.destination).position;
  trace(a, "holding", a.fix_s, pos.lat_deg, pos.lon_deg,
        a.leg.phase_altitude_change_m[phase_index(FlightPhase::hover_descent)], a.soc_fix);
  event("hold", a.id, a.destination, -1,
        "hold_s=" + fmt_double(hold_s) + " power_kw=" + fmt_double(a.hold_power_w / 1e3));
}

void DayRecorder::record_touchdown(const AircraftAgent& a, bool below_reserve) {
  if (below_reserve) event("reserve_violation", a.id, a.destination, -1, fmt_double(a.soc));
  event("landing", a.id, a.destination, a.origin, "flight=" + std::to_string(a.flight));
  const double now = day_.now_s();
  const auto kwh = [](double j) { return j / 3.6e6; };
  const auto phase = [&](FlightPhase p) { return kwh(a.leg.energy(p)); };
  const sdk::Value row[] = {
      a.flight,
      static_cast<std::int64_t>(a.id),
      day_.port_id(a.origin),
      day_.port_id(a.destination),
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
      static_cast<std::int64_t>(a.soc < day_.inputs.aircraft.reserve_soc - kSocTolerance ? 1 : 0)};
  sink_->row(kFlights, row);
}

void DayRecorder::record_delivered(const AircraftAgent& a, int p) {
  const PassengerAgent& passenger = day_.passengers[static_cast<std::size_t>(p)];
  const auto& r = passenger.request;
  const sdk::Value row[] = {static_cast<std::int64_t>(p),
                            day_.port_id(r.origin),
                            day_.port_id(r.destination),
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
  sink_->row(kPassengers, row);
}

void DayRecorder::record_charge_finished(const AircraftAgent& a, double from) {
  const double capacity = day_.inputs.aircraft.battery_capacity_j;
  const sdk::Value row[] = {static_cast<std::int64_t>(a.id),
                            day_.port_id(a.vertiport),
                            a.charge_request_s,
                            a.charge_start_s,
                            day_.now_s(),
                            a.charge_start_s - a.charge_request_s,
                            from,
                            a.soc,
                            (a.soc - from) * capacity / 3.6e6};
  sink_->row(kCharges, row);
}

void DayRecorder::record_flight_phases(const AircraftAgent& a) {
  // The start of each en-route phase, from the leg (positions along the great circle).
  const auto& o = day_.info(a.origin).position;
  const auto& d = day_.info(a.destination).position;
  const double cap = day_.inputs.aircraft.battery_capacity_j;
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

}  // namespace vertisim::network
