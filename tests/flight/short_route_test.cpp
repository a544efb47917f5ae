// Short routes: the truncated profile (flight_profile.hpp, docs/flight-model.md "Short routes").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "basic_wind.hpp"
#include "flight/flight_engine.hpp"
#include "flight/flight_profile.hpp"
#include "flight/flight_table.hpp"
#include "flight/route.hpp"
#include "lift_cruise.hpp"
#include "test_support.hpp"

namespace vertisim::flight {
namespace {

using plugins::CalmWind;
using plugins::ConstantWind;
using plugins::LiftCruiseAircraft;
using test::kDeg;
using test::kFoot;
using test::kMile;
using test::kMph;

// The default profile's distances: 2 × (1100 ft / 5.4 % + 300 ft / 6.1 %) and 2 × 300 ft / 6.1 %.
const double kFullM = 2 * (1100.0 * kFoot / 0.054 + 300.0 * kFoot / 0.061);
const double kShortestM = 2 * (300.0 * kFoot / 0.061);
// Metres of route one metre of cruise-altitude lowering saves (climb and descent at 5.4 %).
const double kPerMetre = 2 / 0.054;

ProfileSpec default_profile() {
  ProfileSpec p;
  p.close_altitude_budget();
  return p;
}

// A route of `metres` on the study's 13° course from Monterey.
Route route_m(double metres) {
  return Route(test::kMonterey, geo::destination(test::kMonterey, 13.0 * kDeg, metres));
}

FlightResult fly_m(double metres, const sdk::WindModel& wind, double origin_elevation = 0.0,
                   double destination_elevation = 0.0) {
  static const LiftCruiseAircraft aircraft;
  const FlightPlan plan(route_m(metres), default_profile(), origin_elevation,
                        destination_elevation);
  return fly(plan, FlightConditions{0.0, 4, 1.0, false}, wind, aircraft);
}

std::string refusal(double metres, const ProfileSpec& p = default_profile()) {
  try {
    const FlightPlan plan(route_m(metres), p);
    ADD_FAILURE() << "a route of " << metres << " m was not refused";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(ShortRoute, DistancesOfTheDefaultProfile) {
  const ProfileSpec p = default_profile();
  EXPECT_NEAR(p.full_profile_distance_m(), kFullM, 1e-9);
  EXPECT_NEAR(p.full_profile_distance_m() / kMile, 9.5789, 1e-4);
  EXPECT_EQ(p.min_route_distance_m(), p.full_profile_distance_m());
  EXPECT_NEAR(p.shortest_route_distance_m(), kShortestM, 1e-9);
  EXPECT_NEAR(p.shortest_route_distance_m() / kMile, 1.8629, 1e-4);
}

TEST(ShortRoute, FitLowersTheCruiseAltitudeByTheShortfall) {
  const ProfileSpec p = default_profile();
  const ProfileFit full = p.fit(kFullM);
  EXPECT_FALSE(full.truncated);
  EXPECT_EQ(full.cruise_lowering_m, 0.0);
  EXPECT_EQ(full.cruise_altitude_agl_m, p.cruise_altitude_agl_m());
  EXPECT_EQ(full.climb_altitude_change_m, p.climb.altitude_change_m);
  EXPECT_EQ(full.descent_altitude_change_m, p.descent.altitude_change_m);
  EXPECT_FALSE(p.fit(80 * kMile).truncated);

  for (const double route : {kFullM - 1.0, 5 * kMile, 2 * kMile, kShortestM + 0.01}) {
    const ProfileFit f = p.fit(route);
    EXPECT_TRUE(f.truncated) << route;
    const double lowering = (kFullM - route) / kPerMetre;
    EXPECT_NEAR(f.cruise_lowering_m, lowering, 1e-9) << route;
    EXPECT_NEAR(f.cruise_altitude_agl_m, 1450 * kFoot - lowering, 1e-9) << route;
    // The same altitude comes off the climb and the descent.
    EXPECT_NEAR(f.climb_altitude_change_m, 1100 * kFoot - lowering, 1e-9) << route;
    EXPECT_NEAR(f.descent_altitude_change_m, 1100 * kFoot - lowering, 1e-9) << route;
    EXPECT_EQ(f.full_distance_m, full.full_distance_m);
    EXPECT_NEAR(f.shortest_distance_m, kShortestM, 1e-9);
    // The non-cruise phases now span the route exactly.
    EXPECT_NEAR(2 * 300 * kFoot / 0.061 + f.climb_altitude_change_m / 0.054 +
                    f.descent_altitude_change_m / 0.054,
                route, 1e-6);
  }
  // At the limit the climb and descent vanish: cruise on top of the transitions, 350 ft AGL.
  const ProfileFit limit = p.fit(kShortestM);
  EXPECT_TRUE(limit.truncated);
  EXPECT_NEAR(limit.cruise_altitude_agl_m, 350 * kFoot, 1e-6);
  EXPECT_NEAR(limit.climb_altitude_change_m, 0.0, 1e-6);
  EXPECT_THROW(p.fit(kShortestM - 0.01), std::invalid_argument);
  EXPECT_THROW(p.fit(-1.0), std::invalid_argument);
}

TEST(ShortRoute, FitWithUnequalTransitionsAndElevations) {
  // A climb transition of 250 ft and a descent transition of 300 ft: the climb changes 50 ft
  // more than the descent, so at the limit the cruise lies on top of the descent transition
  // and 50 ft of climb remain.
  ProfileSpec p = default_profile();
  p.climb_transition.altitude_change_m = 250 * kFoot;
  p.climb.altitude_change_m = 1150 * kFoot;
  p.close_altitude_budget();
  p.validate();
  const double shortest = 250 * kFoot / 0.061 + 300 * kFoot / 0.061 + 50 * kFoot / 0.054;
  EXPECT_NEAR(p.shortest_route_distance_m(), shortest, 1e-9);
  const ProfileFit limit = p.fit(shortest);
  EXPECT_NEAR(limit.cruise_altitude_agl_m, 350 * kFoot, 1e-6);
  EXPECT_NEAR(limit.climb_altitude_change_m, 50 * kFoot, 1e-6);
  EXPECT_NEAR(limit.descent_altitude_change_m, 0.0, 1e-6);

  // The destination 100 m above the origin: the climb absorbs it, in full and truncated.
  const ProfileSpec d = default_profile();
  const ProfileFit up = d.fit(5 * kMile, 100.0, 0.0);
  EXPECT_TRUE(up.truncated);
  EXPECT_NEAR(up.full_distance_m, kFullM + 100.0 / 0.054, 1e-9);
  EXPECT_NEAR(up.climb_altitude_change_m - up.descent_altitude_change_m, 100.0, 1e-9);
  EXPECT_NEAR(up.shortest_distance_m, kShortestM + 100.0 / 0.054, 1e-9);
  EXPECT_NEAR(up.cruise_lowering_m, (up.full_distance_m - 5 * kMile) / kPerMetre, 1e-9);
}

TEST(ShortRoute, JustAboveTheBoundaryFliesTheFullProfileUnchanged) {
  const CalmWind calm;
  // Values recorded (hex) before short routes could be flown; the flight is unchanged.
  struct Golden {
    double miles, duration_s, energy_j;
  };
  for (const Golden& g : {Golden{9.5795, 0x1.6e770cc77ef48p+8, 0x1.2b6eb1f0d6521p+26},
                          Golden{9.6, 0x1.6ef5007dc4ac8p+8, 0x1.2ba0c2a2473ap+26},
                          Golden{9.7, 0x1.715b66e42af28p+8, 0x1.2c94fa980521ap+26},
                          Golden{12.0, 0x1.a88e9a175e47p+8, 0x1.428622eb52882p+26}}) {
    const FlightResult r = fly_m(g.miles * kMile, calm);
    EXPECT_FALSE(r.truncated) << g.miles;
    EXPECT_EQ(r.cruise_altitude_agl_m, 1450 * kFoot) << g.miles;
    EXPECT_EQ(r.cruise_altitude_m, 1450 * kFoot) << g.miles;
    EXPECT_NEAR(r.duration_s, g.duration_s, 1e-12 * g.duration_s) << g.miles;
    EXPECT_NEAR(r.energy_j, g.energy_j, 1e-12 * g.energy_j) << g.miles;
  }
  const FlightPlan plan(route_m(kFullM + 0.01), default_profile());
  EXPECT_FALSE(plan.truncated());
  EXPECT_EQ(plan.phase_altitude_change_m(FlightPhase::climb), 1100 * kFoot);
  EXPECT_EQ(plan.phase_duration_s(FlightPhase::climb), 1100 * kFoot / (550 * kFoot / 60));
}

TEST(ShortRoute, JustBelowTheBoundaryFliesTruncatedSlightlyLower) {
  const ProfileSpec p = default_profile();
  const FlightPlan plan(route_m(kFullM - 10.0), p);
  ASSERT_TRUE(plan.truncated());
  const double lowering = 10.0 / kPerMetre;  // 0.27 m
  EXPECT_NEAR(plan.cruise_altitude_agl_m(), 1450 * kFoot - lowering, 1e-9);
  EXPECT_NEAR(plan.cruise_altitude_m(), 1450 * kFoot - lowering, 1e-9);
  EXPECT_LT(plan.cruise_altitude_agl_m(), 1450 * kFoot);
  EXPECT_GT(plan.cruise_altitude_agl_m(), 1449 * kFoot);
  EXPECT_NEAR(plan.phase_altitude_change_m(FlightPhase::climb), 1100 * kFoot - lowering, 1e-9);
  EXPECT_NEAR(plan.phase_altitude_change_m(FlightPhase::descent), -(1100 * kFoot - lowering), 1e-9);
  EXPECT_NEAR(plan.phase_distance_m(FlightPhase::cruise), 0.0, 1e-6);
  // Hover and transitions are the vertiport procedure's: whole.
  EXPECT_EQ(plan.phase_duration_s(FlightPhase::hover_climb), 10.0);
  EXPECT_NEAR(plan.phase_duration_s(FlightPhase::climb_transition), 60.0, 1e-12);
  EXPECT_NEAR(plan.phase_duration_s(FlightPhase::descent_transition), 60.0, 1e-12);
  EXPECT_EQ(plan.phase_altitude_change_m(FlightPhase::climb_transition), 300 * kFoot);
  // Every segment keeps its phase's vertical speed and ground speed (so powers stay physical).
  for (const PlanSegment& s : plan.segments()) {
    if (s.phase == FlightPhase::cruise) continue;
    const PhaseSpec& ph = p.phase(s.phase);
    EXPECT_NEAR(std::abs(s.vertical_speed_mps), ph.vertical_speed_mps, 1e-9)
        << sdk::to_string(s.phase);
    if (s.length_m > 0.0) {
      EXPECT_NEAR(s.ground_speed_mps, ph.horizontal_speed_mps(), 1e-9) << sdk::to_string(s.phase);
    }
  }
  const FlightResult r = fly(plan, FlightConditions{}, CalmWind{}, LiftCruiseAircraft{});
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.cruise_altitude_agl_m, plan.cruise_altitude_agl_m());
  EXPECT_EQ(r.cruise_segments, 0u);
}

TEST(ShortRoute, DurationAndEnergyContinuousAcrossTheBoundary) {
  const CalmWind calm;
  const FlightResult at = fly_m(kFullM, calm);
  EXPECT_FALSE(at.truncated);
  for (const double eps : {1.0, 0.1, 0.01}) {
    const FlightResult above = fly_m(kFullM + eps, calm);
    const FlightResult below = fly_m(kFullM - eps, calm);
    EXPECT_FALSE(above.truncated);
    EXPECT_TRUE(below.truncated);
    // The jump shrinks with eps: under 0.03 s and 5 kJ per metre of route (the slopes are about
    // 0.015 / 0.018 s per metre and 1.6 / 2.6 kJ per metre on either side).
    EXPECT_GT(above.duration_s, below.duration_s) << eps;
    EXPECT_GT(above.energy_j, below.energy_j) << eps;
    EXPECT_LT(above.duration_s - below.duration_s, 0.03 * 2 * eps) << eps;
    EXPECT_LT(above.energy_j - below.energy_j, 5e3 * 2 * eps) << eps;
    EXPECT_NEAR(below.duration_s, at.duration_s, 0.03 * eps) << eps;
    EXPECT_NEAR(below.energy_j, at.energy_j, 5e3 * eps) << eps;
  }
}

TEST(ShortRoute, FiveMilesAndTheUrbanRouteFly) {
  const CalmWind calm;
  const ProfileSpec p = default_profile();
  for (const double miles : {5.0, 8.9}) {
    const FlightPlan plan(route_m(miles * kMile), p);
    ASSERT_TRUE(plan.truncated()) << miles;
    const double lowering = (kFullM - miles * kMile) / kPerMetre;
    const double climb = 1100 * kFoot - lowering;
    EXPECT_NEAR(plan.cruise_altitude_agl_m(), 1450 * kFoot - lowering, 1e-9);
    const FlightResult r = fly(plan, FlightConditions{}, calm, LiftCruiseAircraft{});
    EXPECT_TRUE(r.truncated);
    // The durations follow from the shortened climb and descent at their vertical speeds.
    EXPECT_NEAR(r.duration_s,
                10 + 60 + climb / (550 * kFoot / 60) + climb / (620 * kFoot / 60) + 60 + 10, 1e-9)
        << miles;
    EXPECT_NEAR(r.distance_m, miles * kMile, 1e-6);
    double length = 0.0;
    for (const PhaseResult& ph : r.phases) length += ph.distance_m;
    EXPECT_NEAR(length, miles * kMile, 1e-6);
    EXPECT_GT(r.energy_j, 0.0);
    EXPECT_EQ(r.phase(FlightPhase::cruise).duration_s, 0.0);
    EXPECT_EQ(r.check_failures, 0u);
    EXPECT_FALSE(r.below_reserve);
  }
  // 5 mi: cruise at 797 ft AGL, 3.87 min, 16.60 kWh.
  const FlightResult five = fly_m(5 * kMile, calm);
  EXPECT_NEAR(five.cruise_altitude_agl_m / kFoot, 797.2, 0.1);
  EXPECT_NEAR(five.duration_s, 232.07, 0.01);
  EXPECT_NEAR(five.energy_j / 3.6e6, 16.60, 0.01);
}

TEST(ShortRoute, BelowTheShortestRouteIsRefusedNamingTheMinimum) {
  const std::string what = refusal(1.5 * kMile);
  EXPECT_NE(what.find("too short"), std::string::npos) << what;
  EXPECT_NE(what.find("1.50 mi"), std::string::npos) << what;
  EXPECT_NE(what.find("shortest flyable route is 1.86 mi"), std::string::npos) << what;
  EXPECT_NE(what.find("9.58 mi"), std::string::npos) << what;
  refusal(kShortestM - 0.01);
  // The limit itself flies: no climb or descent, on top of the transitions.
  const FlightPlan plan(route_m(kShortestM + 1e-7), default_profile());
  EXPECT_TRUE(plan.truncated());
  EXPECT_NEAR(plan.cruise_altitude_agl_m(), 350 * kFoot, 1e-6);
  const FlightResult r = fly(plan, FlightConditions{}, CalmWind{}, LiftCruiseAircraft{});
  EXPECT_NEAR(r.duration_s, 10 + 60 + 60 + 10, 1e-6);
  EXPECT_GT(r.energy_j, 0.0);
}

TEST(ShortRoute, EnergyAndTimePositiveAndMonotoneFrom5To12Miles) {
  const CalmWind calm;
  double previous_t = 0.0, previous_e = 0.0;
  int truncated = 0;
  for (int tenth = 50; tenth <= 120; ++tenth) {
    const FlightResult r = fly_m(tenth / 10.0 * kMile, calm);
    truncated += r.truncated ? 1 : 0;
    EXPECT_EQ(r.truncated, tenth / 10.0 * kMile < kFullM) << tenth;
    EXPECT_GT(r.duration_s, previous_t) << tenth;
    EXPECT_GT(r.energy_j, previous_e) << tenth;
    previous_t = r.duration_s;
    previous_e = r.energy_j;
  }
  EXPECT_EQ(truncated, 46);  // 5.0 .. 9.5 mi
}

TEST(ShortRoute, HeadAndTailWindOnATruncatedRoute) {
  const CalmWind calm;
  const ConstantWind head(25.5 * kMph, 13.0 * kDeg), tail(25.5 * kMph, 193.0 * kDeg);
  for (const double miles : {5.0, 8.9}) {
    const FlightResult c = fly_m(miles * kMile, calm);
    const FlightResult h = fly_m(miles * kMile, head);
    const FlightResult t = fly_m(miles * kMile, tail);
    ASSERT_TRUE(c.truncated && h.truncated && t.truncated);
    // No cruise: every phase has its fixed ground speed, so the durations do not change ...
    EXPECT_NEAR(h.duration_s, c.duration_s, 1e-9);
    EXPECT_NEAR(t.duration_s, c.duration_s, 1e-9);
    // ... and, as on the full profile's climb and descent, a tailwind lowers the airspeed of
    // those phases and raises their induced power; a headwind does the opposite.
    EXPECT_LT(h.energy_j, c.energy_j) << miles;
    EXPECT_GT(t.energy_j, c.energy_j) << miles;
    for (FlightPhase ph :
         {FlightPhase::climb_transition, FlightPhase::climb, FlightPhase::descent_transition}) {
      EXPECT_LT(h.phase(ph).energy_j, c.phase(ph).energy_j) << sdk::to_string(ph);
      EXPECT_GT(t.phase(ph).energy_j, c.phase(ph).energy_j) << sdk::to_string(ph);
      EXPECT_NEAR(h.phase(ph).mean_tas_mps - c.phase(ph).mean_tas_mps, 25.5 * kMph, 0.5);
    }
  }
  // The same direction as the full profile's non-cruise phases just above the boundary.
  const FlightResult c = fly_m(kFullM + 1.0, calm), t = fly_m(kFullM + 1.0, tail);
  const FlightResult c5 = fly_m(kFullM - 1.0, calm), t5 = fly_m(kFullM - 1.0, tail);
  EXPECT_NEAR(t5.energy_j - c5.energy_j, t.energy_j - c.energy_j, 0.01 * (t.energy_j - c.energy_j));
}

TEST(ShortRoute, TruncatedPlanWithElevationsClosesTheBudget) {
  // Destination 100 m above the origin, 5 mi apart.
  const FlightPlan plan(route_m(5 * kMile), default_profile(), 0.0, 100.0);
  ASSERT_TRUE(plan.truncated());
  const ProfileFit& f = plan.fit();
  EXPECT_NEAR(plan.cruise_altitude_m(), 100.0 + f.cruise_altitude_agl_m, 1e-9);
  EXPECT_NEAR(plan.phase_altitude_change_m(FlightPhase::climb), f.climb_altitude_change_m, 1e-12);
  EXPECT_NEAR(plan.phase_altitude_change_m(FlightPhase::descent), -f.descent_altitude_change_m,
              1e-12);
  EXPECT_NEAR(f.climb_altitude_change_m - f.descent_altitude_change_m, 100.0, 1e-9);
  // Up: hover fix + climb transition + climb = cruise; down: the same, 100 m less.
  EXPECT_NEAR(350 * kFoot + f.climb_altitude_change_m, plan.cruise_altitude_m(), 1e-9);
  EXPECT_NEAR(350 * kFoot + f.descent_altitude_change_m, plan.cruise_altitude_m() - 100.0, 1e-9);
  double length = 0.0, top = 0.0;
  for (const PlanSegment& s : plan.segments()) {
    length += s.length_m;
    top = std::max(top, s.end_altitude_m);
  }
  EXPECT_NEAR(length, 5 * kMile, 1e-6);
  EXPECT_NEAR(top, plan.cruise_altitude_m(), 1e-9);
  EXPECT_NEAR(plan.segments().back().end_altitude_m, 100.0, 1e-9);
  const FlightResult r = fly(plan, FlightConditions{}, CalmWind{}, LiftCruiseAircraft{});
  EXPECT_TRUE(r.truncated);
  EXPECT_GT(r.energy_j, fly_m(5 * kMile, CalmWind{}).energy_j);  // climbs 100 m more
}

TEST(ShortRoute, FlightTableFliesShortRoutes) {
  FlightTableSpec s;
  s.routes.push_back({{"A", test::kMonterey, 0.0}, {"B5", test::study_b(5), 0.0}});
  s.departure_times_s = hourly_departures(0.0, 3 * 3600.0);
  const ConstantWind wind(20 * kMph, 226 * kDeg);
  const FlightTable table = compute_flight_table(s, wind, LiftCruiseAircraft{}, default_profile());
  ASSERT_EQ(table.routes.size(), 2u);
  EXPECT_NEAR(table.routes[0].distance_m, 5 * kMile, 1e-6);
  ASSERT_EQ(table.rows.size(), 6u);
  for (const FlightTableRow& row : table.rows) {
    EXPECT_GT(row.duration_s, 0.0);
    EXPECT_GT(row.energy_j, 0.0);
  }
}

}  // namespace
}  // namespace vertisim::flight
