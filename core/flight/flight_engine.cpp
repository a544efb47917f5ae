#include "flight/flight_engine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "flight/atmosphere.hpp"

namespace vertisim::flight {
namespace {

constexpr double kSliverM = 1e-6;  // pieces shorter than this merge into their neighbour

}  // namespace

FlightPlan::FlightPlan(Route route, const ProfileSpec& profile, double origin_elevation_m,
                       double destination_elevation_m)
    : route_(std::move(route)),
      profile_(profile),
      origin_elevation_m_(origin_elevation_m),
      destination_elevation_m_(destination_elevation_m) {
  profile_.validate();
  if (!std::isfinite(origin_elevation_m) || !std::isfinite(destination_elevation_m))
    throw std::invalid_argument("flight plan: vertiport elevations must be finite");
  const double top = std::max(origin_elevation_m, destination_elevation_m);
  const double total = route_.distance_m();
  // The full profile, or the truncated one on a short route (ProfileSpec::fit).
  try {
    fit_ = profile_.fit(total, top - origin_elevation_m, top - destination_elevation_m);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("flight plan: ") + e.what());
  }
  cruise_altitude_m_ = top + profile_.cruise_altitude_agl_m();
  if (fit_.truncated) cruise_altitude_m_ -= fit_.cruise_lowering_m;

  // Signed altitude change of each phase; climb and descent absorb the elevation difference.
  const auto idx = [](FlightPhase p) { return phase_index(p); };
  climb_[idx(FlightPhase::hover_climb)] = profile_.hover_climb.altitude_change_m;
  climb_[idx(FlightPhase::climb_transition)] = profile_.climb_transition.altitude_change_m;
  climb_[idx(FlightPhase::climb)] = fit_.climb_altitude_change_m;
  climb_[idx(FlightPhase::cruise)] = 0.0;
  climb_[idx(FlightPhase::descent)] = -fit_.descent_altitude_change_m;
  climb_[idx(FlightPhase::descent_transition)] = -profile_.descent_transition.altitude_change_m;
  climb_[idx(FlightPhase::hover_descent)] = -profile_.hover_descent.altitude_change_m;

  double fixed = 0.0;
  for (FlightPhase ph : kProfilePhases) {
    if (ph == FlightPhase::cruise) continue;
    const PhaseSpec& p = profile_.phase(ph);
    const double dv = std::abs(climb_[idx(ph)]);
    distance_[idx(ph)] = dv / p.slope;
    duration_[idx(ph)] = dv / p.vertical_speed_mps;
    fixed += distance_[idx(ph)];
  }
  distance_[idx(FlightPhase::cruise)] = std::max(0.0, total - fixed);

  const std::vector<double>& along = route_.waypoint_distances_m();
  segments_.reserve(route_.segment_count() + 16);

  // A vertical phase: one segment above the vertiport.
  const auto add_vertical = [&](FlightPhase ph, GeoPoint where, double course, double alt0,
                                double alt1) {
    PlanSegment s;
    s.phase = ph;
    s.duration_s = duration_[idx(ph)];
    s.vertical_speed_mps = (alt1 - alt0) / s.duration_s;
    s.course = course_of(course);
    s.mid = where;
    s.end = where;
    s.mid_altitude_m = 0.5 * (alt0 + alt1);
    s.end_altitude_m = alt1;
    s.density_kgpm3 = isa_density(s.mid_altitude_m);
    segments_.push_back(s);
  };
  // A phase with horizontal motion from along-track s0 to s1, split at waypoints.
  const auto add_horizontal = [&](FlightPhase ph, double s0, double s1, double alt0, double alt1) {
    const bool cruise = ph == FlightPhase::cruise;
    const double gs = cruise ? 0.0 : profile_.phase(ph).horizontal_speed_mps();
    const double vs = cruise ? 0.0 : (alt1 - alt0) / duration_[idx(ph)];
    const auto altitude = [&](double s) {
      return s1 > s0 ? alt0 + (alt1 - alt0) * (s - s0) / (s1 - s0) : alt1;
    };
    double s = s0;
    while (s1 - s > kSliverM) {
      const auto next = std::upper_bound(along.begin(), along.end(), s + kSliverM);
      double e = next == along.end() ? s1 : std::min(*next, s1);
      if (s1 - e < kSliverM) e = s1;
      PlanSegment seg;
      seg.phase = ph;
      seg.length_m = e - s;
      seg.ground_speed_mps = gs;
      seg.vertical_speed_mps = vs;
      seg.duration_s = cruise ? 0.0 : seg.length_m / gs;
      const double m = 0.5 * (s + e);
      seg.course = course_of(route_.course_at(m));
      seg.mid = route_.point_at(m);
      seg.mid_altitude_m = altitude(m);
      seg.density_kgpm3 = isa_density(seg.mid_altitude_m);
      seg.end = route_.point_at(e);
      seg.end_altitude_m = altitude(e);
      segments_.push_back(seg);
      s = e;
    }
  };

  const double s_ct = 0.0;
  const double s_climb = s_ct + distance_[idx(FlightPhase::climb_transition)];
  const double s_cruise = s_climb + distance_[idx(FlightPhase::climb)];
  const double s_descent = s_cruise + distance_[idx(FlightPhase::cruise)];
  const double s_dt = s_descent + distance_[idx(FlightPhase::descent)];
  const double s_end = total;

  double alt = origin_elevation_m;
  const auto step = [&](FlightPhase ph) {
    const double a0 = alt;
    alt += climb_[idx(ph)];
    return a0;
  };
  const double course0 = route_.course_at(0.0);
  const double course1 = route_.course_at(total);
  double a0 = step(FlightPhase::hover_climb);
  add_vertical(FlightPhase::hover_climb, route_.origin(), course0, a0, alt);
  a0 = step(FlightPhase::climb_transition);
  add_horizontal(FlightPhase::climb_transition, s_ct, s_climb, a0, alt);
  a0 = step(FlightPhase::climb);
  add_horizontal(FlightPhase::climb, s_climb, s_cruise, a0, alt);
  alt = cruise_altitude_m_;  // exact, whatever rounding the sums left
  add_horizontal(FlightPhase::cruise, s_cruise, s_descent, alt, alt);
  a0 = step(FlightPhase::descent);
  add_horizontal(FlightPhase::descent, s_descent, s_dt, a0, alt);
  a0 = step(FlightPhase::descent_transition);
  add_horizontal(FlightPhase::descent_transition, s_dt, s_end, a0, alt);
  a0 = step(FlightPhase::hover_descent);
  add_vertical(FlightPhase::hover_descent, route_.destination(), course1, a0,
               destination_elevation_m_);
}

double cruise_airspeed(const ProfileSpec& profile, const sdk::AircraftSpec& aircraft) {
  const double v = profile.cruise_airspeed_mps > 0.0 ? profile.cruise_airspeed_mps
                                                     : aircraft.cruise_airspeed_mps;
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(
        "flight: no cruise airspeed (neither the profile nor the aircraft gives one)");
  return v;
}

void fly(const FlightPlan& plan, const FlightConditions& c, const sdk::WindModel& wind,
         const sdk::AircraftModel& aircraft, FlightResult& r) {
  const sdk::AircraftSpec spec = aircraft.spec();
  if (c.passengers < 0 || c.passengers > spec.seats) {
    throw std::invalid_argument("flight: " + std::to_string(c.passengers) +
                                " passengers, the aircraft has " + std::to_string(spec.seats) +
                                " seats");
  }
  if (!(c.initial_soc >= 0.0 && c.initial_soc <= 1.0))
    throw std::invalid_argument("flight: initial SoC must lie in [0, 1]");
  if (!(spec.battery_capacity_j > 0.0))
    throw std::invalid_argument("flight: the aircraft's battery capacity must be positive");
  if (!std::isfinite(c.departure_time_s))
    throw std::invalid_argument("flight: departure time must be finite");

  const ProfileSpec& profile = plan.profile();
  const double vc = cruise_airspeed(profile, spec);
  const double rta_gs =
      profile.cruise_rta_ground_speed_mps > 0.0 ? profile.cruise_rta_ground_speed_mps : vc;
  const double v_min = profile.min_cruise_ground_speed_mps;
  const double mass = spec.empty_mass_kg + c.passengers * spec.passenger_mass_kg;
  const double capacity = spec.battery_capacity_j;

  std::array<double, kPhaseCount> duration{}, distance{}, tas_time{}, energy{};
  std::uint32_t cruise_segments = 0, rta = 0, failures = 0;
  double t = c.departure_time_s;
  double e_total = 0.0;

  r.trajectory.clear();
  const auto& segments = plan.segments();
  if (c.want_trajectory) {
    r.trajectory.reserve(segments.size() + 1);
    r.trajectory.push_back(TrajectoryPoint{t, plan.route().origin().lat_deg,
                                           plan.route().origin().lon_deg, plan.origin_elevation_m(),
                                           c.initial_soc});
  }

  sdk::WindQuery q;
  sdk::PowerQuery pq;
  pq.mass_kg = mass;
  for (const PlanSegment& seg : segments) {
    q.position = seg.mid;
    q.altitude_m = seg.mid_altitude_m;
    q.time_s = t;
    const sdk::WindVector w = wind.wind(q);
    double dt = 0.0;
    double tas = 0.0;
    if (seg.phase == FlightPhase::cruise) {
      ++cruise_segments;
      const CrabSolution sol = solve_crab(seg.course, vc, w, v_min);
      if (sol.usable()) {
        if (sol.invariant_failed()) ++failures;
        dt = seg.length_m / sol.ground_speed;
        tas = vc;
      } else {
        ++rta;
        tas = norm(rta_air_velocity(seg.course, rta_gs, w));
        dt = seg.length_m / rta_gs;
      }
    } else {
      const EastNorth vt = rta_air_velocity(seg.course, seg.ground_speed_mps, w);
      tas = std::sqrt(vt.east * vt.east + vt.north * vt.north +
                      seg.vertical_speed_mps * seg.vertical_speed_mps);
      dt = seg.duration_s;
    }
    pq.phase = seg.phase;
    pq.true_airspeed_mps = tas;
    pq.vertical_speed_mps = seg.vertical_speed_mps;
    pq.air_density_kgpm3 = seg.density_kgpm3;
    const double p = aircraft.power_w(pq);
    if (!(p >= 0.0) || !std::isfinite(p)) {
      throw std::runtime_error(std::string("flight: the aircraft model returned power ") +
                               std::to_string(p) + " W in phase " + sdk::to_string(seg.phase));
    }
    const std::size_t i = phase_index(seg.phase);
    const double e = p * dt;
    duration[i] += dt;
    distance[i] += seg.length_m;
    tas_time[i] += tas * dt;
    energy[i] += e;
    e_total += e;
    t += dt;
    if (c.want_trajectory) {
      r.trajectory.push_back(TrajectoryPoint{t, seg.end.lat_deg, seg.end.lon_deg,
                                             seg.end_altitude_m,
                                             c.initial_soc - e_total / capacity});
    }
  }

  r.departure_time_s = c.departure_time_s;
  r.duration_s = t - c.departure_time_s;
  r.energy_j = e_total;
  r.distance_m = plan.route().distance_m();
  r.mass_kg = mass;
  r.initial_soc = c.initial_soc;
  r.soc_used = e_total / capacity;
  r.final_soc = c.initial_soc - r.soc_used;
  r.below_reserve = r.final_soc < spec.reserve_soc;
  r.truncated = plan.truncated();
  r.cruise_altitude_m = plan.cruise_altitude_m();
  r.cruise_altitude_agl_m = plan.cruise_altitude_agl_m();
  r.cruise_segments = cruise_segments;
  r.rta_fallbacks = rta;
  r.check_failures = failures;
  for (std::size_t i = 0; i < kPhaseCount; ++i) {
    PhaseResult& ph = r.phases[i];
    ph.phase = kProfilePhases[i];
    ph.duration_s = duration[i];
    ph.distance_m = distance[i];
    ph.energy_j = energy[i];
    ph.mean_tas_mps = duration[i] > 0.0 ? tas_time[i] / duration[i] : 0.0;
    ph.mean_ground_speed_mps = duration[i] > 0.0 ? distance[i] / duration[i] : 0.0;
    ph.mean_power_w = duration[i] > 0.0 ? energy[i] / duration[i] : 0.0;
  }
}

FlightResult fly(const FlightPlan& plan, const FlightConditions& conditions,
                 const sdk::WindModel& wind, const sdk::AircraftModel& aircraft) {
  FlightResult r;
  fly(plan, conditions, wind, aircraft, r);
  return r;
}

FlightResult fly(const FlightRequest& request, const sdk::WindModel& wind,
                 const sdk::AircraftModel& aircraft, const ProfileSpec& profile) {
  const FlightPlan plan(Route(request.origin, request.destination, profile.waypoint_spacing_m),
                        profile, request.origin_elevation_m, request.destination_elevation_m);
  return fly(plan, request.conditions(), wind, aircraft);
}

}  // namespace vertisim::flight
