#include "flight/flight_engine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

#include "basic_wind.hpp"
#include "flight/flight_table.hpp"
#include "lift_cruise.hpp"
#include "test_support.hpp"

namespace vertisim::flight {
namespace {

using plugins::CalmWind;
using plugins::ConstantWind;
using plugins::LiftCruiseAircraft;
using test::kDeg;
using test::kMile;
using test::kMph;

constexpr double kVc = 150.0 * kMph;

// A wind given by a function, for tests of where and when the engine samples.
class FunctionWind final : public sdk::WindModel {
 public:
  explicit FunctionWind(std::function<sdk::WindVector(const sdk::WindQuery&)> f)
      : f_(std::move(f)) {}
  sdk::WindVector wind(const sdk::WindQuery& q) const override { return f_(q); }

 private:
  std::function<sdk::WindVector(const sdk::WindQuery&)> f_;
};

ProfileSpec default_profile() {
  ProfileSpec p;
  p.close_altitude_budget();
  return p;
}

FlightResult fly_miles(double miles, const sdk::WindModel& wind,
                       const ProfileSpec& p = default_profile(), bool reverse = false,
                       int passengers = 4) {
  static const LiftCruiseAircraft aircraft;
  FlightRequest r;
  r.origin = test::kMonterey;
  r.destination = test::study_b(miles);
  if (reverse) std::swap(r.origin, r.destination);
  r.passengers = passengers;
  return fly(r, wind, aircraft, p);
}

double non_cruise(const FlightResult& r, double PhaseResult::*field) {
  double sum = 0.0;
  for (const PhaseResult& p : r.phases) {
    if (p.phase != FlightPhase::cruise) sum += p.*field;
  }
  return sum;
}

TEST(FlightEngine, ZeroWindThereEqualsBack) {
  const CalmWind calm;
  for (double miles : {20.0, 80.0, 150.0}) {
    const FlightResult ab = fly_miles(miles, calm);
    const FlightResult ba = fly_miles(miles, calm, default_profile(), true);
    EXPECT_NEAR(ab.duration_s, ba.duration_s, 1e-9 * ab.duration_s) << miles;
    EXPECT_NEAR(ab.energy_j, ba.energy_j, 1e-9 * ab.energy_j) << miles;
    for (std::size_t i = 0; i < kPhaseCount; ++i) {
      EXPECT_NEAR(ab.phases[i].energy_j, ba.phases[i].energy_j, 1e-6 * ab.energy_j);
      EXPECT_NEAR(ab.phases[i].duration_s, ba.phases[i].duration_s, 1e-9 * ab.duration_s);
    }
    EXPECT_EQ(ab.rta_fallbacks, 0u);
    EXPECT_EQ(ab.check_failures, 0u);
  }
}

TEST(FlightEngine, TimeAndEnergyGrowLinearlyWithCruiseDistance) {
  const CalmWind calm;
  const LiftCruiseAircraft aircraft;
  sdk::PowerQuery q;
  q.phase = FlightPhase::cruise;
  q.mass_kg = 2182.0;
  q.true_airspeed_mps = kVc;
  const double cruise_power = aircraft.power_w(q);
  double previous_t = 0.0, previous_e = 0.0;
  for (double miles = 20.0; miles <= 150.0; miles += 10.0) {
    const FlightResult r = fly_miles(miles, calm);
    if (miles > 20.0) {
      // 10 more miles of cruise: 10 mi / V_C more time, P_cruise × that more energy.
      EXPECT_NEAR(r.duration_s - previous_t, 10 * kMile / kVc, 1e-6) << miles;
      EXPECT_NEAR(r.energy_j - previous_e, cruise_power * 10 * kMile / kVc, 1e-3) << miles;
    }
    EXPECT_GT(r.duration_s, previous_t);
    EXPECT_GT(r.energy_j, previous_e);
    previous_t = r.duration_s;
    previous_e = r.energy_j;
    // The non-cruise phases are the same at every distance.
    EXPECT_NEAR(non_cruise(r, &PhaseResult::duration_s),
                10 + 60 + 120 + 1100.0 / 620 * 60 + 60 + 10, 1e-9);
  }
}

TEST(FlightEngine, HeadAndTailWindChangeCruiseGroundSpeedAndEnergy) {
  const CalmWind calm;
  const FlightResult still = fly_miles(80.0, calm);
  const PhaseResult& c0 = still.phase(FlightPhase::cruise);
  EXPECT_NEAR(c0.mean_ground_speed_mps, kVc, 1e-9);
  EXPECT_NEAR(c0.mean_tas_mps, kVc, 1e-9);
  for (double w_mph : {10.0, 25.5, 50.0}) {
    const double w = w_mph * kMph;
    const ConstantWind head(w, 13.0 * kDeg), tail(w, 193.0 * kDeg);
    const FlightResult h = fly_miles(80.0, head), t = fly_miles(80.0, tail);
    const PhaseResult& ch = h.phase(FlightPhase::cruise);
    const PhaseResult& ct = t.phase(FlightPhase::cruise);
    // The great circle's course turns by ~0.2° over 80 miles: along-track wind w·cos(≤0.2°).
    EXPECT_NEAR(ch.mean_ground_speed_mps, kVc - w, 2e-3) << w_mph;
    EXPECT_NEAR(ct.mean_ground_speed_mps, kVc + w, 2e-3) << w_mph;
    EXPECT_NEAR(ch.mean_tas_mps, kVc, 1e-9);
    EXPECT_NEAR(ct.mean_tas_mps, kVc, 1e-9);
    // Cruise power unchanged by wind; cruise energy ∝ 1 / ground speed.
    EXPECT_NEAR(ch.mean_power_w, c0.mean_power_w, 1e-6);
    EXPECT_NEAR(ch.energy_j / c0.energy_j, kVc / (kVc - w), 1e-4);
    EXPECT_NEAR(ct.energy_j / c0.energy_j, kVc / (kVc + w), 1e-4);
    EXPECT_GT(h.energy_j, still.energy_j);
    EXPECT_LT(t.energy_j, still.energy_j);
    EXPECT_GT(h.duration_s, still.duration_s);
    EXPECT_LT(t.duration_s, still.duration_s);
    EXPECT_EQ(h.rta_fallbacks, 0u);
    EXPECT_EQ(h.check_failures + t.check_failures, 0u);
  }
}

TEST(FlightEngine, DirectionConventionOnThe13DegreeCourse) {
  const double w = 20.0 * kMph;
  // Wind FROM 13° blows against an aircraft flying 13°; FROM 193° pushes it.
  const FlightResult from13 = fly_miles(80.0, ConstantWind(w, 13.0 * kDeg));
  const FlightResult from193 = fly_miles(80.0, ConstantWind(w, 193.0 * kDeg));
  EXPECT_NEAR(from13.phase(FlightPhase::cruise).mean_ground_speed_mps, kVc - w, 2e-3);
  EXPECT_NEAR(from193.phase(FlightPhase::cruise).mean_ground_speed_mps, kVc + w, 2e-3);
  // And the other way round on the way back (course 193°).
  const FlightResult back13 =
      fly_miles(80.0, ConstantWind(w, 13.0 * kDeg), default_profile(), true);
  EXPECT_NEAR(back13.phase(FlightPhase::cruise).mean_ground_speed_mps, kVc + w, 2e-3);
  // The paper's prevailing wind from 226° is mostly a tailwind A→B.
  const FlightResult sw = fly_miles(80.0, ConstantWind(w, 226.0 * kDeg));
  EXPECT_GT(sw.phase(FlightPhase::cruise).mean_ground_speed_mps, kVc);
}

TEST(FlightEngine, PureCrosswind) {
  // Along a meridian the great-circle course is constant (0°), so a wind from 90° or 270° is a
  // pure crosswind on every segment.
  const LiftCruiseAircraft aircraft;
  FlightRequest r;
  r.origin = {0.0, 10.0};
  r.destination = geo::destination(r.origin, 0.0, 80 * kMile);
  for (double w_mph : {10.0, 40.0, 100.0}) {
    const double w = w_mph * kMph;
    for (double from : {90.0, 270.0}) {
      const FlightResult f = fly(r, ConstantWind(w, from * kDeg), aircraft, default_profile());
      EXPECT_NEAR(f.phase(FlightPhase::cruise).mean_ground_speed_mps, std::sqrt(kVc * kVc - w * w),
                  1e-9)
          << w_mph << " from " << from;
      EXPECT_NEAR(f.phase(FlightPhase::cruise).mean_tas_mps, kVc, 1e-9);
      EXPECT_EQ(f.rta_fallbacks, 0u);
    }
  }
  // Head/tail wind on the meridian: exactly V_C ∓ w.
  const double w = 30 * kMph;
  EXPECT_NEAR(fly(r, ConstantWind(w, 0.0), aircraft, default_profile())
                  .phase(FlightPhase::cruise)
                  .mean_ground_speed_mps,
              kVc - w, 1e-9);
  EXPECT_NEAR(fly(r, ConstantWind(w, 180 * kDeg), aircraft, default_profile())
                  .phase(FlightPhase::cruise)
                  .mean_ground_speed_mps,
              kVc + w, 1e-9);
}

TEST(FlightEngine, NonCruiseDurationsUnchangedByWindTheirEnergyChanged) {
  const FlightResult still = fly_miles(80.0, CalmWind());
  const FlightResult windy = fly_miles(80.0, ConstantWind(30.0 * kMph, 226.0 * kDeg));
  for (std::size_t i = 0; i < kPhaseCount; ++i) {
    const PhaseResult &a = still.phases[i], &b = windy.phases[i];
    if (a.phase == FlightPhase::cruise) continue;
    EXPECT_NEAR(a.duration_s, b.duration_s, 1e-9) << to_string(a.phase);
    EXPECT_NEAR(a.distance_m, b.distance_m, 1e-9) << to_string(a.phase);
    EXPECT_NEAR(a.mean_ground_speed_mps, b.mean_ground_speed_mps, 1e-9);
    if (a.phase == FlightPhase::hover_climb || a.phase == FlightPhase::hover_descent) {
      // Hover power does not depend on airspeed.
      EXPECT_NEAR(a.energy_j, b.energy_j, 1e-6);
    } else {
      EXPECT_GT(std::abs(a.energy_j - b.energy_j), 1e4) << to_string(a.phase);
      EXPECT_NE(a.mean_tas_mps, b.mean_tas_mps);
    }
  }
}

TEST(FlightEngine, RtaFallbackExactlyWhenTheSoftCheckFails) {
  ProfileSpec p = default_profile();
  p.min_cruise_ground_speed_mps = 50.0 * kMph;
  const double course_tolerance = 0.05 * kMph;  // great-circle course drift (see above)
  // Headwinds leaving ground speeds just above / below the threshold.
  const FlightResult above = fly_miles(
      80.0, ConstantWind(kVc - p.min_cruise_ground_speed_mps - course_tolerance, 13 * kDeg), p);
  EXPECT_EQ(above.rta_fallbacks, 0u);
  const FlightResult below = fly_miles(
      80.0, ConstantWind(kVc - p.min_cruise_ground_speed_mps + course_tolerance, 13 * kDeg), p);
  EXPECT_EQ(below.rta_fallbacks, below.cruise_segments);
  EXPECT_GT(below.cruise_segments, 60u);
  // RTA: planned ground speed V_C along the course, V_T = V_GS − V_W.
  const double w = kVc - p.min_cruise_ground_speed_mps + course_tolerance;
  const PhaseResult& c = below.phase(FlightPhase::cruise);
  EXPECT_NEAR(c.mean_ground_speed_mps, kVc, 1e-9);
  EXPECT_NEAR(c.mean_tas_mps, kVc + w, 1e-3);
  // No heading holds the course (crosswind ≥ V_C): RTA too.
  const FlightResult gale = fly_miles(80.0, ConstantWind(1.1 * kVc, 103 * kDeg), p);
  EXPECT_EQ(gale.rta_fallbacks, gale.cruise_segments);
  EXPECT_EQ(gale.check_failures, 0u);
  // A configured RTA ground speed is used.
  p.cruise_rta_ground_speed_mps = 100 * kMph;
  const FlightResult slow = fly_miles(80.0, ConstantWind(w, 13 * kDeg), p);
  EXPECT_NEAR(slow.phase(FlightPhase::cruise).mean_ground_speed_mps, 100 * kMph, 1e-9);
}

TEST(FlightEngine, WindIsSampledWhereAndWhenTheAircraftIs) {
  // Calm until t = 1200 s, then a 30 mph headwind on the 13° course.
  const double change = 1200.0;
  const FunctionWind wind([&](const sdk::WindQuery& q) {
    return q.time_s < change ? sdk::WindVector{} : sdk::wind_from(30 * kMph, 13 * kDeg);
  });
  const FlightResult calm = fly_miles(80.0, CalmWind());
  const FlightResult head = fly_miles(80.0, ConstantWind(30 * kMph, 13 * kDeg));
  const FlightResult mixed = fly_miles(80.0, wind);
  EXPECT_GT(mixed.duration_s, calm.duration_s);
  EXPECT_LT(mixed.duration_s, head.duration_s);
  // Departing after the change is the headwind flight.
  static const LiftCruiseAircraft aircraft;
  FlightRequest late;
  late.origin = test::kMonterey;
  late.destination = test::study_b(80);
  late.departure_time_s = 2000.0;
  const FlightResult r = fly(late, wind, aircraft, default_profile());
  EXPECT_NEAR(r.duration_s, head.duration_s, 1e-9);
  EXPECT_NEAR(r.arrival_time_s(), 2000.0 + head.duration_s, 1e-9);

  // Altitude: sampled at cruise altitude in cruise (wind only above 1000 ft).
  const FunctionWind aloft([](const sdk::WindQuery& q) {
    return q.altitude_m > 1000 * 0.3048 ? sdk::wind_from(30 * kMph, 13 * kDeg) : sdk::WindVector{};
  });
  const FlightResult a = fly_miles(80.0, aloft);
  EXPECT_NEAR(a.phase(FlightPhase::cruise).duration_s, head.phase(FlightPhase::cruise).duration_s,
              1e-9);
  EXPECT_NEAR(a.phase(FlightPhase::hover_climb).mean_tas_mps, 300 * 0.3048 / 60, 1e-12);
}

TEST(FlightEngine, TrajectoryPointsPerSegment) {
  static const LiftCruiseAircraft aircraft;
  FlightRequest req;
  req.origin = test::kMonterey;
  req.destination = test::study_b(30);
  req.departure_time_s = 100.0;
  req.initial_soc = 0.9;
  req.want_trajectory = true;
  const ProfileSpec p = default_profile();
  const FlightPlan plan(Route(req.origin, req.destination), p);
  const FlightResult r = fly(plan, req.conditions(), ConstantWind(10, 200 * kDeg), aircraft);
  ASSERT_EQ(r.trajectory.size(), plan.segments().size() + 1);
  EXPECT_EQ(r.trajectory.front().time_s, 100.0);
  EXPECT_EQ(r.trajectory.front().soc, 0.9);
  EXPECT_NEAR(r.trajectory.back().time_s, 100.0 + r.duration_s, 1e-9);
  EXPECT_NEAR(r.trajectory.back().soc, r.final_soc, 1e-12);
  EXPECT_NEAR(r.trajectory.back().lat_deg, req.destination.lat_deg, 1e-12);
  EXPECT_NEAR(r.trajectory.back().altitude_m, 0.0, 1e-9);
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) {
    EXPECT_GT(r.trajectory[i].time_s, r.trajectory[i - 1].time_s);
    EXPECT_LT(r.trajectory[i].soc, r.trajectory[i - 1].soc);
  }
  double top = 0.0;
  for (const auto& t : r.trajectory) top = std::max(top, t.altitude_m);
  EXPECT_NEAR(top, 1450 * 0.3048, 1e-9);
  EXPECT_NEAR(r.final_soc, 0.9 - r.energy_j / (160 * 3.6e6), 1e-12);
}

TEST(FlightEngine, PassengersAndConditions) {
  const CalmWind calm;
  const FlightResult full = fly_miles(80.0, calm, default_profile(), false, 4);
  const FlightResult empty = fly_miles(80.0, calm, default_profile(), false, 0);
  EXPECT_NEAR(full.mass_kg, 2182.0, 1e-12);
  EXPECT_NEAR(empty.mass_kg, 1782.0, 1e-12);
  EXPECT_LT(empty.energy_j, full.energy_j);
  EXPECT_NEAR(empty.duration_s, full.duration_s, 1e-9);
  EXPECT_THROW(fly_miles(80.0, calm, default_profile(), false, 5), std::invalid_argument);
  EXPECT_THROW(fly_miles(80.0, calm, default_profile(), false, -1), std::invalid_argument);
  // Shorter than even the truncated profile (1.86 mi); 5 mi flies it (short_route_test.cpp).
  EXPECT_THROW(fly_miles(1.5, calm), std::invalid_argument);
}

// The sanity targets, and the figures of the report.
TEST(FlightEngine, PaperSanityTargets) {
  const CalmWind calm;
  const FlightResult r80 = fly_miles(80.0, calm);
  EXPECT_GT(r80.duration_s, 25 * 60.0);
  EXPECT_LT(r80.duration_s, 43 * 60.0);
  // A zero-wind round trip fits one charge (160 kWh, 20 % reserve: 128 kWh usable) up to
  // about 70 miles.
  const double usable = 0.8 * 160 * 3.6e6;
  EXPECT_LT(2 * fly_miles(65.0, calm).energy_j, usable);
  EXPECT_GT(2 * fly_miles(75.0, calm).energy_j, usable);
  // Strong headwinds cost up to ~40 % more energy: about +24 % at 41 mph (mean + 1σ of the
  // paper's wind) and +40 % at 55 mph (mean + 2σ) on the nose.
  const double w = (25.5 + 2 * 15.5) * kMph;
  const FlightResult head = fly_miles(80.0, ConstantWind(w, 13.0 * kDeg));
  const double extra = head.energy_j / r80.energy_j - 1.0;
  EXPECT_GT(extra, 0.35);
  EXPECT_LT(extra, 0.50);
  const double extra1 =
      fly_miles(80.0, ConstantWind((25.5 + 15.5) * kMph, 13.0 * kDeg)).energy_j / r80.energy_j - 1;
  EXPECT_GT(extra1, 0.20);
  EXPECT_LT(extra1, extra);

  const ConstantWind head25(25.5 * kMph, 13 * kDeg), tail25(25.5 * kMph, 193 * kDeg);
  for (const auto& [name, result] : {std::pair<const char*, FlightResult>{"zero wind", r80},
                                     {"25.5 mph headwind", fly_miles(80.0, head25)},
                                     {"25.5 mph tailwind", fly_miles(80.0, tail25)}}) {
    std::cout << "80 mi, " << name << ": " << result.duration_s / 60 << " min, "
              << result.energy_j / 3.6e6 << " kWh\n";
    write_phase_table_csv(result, std::cout);
  }
  for (double miles : {20.0, 60.0, 70.0, 80.0, 150.0}) {
    const FlightResult r = fly_miles(miles, calm);
    std::cout << miles << " mi zero wind: " << r.duration_s / 60 << " min, " << r.energy_j / 3.6e6
              << " kWh, round trip " << 2 * r.energy_j / 3.6e6 << " kWh\n";
  }
  std::cout << "headwind " << w / kMph << " mph: +" << 100 * extra << " % energy; 41 mph: +"
            << 100 * extra1 << " %\n";
}

}  // namespace
}  // namespace vertisim::flight
