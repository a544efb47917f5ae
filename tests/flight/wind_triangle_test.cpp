#include "flight/wind_triangle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::flight {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kVc = 150.0 * 1609.344 / 3600.0;
constexpr double kThreshold = 50.0 * 1609.344 / 3600.0;

TEST(WindTriangle, ZeroWindFliesTheCourse) {
  const CrabSolution s = solve_crab(13.0 * kDeg, kVc, {0.0, 0.0}, kThreshold);
  EXPECT_TRUE(s.usable());
  EXPECT_NEAR(s.heading_rad(), 13.0 * kDeg, 1e-12);
  EXPECT_NEAR(s.ground_speed, kVc, 1e-12);
  EXPECT_NEAR(s.true_airspeed, kVc, 1e-12);
}

TEST(WindTriangle, HeadAndTailWindChangeGroundSpeedOnly) {
  const double w = 25.0 * 1609.344 / 3600.0;
  const double course = 13.0 * kDeg;
  const CrabSolution head = solve_crab(course, kVc, sdk::wind_from(w, 13.0 * kDeg), kThreshold);
  const CrabSolution tail = solve_crab(course, kVc, sdk::wind_from(w, 193.0 * kDeg), kThreshold);
  EXPECT_NEAR(head.ground_speed, kVc - w, 1e-9);
  EXPECT_NEAR(tail.ground_speed, kVc + w, 1e-9);
  EXPECT_NEAR(angle_difference(head.heading_rad(), course), 0.0, 1e-12);
  EXPECT_NEAR(angle_difference(tail.heading_rad(), course), 0.0, 1e-12);
}

TEST(WindTriangle, CrosswindCrabsIntoTheWind) {
  const double w = 30.0;
  // Course due north, wind from the west (air moving east): crab to the left (west of north).
  const CrabSolution s = solve_crab(0.0, kVc, sdk::wind_from(w, 270.0 * kDeg), kThreshold);
  EXPECT_TRUE(s.usable());
  EXPECT_NEAR(s.ground_speed, std::sqrt(kVc * kVc - w * w), 1e-9);
  EXPECT_NEAR(angle_difference(s.heading_rad(), 0.0), -std::asin(w / kVc), 1e-12);
  // Paper eq. 1: sin(χ − ψ) = |V_W|/V_C · sin(φ − χ), φ the direction the wind blows to (90°).
  EXPECT_NEAR(std::sin(0.0 - s.heading_rad()), w / kVc * std::sin(90.0 * kDeg - 0.0), 1e-12);
}

TEST(WindTriangle, NoSolutionWhenCrosswindReachesAirspeed) {
  const CrabSolution s = solve_crab(0.0, kVc, {kVc, 0.0}, kThreshold);
  EXPECT_FALSE(s.solvable);
  EXPECT_FALSE(s.usable());
  const CrabSolution t = solve_crab(0.0, kVc, {kVc * 1.2, 3.0}, kThreshold);
  EXPECT_FALSE(t.solvable);
}

TEST(WindTriangle, ChecksHoldOverARandomSweep) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> course(0.0, 2.0 * std::numbers::pi);
  std::uniform_real_distribution<double> speed(0.0, 1.3 * kVc);
  int usable = 0;
  for (int i = 0; i < 200000; ++i) {
    const double chi = course(rng);
    const sdk::WindVector w = sdk::wind_from(speed(rng), course(rng));
    const CrabSolution s = solve_crab(chi, kVc, w, kThreshold);
    if (!s.usable()) continue;
    ++usable;
    EXPECT_TRUE(s.course_ok && s.airspeed_ok) << i;
    // Independent verification: V_GS = V_T + V_W points along χ, |V_T| = V_C.
    const double gx = s.air_velocity.east + w.east, gy = s.air_velocity.north + w.north;
    ASSERT_NEAR(std::atan2(std::sin(std::atan2(gx, gy) - chi), std::cos(std::atan2(gx, gy) - chi)),
                0.0, 1e-9);
    ASSERT_NEAR(std::hypot(s.air_velocity.east, s.air_velocity.north), kVc, 1e-9 * kVc);
    ASSERT_NEAR(std::hypot(gx, gy), s.ground_speed, 1e-9 * kVc);
    ASSERT_NEAR(angle_difference(bearing_of(s.air_velocity), s.heading_rad()), 0.0, 1e-12);
    ASSERT_GE(s.ground_speed, kThreshold);
  }
  EXPECT_GT(usable, 100000);
}

TEST(WindTriangle, SoftCheckFailsExactlyBelowTheThreshold) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> course(0.0, 2.0 * std::numbers::pi);
  std::uniform_real_distribution<double> speed(0.0, 1.5 * kVc);
  int failures = 0;
  for (int i = 0; i < 50000; ++i) {
    const double chi = course(rng);
    const sdk::WindVector w = sdk::wind_from(speed(rng), course(rng));
    const CrabSolution s = solve_crab(chi, kVc, w, kThreshold);
    const Course c = course_of(chi);
    const double along = w.east * c.east + w.north * c.north;
    const double cross = w.east * c.north - w.north * c.east;
    const bool solvable = std::abs(cross) < kVc;
    const double gs = solvable ? std::sqrt(kVc * kVc - cross * cross) + along : 0.0;
    const bool expected_ok = solvable && gs >= kThreshold;
    ASSERT_EQ(s.usable(), expected_ok) << "gs " << gs;
    if (!expected_ok) ++failures;
  }
  EXPECT_GT(failures, 1000);
}

TEST(WindTriangle, RtaAirVelocity) {
  const Course c = course_of(0.0);
  const EastNorth vt = rta_air_velocity(c, 30.0, {0.0, -10.0});  // 10 m/s headwind
  EXPECT_NEAR(vt.east, 0.0, 1e-12);
  EXPECT_NEAR(vt.north, 40.0, 1e-12);
  EXPECT_NEAR(norm(rta_air_velocity(c, 30.0, {5.0, 0.0})), std::hypot(30.0, 5.0), 1e-12);
}

TEST(WindTriangle, AngleHelpers) {
  EXPECT_NEAR(bearing_of({1.0, 0.0}), 90.0 * kDeg, 1e-12);
  EXPECT_NEAR(bearing_of({0.0, -1.0}), 180.0 * kDeg, 1e-12);
  EXPECT_NEAR(bearing_of({-1.0, 0.0}), 270.0 * kDeg, 1e-12);
  EXPECT_NEAR(angle_difference(1.0 * kDeg, 359.0 * kDeg), 2.0 * kDeg, 1e-12);
  EXPECT_NEAR(angle_difference(359.0 * kDeg, 1.0 * kDeg), -2.0 * kDeg, 1e-12);
}

}  // namespace
}  // namespace vertisim::flight
