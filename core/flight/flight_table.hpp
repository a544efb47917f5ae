#pragma once
// En-masse flight tables: duration and energy of every (route, direction, departure time), as the
// study pipeline needs them (paper §V: one flight per route, direction and hour of the wind
// period), computed in parallel with a deterministic row order, plus CSV/JSON writers.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "flight/flight_engine.hpp"

namespace vertisim::flight {

struct TableEndpoint {
  std::string name;
  GeoPoint position;
  double elevation_m = 0.0;
};

struct TableRoute {
  TableEndpoint origin;
  TableEndpoint destination;
};

struct FlightTableSpec {
  std::vector<TableRoute> routes;
  bool both_directions = true;            // also fly destination → origin
  std::vector<double> departure_times_s;  // since the scenario start; see hourly_departures()
  int passengers = 4;
  double initial_soc = 1.0;
  unsigned threads = 1;  // worker threads; 0 = std::thread::hardware_concurrency()
};

// One direction of a route, in table order.
struct FlightTableRoute {
  std::string origin;
  std::string destination;
  double distance_m = 0.0;
};

struct FlightTableRow {
  std::uint32_t route = 0;  // index into FlightTable::routes
  double departure_time_s = 0.0;
  double duration_s = 0.0;
  double energy_j = 0.0;
  double soc_used = 0.0;
  std::uint32_t rta_fallbacks = 0;
  std::uint32_t check_failures = 0;
};

struct FlightTable {
  // Route directions: routes[0] forward, routes[1] its reverse (if both_directions), ...
  std::vector<FlightTableRoute> routes;
  // Route-direction major, then departure time in the order given: row
  // (d · departures + k) is direction d at departure_times_s[k], whatever the thread count.
  std::vector<FlightTableRow> rows;

  const FlightTableRoute& route_of(const FlightTableRow& row) const { return routes[row.route]; }
};

// (done, total) flights; called on the calling thread only, at least once at the end with
// done == total.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

// Flies every flight of `spec`. The wind and aircraft models are shared by the workers (their
// queries are const and thread-safe by contract). The first exception of any worker stops the
// others and is rethrown here.
FlightTable compute_flight_table(const FlightTableSpec& spec, const sdk::WindModel& wind,
                                 const sdk::AircraftModel& aircraft, const ProfileSpec& profile,
                                 const ProgressFn& progress = {});

// start, start + step, ... while < end (e.g. every hour over a wind period).
std::vector<double> hourly_departures(double start_s, double end_s, double step_s = 3600.0);

// origin,destination,distance_m,departure_time_s,duration_s,energy_j,soc_used,rta_fallbacks
// Numbers in the shortest form that reads back bit-identically.
void write_flight_table_csv(const FlightTable& table, std::ostream& out);
// phase,duration_s,distance_m,mean_tas_mps,mean_ground_speed_mps,mean_power_w,energy_j
// and a final "total" row.
void write_phase_table_csv(const FlightResult& result, std::ostream& out);
// {"departure_time_s":…, "duration_s":…, "energy_j":…, "initial_soc":…, "final_soc":…, …,
//  "phases":[{"phase":"hover_climb", …}, …], "trajectory":[{…}, …]}  (trajectory if recorded)
void write_phase_table_json(const FlightResult& result, std::ostream& out);
// time_s,lat_deg,lon_deg,altitude_m,soc
void write_trajectory_csv(const FlightResult& result, std::ostream& out);

}  // namespace vertisim::flight
