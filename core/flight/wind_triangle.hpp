#pragma once
// The wind triangle (paper eq. 1): V_GS = V_T + V_W, horizontal vectors in a local east/north
// frame, the wind V_W pointing where the air moves TO (sdk::wind_from converts meteorological
// from-directions). Courses and headings are radians clockwise from true north, so a unit vector
// along course χ is (east, north) = (sin χ, cos χ).
//
// Cruise: keep |V_T| = V_C and crab. With c the unit course vector and n = (cos χ, −sin χ) the
// unit vector to its right, the wind splits into w_a = V_W·c (along, + = tailwind) and
// w_x = V_W·n (cross). The air velocity must cancel the cross component, V_T = a c − w_x n with
// a = sqrt(V_C² − w_x²), so the ground speed is a + w_a and the heading
// ψ = χ − asin(w_x / V_C), i.e. sin(χ − ψ) = w_x / V_C (eq. 1 with φ the wind's direction).
// No solution exists when |w_x| ≥ V_C.
//
// Checks (paper §IV-A-1): angle(V_GS) = χ and |V_T| = V_C are invariants of the solution; they
// are verified within `kTriangleTolerance` and counted by the flight engine if they ever fail.
// |V_GS| ≥ V_threshold is the soft check; when it fails (or there is no solution) the leg is
// flown by the required-time-of-arrival (RTA) rule of the other phases: ground velocity fixed
// along the course at a planned ground speed and V_T = V_GS − V_W (see `rta_air_velocity`).

#include "vertisim/sdk/geo.hpp"

namespace vertisim::flight {

using sdk::EastNorth;

// Relative tolerance of the two invariant checks (|V_T| vs V_C, and the sine of the angle between
// V_GS and the course).
inline constexpr double kTriangleTolerance = 1e-9;

// A course given once by its unit vector; build it with `course_of` (one sin/cos per course).
struct Course {
  double east = 0.0;   // sin χ
  double north = 1.0;  // cos χ
};
Course course_of(double course_rad);

struct CrabSolution {
  bool solvable = false;         // |crosswind| < V_C: a heading exists that holds the course
  EastNorth air_velocity;        // V_T (zero if not solvable)
  EastNorth ground_velocity;     // V_GS = V_T + V_W
  double ground_speed = 0.0;     // signed along-course ground speed a + w_a (m/s)
  double true_airspeed = 0.0;    // |V_T|
  bool course_ok = false;        // angle(V_GS) = χ within tolerance (requires ground_speed > 0)
  bool airspeed_ok = false;      // |V_T| = V_C within tolerance
  bool ground_speed_ok = false;  // soft check: solvable && |V_GS| ≥ V_threshold

  // Heading ψ in [0, 2π): the direction of V_T (computed on demand: the engine never needs it).
  double heading_rad() const;
  // The solution can be flown as a crab (otherwise use the RTA rule).
  bool usable() const { return solvable && ground_speed_ok; }
  // An invariant failed although the solution is otherwise usable (a numerical defect).
  bool invariant_failed() const { return usable() && !(course_ok && airspeed_ok); }
};

// Cruise crab solution for course `course`, true airspeed `cruise_tas` (> 0) and wind `wind`;
// `min_ground_speed` is V_threshold of the soft check.
CrabSolution solve_crab(const Course& course, double cruise_tas, EastNorth wind,
                        double min_ground_speed);
inline CrabSolution solve_crab(double course_rad, double cruise_tas, EastNorth wind,
                               double min_ground_speed) {
  return solve_crab(course_of(course_rad), cruise_tas, wind, min_ground_speed);
}

// The RTA / non-cruise rule: the profile fixes the ground velocity `ground_speed` along `course`;
// the air velocity is V_T = V_GS − V_W, and power uses its magnitude.
inline EastNorth rta_air_velocity(const Course& course, double ground_speed, EastNorth wind) {
  return EastNorth{ground_speed * course.east - wind.east,
                   ground_speed * course.north - wind.north};
}

// |v|.
double norm(EastNorth v);
// Direction of v in radians clockwise from north, [0, 2π); 0 for the zero vector.
double bearing_of(EastNorth v);
// Smallest signed difference a − b of two angles, in (−π, π].
double angle_difference(double a, double b);

}  // namespace vertisim::flight
