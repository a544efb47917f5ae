#pragma once
// The flight engine: flies one trip through the seven-phase profile along the great-circle route,
// segment by segment, under a wind model, and integrates the aircraft model's power over time.
//
// Per segment (the route's waypoint segments, split where phases change):
// - the wind is sampled at the segment's midpoint position and altitude, at the time the aircraft
//   enters the segment (time advances through the flight, so hourly wind changes mid-flight);
// - cruise: crab at |V_T| = V_C (solve_crab); ground speed and hence time follow from the wind;
//   if the soft check fails (or no heading holds the course) the leg is flown by the RTA rule at
//   the planned ground speed, V_T = V_GS − V_W, and counted in rta_fallbacks;
// - other phases: the profile fixes the horizontal ground velocity V_h along the course and the
//   vertical speed; V_T = V_GS − V_W horizontally and the true airspeed passed to the aircraft
//   model is |(V_T, V_v)| (3-D, so hover phases see sqrt(|V_W|² + V_v²)). Durations do not
//   depend on the wind; energy does;
// - air density: ISA at the segment's mid altitude (above mean sea level);
// - energy += P · Δt; SoC = initial − energy / capacity.
// Cruise altitude lies `profile.cruise_altitude_agl_m()` above the higher of the two vertiports;
// the climb (descent) absorbs the elevation difference on the lower side. A route too short for
// the full profile flies the truncated profile (flight_profile.hpp, ProfileSpec::fit): the
// cruise altitude is lowered until climb and descent fit, every phase keeping its vertical speed
// and slope; FlightPlan::truncated() and FlightResult::truncated say so, and
// cruise_altitude_m() / cruise_altitude_agl_m() give the altitude flown.
//
// Fast path: build a FlightPlan once per (route, profile, elevations) and call
// fly(plan, conditions, wind, aircraft, result) with a reused FlightResult: no heap allocation
// per flight unless a trajectory is asked for (and then only when its buffer must grow).

#include <array>
#include <cstdint>
#include <vector>

#include "flight/flight_profile.hpp"
#include "flight/route.hpp"
#include "flight/wind_triangle.hpp"
#include "vertisim/sdk/aircraft_model.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::flight {

// What changes from one flight to the next on the same plan.
struct FlightConditions {
  double departure_time_s = 0.0;  // seconds since the scenario start (ScenarioInfo::start_unix_s)
  int passengers = 4;             // 0..seats; mass = empty + passengers × passenger mass
  double initial_soc = 1.0;       // fraction of battery capacity at take-off
  bool want_trajectory = false;
};

struct FlightRequest {
  GeoPoint origin;
  GeoPoint destination;
  double origin_elevation_m = 0.0;  // ground (FATO) elevation above mean sea level
  double destination_elevation_m = 0.0;
  double departure_time_s = 0.0;
  int passengers = 4;
  double initial_soc = 1.0;
  bool want_trajectory = false;

  FlightConditions conditions() const {
    return FlightConditions{departure_time_s, passengers, initial_soc, want_trajectory};
  }
};

// One precomputed piece of the flight: geometry, altitude and (outside cruise) kinematics.
struct PlanSegment {
  FlightPhase phase = FlightPhase::cruise;
  double length_m = 0.0;            // horizontal ground distance
  double duration_s = 0.0;          // fixed by the profile; 0 for cruise (the wind decides)
  double ground_speed_mps = 0.0;    // horizontal ground speed fixed by the profile; 0 in cruise
  double vertical_speed_mps = 0.0;  // signed: + climbing
  Course course;                    // direction of travel over the ground
  GeoPoint mid;                     // wind sample point
  double mid_altitude_m = 0.0;      // MSL
  double density_kgpm3 = 0.0;       // ISA at mid_altitude_m
  GeoPoint end;                     // trajectory point at the segment's end
  double end_altitude_m = 0.0;      // MSL
};

class FlightPlan {
 public:
  // Flies the full profile on a route at least its non-cruise distance long, else the truncated
  // profile (ProfileSpec::fit). Throws std::invalid_argument if the profile is invalid or the
  // route is shorter than even the truncated profile (the message gives the route's length, the
  // shortest flyable route and the full profile's distance).
  FlightPlan(Route route, const ProfileSpec& profile, double origin_elevation_m = 0.0,
             double destination_elevation_m = 0.0);

  const Route& route() const { return route_; }
  const ProfileSpec& profile() const { return profile_; }
  const std::vector<PlanSegment>& segments() const { return segments_; }
  double origin_elevation_m() const { return origin_elevation_m_; }
  double destination_elevation_m() const { return destination_elevation_m_; }
  double cruise_altitude_m() const { return cruise_altitude_m_; }  // MSL, as flown
  // Cruise altitude flown above the higher vertiport (the profile's, less the truncation).
  double cruise_altitude_agl_m() const { return fit_.cruise_altitude_agl_m; }
  // True when the route is too short for the full profile and flies the truncated one.
  bool truncated() const { return fit_.truncated; }
  // How the profile fits this route: truncation, altitudes flown, full and shortest distances.
  const ProfileFit& fit() const { return fit_; }
  // Horizontal distance, fixed duration and altitude change of each phase (cruise: duration 0).
  double phase_distance_m(FlightPhase phase) const { return distance_[phase_index(phase)]; }
  double phase_duration_s(FlightPhase phase) const { return duration_[phase_index(phase)]; }
  double phase_altitude_change_m(FlightPhase phase) const { return climb_[phase_index(phase)]; }

 private:
  Route route_;
  ProfileSpec profile_;
  double origin_elevation_m_ = 0.0;
  double destination_elevation_m_ = 0.0;
  double cruise_altitude_m_ = 0.0;
  ProfileFit fit_;
  std::array<double, kPhaseCount> distance_{};
  std::array<double, kPhaseCount> duration_{};
  std::array<double, kPhaseCount> climb_{};
  std::vector<PlanSegment> segments_;
};

struct PhaseResult {
  FlightPhase phase = FlightPhase::cruise;
  double duration_s = 0.0;
  double distance_m = 0.0;             // horizontal ground distance
  double mean_tas_mps = 0.0;           // time-weighted mean true airspeed
  double mean_ground_speed_mps = 0.0;  // distance / duration (0 for hover phases)
  double mean_power_w = 0.0;           // energy / duration
  double energy_j = 0.0;
};

struct TrajectoryPoint {
  double time_s = 0.0;  // since the scenario start
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double altitude_m = 0.0;  // MSL
  double soc = 0.0;
};

struct FlightResult {
  double departure_time_s = 0.0;
  double duration_s = 0.0;
  double energy_j = 0.0;
  double distance_m = 0.0;  // great-circle route length
  double mass_kg = 0.0;
  double initial_soc = 0.0;
  double final_soc = 0.0;
  double soc_used = 0.0;       // energy / capacity
  bool below_reserve = false;  // final SoC below the aircraft's reserve
  bool truncated = false;      // flown on the truncated profile (route shorter than the full one)
  double cruise_altitude_m = 0.0;      // MSL, as flown (the plan's)
  double cruise_altitude_agl_m = 0.0;  // above the higher vertiport, as flown
  std::uint32_t cruise_segments = 0;
  std::uint32_t rta_fallbacks = 0;   // cruise segments flown by the RTA rule
  std::uint32_t check_failures = 0;  // wind-triangle invariant violations (should stay 0)
  std::array<PhaseResult, kPhaseCount> phases{};
  std::vector<TrajectoryPoint> trajectory;  // start point, then every segment end (if asked)

  double arrival_time_s() const { return departure_time_s + duration_s; }
  const PhaseResult& phase(FlightPhase p) const { return phases[phase_index(p)]; }
};

// V_C the profile cruises at: its own value, else the aircraft's. Throws if neither is positive.
double cruise_airspeed(const ProfileSpec& profile, const sdk::AircraftSpec& aircraft);

// Fast path. Throws std::invalid_argument for bad conditions (passengers outside 0..seats, SoC
// outside [0, 1]) and std::runtime_error if the aircraft model returns a negative or NaN power.
void fly(const FlightPlan& plan, const FlightConditions& conditions, const sdk::WindModel& wind,
         const sdk::AircraftModel& aircraft, FlightResult& result);
FlightResult fly(const FlightPlan& plan, const FlightConditions& conditions,
                 const sdk::WindModel& wind, const sdk::AircraftModel& aircraft);
// Convenience: builds the route (profile.waypoint_spacing_m) and plan, then flies.
FlightResult fly(const FlightRequest& request, const sdk::WindModel& wind,
                 const sdk::AircraftModel& aircraft, const ProfileSpec& profile);

}  // namespace vertisim::flight
