#pragma once
// The seven-phase flight profile (paper §V-D, docs/flight-model.md).
//
// Every phase but cruise is defined by its vertical speed V_v, its slope (vertical / horizontal
// path ratio, e.g. 6.1 %) and its altitude change D_v; duration and horizontal distance are
// derived: t = D_v / V_v, D_h = D_v / slope, and the horizontal ground speed is
// V_h = D_h / (D_v / V_v) = V_v / slope. Hover phases are vertical (slope = +∞, D_h = 0).
// The paper's phase durations do not close the altitude budget (climb ends at 1450 ft AGL, while
// 120 s at 620 ft/min descends 1240 ft), so the descent's altitude change is whatever closes it:
//   hover climb + climb transition + climb = cruise altitude AGL
//   descent + descent transition + hover descent = cruise altitude AGL.
// Cruise flies level at the cruise true airspeed and covers the rest of the great-circle distance.
//
// Defaults: hover fix 50 ft AGL, hover climb 50 ft at 300 ft/min (10 s); climb transition
// +300 ft at 300 ft/min, 6.1 % (60 s, 1499 m); climb +1100 ft at 550 ft/min, 5.4 % (120 s,
// 6209 m) → cruise at 1450 ft AGL; descent −1100 ft at 620 ft/min, 5.4 % (106.5 s, 6209 m);
// descent transition −300 ft at 300 ft/min, 6.1 % (60 s); hover descent 50 ft at 300 ft/min (10 s).
//
// Short routes — the truncated profile (decision; docs/flight-model.md, "Short routes"). A route
// at least full_profile_distance_m() long (9.58 mi by default: the horizontal distance of climb
// transition + climb + descent + descent transition) flies the profile above, unchanged. A
// shorter route flies the same seven phases with the cruise altitude lowered by
//   Δ = (full_profile_distance − route) / (1/slope_climb + 1/slope_descent),
// which takes Δ off both the climb's and the descent's altitude change (the same factor with
// the default profile, where both are 1100 ft) and leaves a zero-length cruise, as the full
// profile has at exactly full_profile_distance_m(). Every phase keeps its vertical speed and
// slope, hence its ground speed, airspeed and power: only the climb and the descent get shorter
// (and fly in slightly denser air). The hover and transition phases are the vertiport's procedure
// and stay whole. Duration and energy are continuous in the route length at the boundary. The
// shortest flyable route, shortest_route_distance_m() (1.86 mi by default), cruises at the top of
// the transitions (350 ft AGL by default, where climb and descent have no altitude left: the
// transitions alone); a shorter route is refused with a message naming that minimum. With
// vertiports at different elevations the climb (descent) also absorbs the elevation difference,
// which stays; fit() computes all of it.

#include <array>
#include <limits>
#include <string>

#include "vertisim/sdk/aircraft_model.hpp"
#include "vertisim/sdk/params.hpp"

namespace vertisim::flight {

using sdk::FlightPhase;

inline constexpr double kFoot = 0.3048;
inline constexpr double kMile = 1609.344;
inline constexpr double kFootPerMinute = kFoot / 60.0;
inline constexpr double kMph = kMile / 3600.0;
inline constexpr double kVertical = std::numeric_limits<double>::infinity();

// The seven phases of a flight in the order flown (FlightPhase::hold is not part of a profile).
inline constexpr std::array<FlightPhase, 7> kProfilePhases = {
    FlightPhase::hover_climb,  FlightPhase::climb_transition, FlightPhase::climb,
    FlightPhase::cruise,       FlightPhase::descent,          FlightPhase::descent_transition,
    FlightPhase::hover_descent};
inline constexpr std::size_t kPhaseCount = kProfilePhases.size();
// Index of `phase` in kProfilePhases (hold maps to 7).
constexpr std::size_t phase_index(FlightPhase phase) {
  return static_cast<std::size_t>(phase);
}

// One non-cruise phase. All magnitudes are positive; the sign of the vertical motion follows
// from the phase (climbing before cruise, descending after).
struct PhaseSpec {
  double vertical_speed_mps = 0.0;  // |V_v|
  double slope = kVertical;         // D_v / D_h; +∞ for a vertical (hover) phase
  double altitude_change_m = 0.0;   // |D_v|

  double duration_s() const { return altitude_change_m / vertical_speed_mps; }
  double horizontal_distance_m() const { return altitude_change_m / slope; }
  double horizontal_speed_mps() const { return vertical_speed_mps / slope; }
};

// How a profile fits one route (ProfileSpec::fit; the truncated profile of short routes).
struct ProfileFit {
  bool truncated = false;              // the route is shorter than the full profile's distance
  double cruise_lowering_m = 0.0;      // Δ: the cruise altitude lies this far below the profile's
  double cruise_altitude_agl_m = 0.0;  // flown cruise altitude above the higher vertiport
  // Altitude change flown in climb and in descent (≥ 0, including the elevation difference).
  double climb_altitude_change_m = 0.0;
  double descent_altitude_change_m = 0.0;
  double full_distance_m = 0.0;      // non-cruise horizontal distance of the full profile
  double shortest_distance_m = 0.0;  // the shortest flyable route (the truncated limit)
};

struct ProfileSpec {
  PhaseSpec hover_climb{300.0 * kFootPerMinute, kVertical, 50.0 * kFoot};
  PhaseSpec climb_transition{300.0 * kFootPerMinute, 0.061, 300.0 * kFoot};
  PhaseSpec climb{550.0 * kFootPerMinute, 0.054, 1100.0 * kFoot};
  PhaseSpec descent{620.0 * kFootPerMinute, 0.054, 1100.0 * kFoot};
  PhaseSpec descent_transition{300.0 * kFootPerMinute, 0.061, 300.0 * kFoot};
  PhaseSpec hover_descent{300.0 * kFootPerMinute, kVertical, 50.0 * kFoot};

  // Cruise true airspeed V_C; 0 means the aircraft's AircraftSpec::cruise_airspeed_mps.
  double cruise_airspeed_mps = 0.0;
  // Planned ground speed of a cruise leg flown by the RTA rule; 0 means V_C (the zero-wind
  // ground speed, so the RTA leg keeps the zero-wind schedule).
  double cruise_rta_ground_speed_mps = 0.0;
  // V_threshold of the soft check |V_GS| ≥ V_threshold (our default: 50 mph, a third of V_C).
  double min_cruise_ground_speed_mps = 50.0 * kMph;
  // Airspace waypoints along the great circle (paper: 1 mile apart).
  double waypoint_spacing_m = kMile;

  // Hover fix height above the FATO (= hover_climb.altitude_change_m).
  double hover_fix_agl_m() const { return hover_climb.altitude_change_m; }
  // Cruise altitude above the higher of the two vertiports (of the full profile; a truncated
  // flight cruises lower: ProfileFit, FlightPlan::cruise_altitude_agl_m()).
  double cruise_altitude_agl_m() const {
    return hover_climb.altitude_change_m + climb_transition.altitude_change_m +
           climb.altitude_change_m;
  }
  // Sets descent.altitude_change_m so the descent budget closes.
  void close_altitude_budget();
  // The non-cruise phase spec of `phase` (cruise and hold have none: throws).
  const PhaseSpec& phase(FlightPhase phase) const;
  // Horizontal distance of climb transition + climb + descent + descent transition (vertiports at
  // the same elevation): the shortest route that flies the full profile (with a zero-length
  // cruise); shorter routes fly the truncated profile.
  double full_profile_distance_m() const;
  // The same as full_profile_distance_m() (its name before short routes could be flown).
  double min_route_distance_m() const { return full_profile_distance_m(); }
  // The shortest route the truncated profile can fly (vertiports at the same elevation): the
  // cruise altitude lowered to the top of the transitions, zero-length cruise. With the default
  // profile the two transitions' horizontal distance, 1.86 mi.
  double shortest_route_distance_m() const;
  // How the profile fits a route of `route_distance_m` whose climb (descent) also absorbs
  // `climb_extra_m` (`descent_extra_m`) ≥ 0 of elevation difference: the higher vertiport's
  // elevation minus the origin's (destination's). Routes within 1e-6 m of a limit count as
  // reaching it. Expects a validated profile. Throws std::invalid_argument, naming the route's
  // length, the shortest flyable route and the full profile's distance, if the route is shorter
  // than the truncated minimum.
  ProfileFit fit(double route_distance_m, double climb_extra_m = 0.0,
                 double descent_extra_m = 0.0) const;

  // Throws std::invalid_argument naming the first bad field: non-positive speeds or altitude
  // changes, non-positive slopes (hover phases must be vertical, the others not), a descent
  // that does not close the altitude budget, a non-positive waypoint spacing.
  void validate() const;

  // Reads a profile from `params` (keys below; plain numbers in the unit shown), closes the
  // altitude budget and validates; errors are sdk::ParamError located on the offending key.
  //   hover_fix: 50 ft                      hover_climb: {vertical_speed: 300 ft/min}
  //   climb_transition: {vertical_speed: 300 ft/min, slope: 6.1 %, altitude_change: 300 ft}
  //   climb: {vertical_speed: 550 ft/min, slope: 5.4 %, altitude_change: 1100 ft}
  //   cruise_altitude: 1450 ft  (AGL; alternative to climb.altitude_change, not both)
  //   cruise_airspeed: <aircraft's>   cruise_rta_ground_speed: <V_C>
  //   min_cruise_ground_speed: 50 mph
  //   descent: {vertical_speed: 620 ft/min, slope: 5.4 %}      (altitude change derived)
  //   descent_transition: {vertical_speed: 300 ft/min, slope: 6.1 %, altitude_change: 300 ft}
  //   hover_descent: {vertical_speed: 300 ft/min}              waypoint_spacing: 1 mi
  static ProfileSpec from_params(const sdk::Params& params);
};

// Human-readable one-line summary of the derived phases (durations, distances), for logs.
std::string describe(const ProfileSpec& spec);

}  // namespace vertisim::flight
