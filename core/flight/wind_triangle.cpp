#include "flight/wind_triangle.hpp"

#include <cmath>
#include <numbers>

namespace vertisim::flight {

Course course_of(double course_rad) {
  return Course{std::sin(course_rad), std::cos(course_rad)};
}

double norm(EastNorth v) {
  return std::sqrt(v.east * v.east + v.north * v.north);
}

double bearing_of(EastNorth v) {
  if (v.east == 0.0 && v.north == 0.0) return 0.0;
  const double b = std::atan2(v.east, v.north);
  return b < 0.0 ? b + 2.0 * std::numbers::pi : b;
}

double angle_difference(double a, double b) {
  double d = std::remainder(a - b, 2.0 * std::numbers::pi);
  if (d <= -std::numbers::pi) d += 2.0 * std::numbers::pi;
  return d;
}

double CrabSolution::heading_rad() const {
  return bearing_of(air_velocity);
}

CrabSolution solve_crab(const Course& c, double cruise_tas, EastNorth wind,
                        double min_ground_speed) {
  CrabSolution s;
  // Right-hand normal of the course: n = (cos χ, −sin χ) = (c.north, −c.east).
  const double w_along = wind.east * c.east + wind.north * c.north;
  const double w_cross = wind.east * c.north - wind.north * c.east;
  if (!(std::abs(w_cross) < cruise_tas)) {
    s.ground_speed = w_along;
    return s;  // no heading holds the course
  }
  s.solvable = true;
  const double a = std::sqrt((cruise_tas - w_cross) * (cruise_tas + w_cross));
  // V_T = a c − w_cross n
  s.air_velocity = EastNorth{a * c.east - w_cross * c.north, a * c.north + w_cross * c.east};
  s.ground_velocity = EastNorth{s.air_velocity.east + wind.east, s.air_velocity.north + wind.north};
  s.ground_speed = a + w_along;
  s.true_airspeed = norm(s.air_velocity);

  // Invariant 1: V_GS points along χ: positive projection, and the sine of the angle between
  // them (cross product over the magnitude) vanishes.
  const double gs_norm = norm(s.ground_velocity);
  const double along = s.ground_velocity.east * c.east + s.ground_velocity.north * c.north;
  const double cross = s.ground_velocity.east * c.north - s.ground_velocity.north * c.east;
  s.course_ok = along > 0.0 && std::abs(cross) <= kTriangleTolerance * gs_norm;
  // Invariant 2: |V_T| = V_C.
  s.airspeed_ok = std::abs(s.true_airspeed - cruise_tas) <= kTriangleTolerance * cruise_tas;
  // Soft check: fast enough over the ground.
  s.ground_speed_ok = along > 0.0 && gs_norm >= min_ground_speed;
  return s;
}

}  // namespace vertisim::flight
