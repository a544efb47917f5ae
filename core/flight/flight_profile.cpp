#include "flight/flight_profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace vertisim::flight {
namespace {

void check_phase(const PhaseSpec& p, const char* name, bool vertical) {
  const std::string n(name);
  if (!(p.vertical_speed_mps > 0.0) || !std::isfinite(p.vertical_speed_mps))
    throw std::invalid_argument("profile: " + n + ".vertical_speed must be positive");
  if (!(p.altitude_change_m > 0.0) || !std::isfinite(p.altitude_change_m))
    throw std::invalid_argument("profile: " + n + ".altitude_change must be positive");
  if (vertical) {
    if (p.slope != kVertical)
      throw std::invalid_argument("profile: " + n + " is a vertical phase (slope must be +inf)");
  } else if (!(p.slope > 0.0) || !std::isfinite(p.slope)) {
    throw std::invalid_argument("profile: " + n + ".slope must be positive and finite");
  }
}

// A quantity that keeps the exact SI fallback when the key is absent; `unit` ("1 ft/min") sets
// the dimension and the unit of a plain number.
double quantity_or(const sdk::Params& params, std::string_view key, double fallback,
                   std::string_view unit, sdk::Range range) {
  if (!params.has(key)) return fallback;
  return params.quantity(key, unit, range);
}

// Reads one phase map; `with_altitude` says whether altitude_change is a key of it.
PhaseSpec read_phase(const sdk::Params& params, std::string_view key, const PhaseSpec& fallback,
                     bool vertical, bool with_altitude) {
  PhaseSpec p = fallback;
  const auto child = params.optional_child(key);
  if (!child) return p;
  const sdk::Range positive{1e-9, 1e9};
  p.vertical_speed_mps =
      quantity_or(*child, "vertical_speed", fallback.vertical_speed_mps, "1 ft/min", positive);
  if (!vertical) p.slope = child->fraction("slope", fallback.slope, sdk::Range{1e-6, 100.0});
  if (with_altitude) {
    p.altitude_change_m =
        quantity_or(*child, "altitude_change", fallback.altitude_change_m, "1 ft", positive);
  }
  return p;
}

}  // namespace

void ProfileSpec::close_altitude_budget() {
  descent.altitude_change_m = cruise_altitude_agl_m() - descent_transition.altitude_change_m -
                              hover_descent.altitude_change_m;
}

const PhaseSpec& ProfileSpec::phase(FlightPhase p) const {
  switch (p) {
    case FlightPhase::hover_climb: return hover_climb;
    case FlightPhase::climb_transition: return climb_transition;
    case FlightPhase::climb: return climb;
    case FlightPhase::descent: return descent;
    case FlightPhase::descent_transition: return descent_transition;
    case FlightPhase::hover_descent: return hover_descent;
    default: break;
  }
  throw std::invalid_argument(std::string("profile: phase '") + sdk::to_string(p) +
                              "' has no phase spec");
}

double ProfileSpec::full_profile_distance_m() const {
  return climb_transition.horizontal_distance_m() + climb.horizontal_distance_m() +
         descent.horizontal_distance_m() + descent_transition.horizontal_distance_m();
}

double ProfileSpec::shortest_route_distance_m() const {
  return fit(full_profile_distance_m()).shortest_distance_m;
}

ProfileFit ProfileSpec::fit(double route_m, double climb_extra_m, double descent_extra_m) const {
  constexpr double kToleranceM = 1e-6;  // as the flight plan's sliver
  if (!std::isfinite(route_m) || !(route_m >= 0.0))
    throw std::invalid_argument("profile: route distance must be finite and >= 0");
  if (!std::isfinite(climb_extra_m) || !std::isfinite(descent_extra_m) || climb_extra_m < 0.0 ||
      descent_extra_m < 0.0)
    throw std::invalid_argument("profile: elevation differences must be finite and >= 0");
  ProfileFit f;
  // The full profile; the sums are formed in the order the flight plan has always used, so a
  // route that fits the full profile gets bit-identical phases.
  const double climb_full = climb.altitude_change_m + climb_extra_m;
  const double descent_full = descent.altitude_change_m + descent_extra_m;
  const double ct = climb_transition.altitude_change_m / climb_transition.slope;
  const double dt = descent_transition.altitude_change_m / descent_transition.slope;
  f.full_distance_m = ct + climb_full / climb.slope + descent_full / descent.slope + dt;
  // Δ can grow until the climb or the descent, whichever changes less altitude, has none left.
  const double lowering_max = std::min(climb_full, descent_full);
  f.shortest_distance_m = ct + (climb_full - lowering_max) / climb.slope +
                          (descent_full - lowering_max) / descent.slope + dt;
  f.cruise_altitude_agl_m = cruise_altitude_agl_m();
  f.climb_altitude_change_m = climb_full;
  f.descent_altitude_change_m = descent_full;
  if (f.full_distance_m <= route_m + kToleranceM) return f;

  if (f.shortest_distance_m > route_m + kToleranceM) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "route of %.2f mi (%.0f m) is too short: the shortest flyable route is %.2f mi "
                  "(%.0f m), the truncated profile at its lowest cruise altitude, %.0f ft AGL, "
                  "on top of the transitions; the full profile (cruise at %.0f ft AGL) "
                  "needs %.2f mi",
                  route_m / kMile, route_m, f.shortest_distance_m / kMile, f.shortest_distance_m,
                  (f.cruise_altitude_agl_m - lowering_max) / kFoot, f.cruise_altitude_agl_m / kFoot,
                  f.full_distance_m / kMile);
    throw std::invalid_argument(buf);
  }
  f.truncated = true;
  const double per_metre = 1.0 / climb.slope + 1.0 / descent.slope;  // metres of route per metre
  f.cruise_lowering_m = std::min((f.full_distance_m - route_m) / per_metre, lowering_max);
  f.cruise_altitude_agl_m -= f.cruise_lowering_m;
  f.climb_altitude_change_m = std::max(0.0, climb_full - f.cruise_lowering_m);
  f.descent_altitude_change_m = std::max(0.0, descent_full - f.cruise_lowering_m);
  return f;
}

void ProfileSpec::validate() const {
  check_phase(hover_climb, "hover_climb", true);
  check_phase(climb_transition, "climb_transition", false);
  check_phase(climb, "climb", false);
  check_phase(descent, "descent", false);
  check_phase(descent_transition, "descent_transition", false);
  check_phase(hover_descent, "hover_descent", true);
  const double up = cruise_altitude_agl_m();
  const double down = descent.altitude_change_m + descent_transition.altitude_change_m +
                      hover_descent.altitude_change_m;
  if (std::abs(up - down) > 1e-6 * std::max(1.0, up)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "profile: altitude budget does not close: climbing phases gain %.3f m, "
                  "descending phases lose %.3f m (call close_altitude_budget())",
                  up, down);
    throw std::invalid_argument(buf);
  }
  if (!(cruise_airspeed_mps >= 0.0) || !std::isfinite(cruise_airspeed_mps))
    throw std::invalid_argument("profile: cruise_airspeed must be >= 0 (0 = the aircraft's)");
  if (!(cruise_rta_ground_speed_mps >= 0.0) || !std::isfinite(cruise_rta_ground_speed_mps))
    throw std::invalid_argument("profile: cruise_rta_ground_speed must be >= 0 (0 = V_C)");
  if (!(min_cruise_ground_speed_mps > 0.0) || !std::isfinite(min_cruise_ground_speed_mps))
    throw std::invalid_argument("profile: min_cruise_ground_speed must be positive");
  if (!(waypoint_spacing_m > 0.0) || !std::isfinite(waypoint_spacing_m))
    throw std::invalid_argument("profile: waypoint_spacing must be positive");
}

ProfileSpec ProfileSpec::from_params(const sdk::Params& params) {
  const ProfileSpec d;
  ProfileSpec p;
  const sdk::Range positive{1e-9, 1e9};
  const double hover_fix =
      quantity_or(params, "hover_fix", d.hover_climb.altitude_change_m, "1 ft", positive);
  p.hover_climb = read_phase(params, "hover_climb", d.hover_climb, true, false);
  p.hover_descent = read_phase(params, "hover_descent", d.hover_descent, true, false);
  p.hover_climb.altitude_change_m = hover_fix;
  p.hover_descent.altitude_change_m = hover_fix;
  p.climb_transition = read_phase(params, "climb_transition", d.climb_transition, false, true);
  p.climb = read_phase(params, "climb", d.climb, false, true);
  p.descent = read_phase(params, "descent", d.descent, false, false);
  p.descent_transition =
      read_phase(params, "descent_transition", d.descent_transition, false, true);

  if (params.has("cruise_altitude")) {
    const auto climb = params.optional_child("climb");
    if (climb && climb->has("altitude_change")) {
      params.fail("cruise_altitude", "give either cruise_altitude or climb.altitude_change",
                  "the climb's altitude change follows from the cruise altitude");
    }
    const double cruise = params.quantity("cruise_altitude", "1 ft", positive);
    p.climb.altitude_change_m =
        cruise - p.hover_climb.altitude_change_m - p.climb_transition.altitude_change_m;
    if (!(p.climb.altitude_change_m > 0.0)) {
      params.fail("cruise_altitude",
                  "cruise altitude must lie above the hover fix plus the climb transition (" +
                      std::to_string((hover_fix + p.climb_transition.altitude_change_m) / kFoot) +
                      " ft)");
    }
  }
  p.close_altitude_budget();
  if (!(p.descent.altitude_change_m > 0.0)) {
    params.fail("descent_transition",
                "the descent transition and hover descent lose more altitude than the climb gains");
  }

  p.cruise_airspeed_mps =
      quantity_or(params, "cruise_airspeed", 0.0, "1 mph", sdk::Range{0.0, 1e4});
  p.cruise_rta_ground_speed_mps =
      quantity_or(params, "cruise_rta_ground_speed", 0.0, "1 mph", sdk::Range{0.0, 1e4});
  p.min_cruise_ground_speed_mps =
      quantity_or(params, "min_cruise_ground_speed", d.min_cruise_ground_speed_mps, "1 mph",
                  sdk::Range{1e-6, 1e4});
  p.waypoint_spacing_m =
      quantity_or(params, "waypoint_spacing", d.waypoint_spacing_m, "1 mi", sdk::Range{1.0, 1e7});
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    params.fail("", e.what());
  }
  return p;
}

std::string describe(const ProfileSpec& s) {
  std::string out;
  char buf[160];
  for (FlightPhase ph : kProfilePhases) {
    if (ph == FlightPhase::cruise) {
      std::snprintf(buf, sizeof buf, "cruise at %.0f ft AGL; ", s.cruise_altitude_agl_m() / kFoot);
      out += buf;
      continue;
    }
    const PhaseSpec& p = s.phase(ph);
    std::snprintf(buf, sizeof buf, "%s %.0f ft in %.1f s over %.0f m; ", sdk::to_string(ph),
                  p.altitude_change_m / kFoot, p.duration_s(), p.horizontal_distance_m());
    out += buf;
  }
  if (!out.empty()) out.resize(out.size() - 2);
  return out;
}

}  // namespace vertisim::flight
