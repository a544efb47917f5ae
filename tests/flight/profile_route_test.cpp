#include <gtest/gtest.h>

#include <cmath>

#include "flight/flight_engine.hpp"
#include "flight/flight_profile.hpp"
#include "flight/route.hpp"
#include "test_support.hpp"

namespace vertisim::flight {
namespace {

using test::kFoot;
using test::map;
using test::scalar;

TEST(Profile, DefaultsDeriveDurationsFromRateSlopeAndAltitude) {
  ProfileSpec p;
  p.close_altitude_budget();
  p.validate();
  EXPECT_NEAR(p.hover_climb.duration_s(), 10.0, 1e-12);
  EXPECT_NEAR(p.climb_transition.duration_s(), 60.0, 1e-12);
  EXPECT_NEAR(p.climb.duration_s(), 120.0, 1e-12);
  EXPECT_NEAR(p.cruise_altitude_agl_m(), 1450.0 * kFoot, 1e-9);
  // The descent closes the budget: 1450 − 300 − 50 = 1100 ft at 620 ft/min.
  EXPECT_NEAR(p.descent.altitude_change_m, 1100.0 * kFoot, 1e-9);
  EXPECT_NEAR(p.descent.duration_s(), 1100.0 / 620.0 * 60.0, 1e-9);
  EXPECT_NEAR(p.descent_transition.duration_s(), 60.0, 1e-12);
  EXPECT_NEAR(p.hover_descent.duration_s(), 10.0, 1e-12);
  // V_h = D_h / (D_v / V_v) = V_v / slope.
  EXPECT_NEAR(p.climb.horizontal_speed_mps(), 550.0 * kFoot / 60.0 / 0.054, 1e-9);
  EXPECT_NEAR(p.climb.horizontal_distance_m(), 1100.0 * kFoot / 0.054, 1e-9);
  EXPECT_NEAR(p.climb_transition.horizontal_distance_m(), 300.0 * kFoot / 0.061, 1e-9);
  EXPECT_EQ(p.hover_climb.horizontal_distance_m(), 0.0);
  EXPECT_NEAR(p.min_route_distance_m(), 2 * (1100.0 * kFoot / 0.054 + 300.0 * kFoot / 0.061), 1e-9);
}

TEST(Profile, FromParamsWithUnits) {
  const sdk::ParamNode node =
      map({{"hover_fix", scalar("60 ft")},
           {"climb_transition", map({{"vertical_speed", scalar("400 ft/min")},
                                     {"slope", scalar("7 %")},
                                     {"altitude_change", scalar("250 ft")}})},
           {"cruise_altitude", scalar("2000 ft")},
           {"descent", map({{"vertical_speed", scalar("500")}, {"slope", scalar("0.05")}})},
           {"min_cruise_ground_speed", scalar("40 mph")},
           {"waypoint_spacing", scalar("0.5 mi")}});
  const sdk::Params params(node, "profile");
  const ProfileSpec p = ProfileSpec::from_params(params);
  params.check_no_unknown_keys();
  EXPECT_NEAR(p.hover_fix_agl_m(), 60 * kFoot, 1e-12);
  EXPECT_NEAR(p.hover_descent.altitude_change_m, 60 * kFoot, 1e-12);
  EXPECT_NEAR(p.climb_transition.vertical_speed_mps, 400 * kFoot / 60, 1e-12);
  EXPECT_NEAR(p.climb_transition.slope, 0.07, 1e-12);
  EXPECT_NEAR(p.cruise_altitude_agl_m(), 2000 * kFoot, 1e-9);
  EXPECT_NEAR(p.climb.altitude_change_m, (2000 - 60 - 250) * kFoot, 1e-9);
  EXPECT_NEAR(p.descent.vertical_speed_mps, 500 * kFoot / 60, 1e-12);  // plain: ft/min
  EXPECT_NEAR(p.descent.altitude_change_m, (2000 - 60 - 300) * kFoot, 1e-9);
  EXPECT_NEAR(p.min_cruise_ground_speed_mps, 40 * test::kMph, 1e-12);
  EXPECT_NEAR(p.waypoint_spacing_m, 0.5 * test::kMile, 1e-9);
}

TEST(Profile, FromParamsDefaultsEqualTheStruct) {
  const sdk::ParamNode node = sdk::ParamNode::make_map();
  const ProfileSpec p = ProfileSpec::from_params(sdk::Params(node, "profile"));
  ProfileSpec d;
  d.close_altitude_budget();
  EXPECT_EQ(p.climb.altitude_change_m, d.climb.altitude_change_m);
  EXPECT_EQ(p.descent.altitude_change_m, d.descent.altitude_change_m);
  EXPECT_EQ(p.climb_transition.vertical_speed_mps, d.climb_transition.vertical_speed_mps);
  EXPECT_EQ(p.min_cruise_ground_speed_mps, d.min_cruise_ground_speed_mps);
}

TEST(Profile, FromParamsErrorsNameTheKey) {
  {
    const sdk::ParamNode node = map({{"climb", map({{"slope", scalar("-3 %")}})}});
    try {
      ProfileSpec::from_params(sdk::Params(node, "profile"));
      FAIL() << "expected ParamError";
    } catch (const sdk::ParamError& e) {
      EXPECT_NE(std::string(e.what()).find("profile.climb.slope"), std::string::npos) << e.what();
    }
  }
  {
    const sdk::ParamNode node = map({{"cruise_altitude", scalar("1500 ft")},
                                     {"climb", map({{"altitude_change", scalar("900 ft")}})}});
    EXPECT_THROW(ProfileSpec::from_params(sdk::Params(node, "profile")), sdk::ParamError);
  }
  {
    const sdk::ParamNode node = map({{"hover_fix", scalar("50 mph")}});
    EXPECT_THROW(ProfileSpec::from_params(sdk::Params(node, "profile")), sdk::ParamError);
  }
  {
    // Cruise below the climb transition's top.
    const sdk::ParamNode node = map({{"cruise_altitude", scalar("200 ft")}});
    EXPECT_THROW(ProfileSpec::from_params(sdk::Params(node, "profile")), sdk::ParamError);
  }
}

TEST(Profile, ValidateRejectsAnOpenBudget) {
  ProfileSpec p;
  p.descent.altitude_change_m = 1240.0 * kFoot;  // the paper's 120 s at 620 ft/min
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.close_altitude_budget();
  EXPECT_NO_THROW(p.validate());
  p.climb.slope = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(Route, WaypointsEveryMile) {
  const Route r(test::kMonterey, test::study_b(80.0));
  EXPECT_NEAR(r.distance_m(), 80 * test::kMile, 1e-6);
  EXPECT_EQ(r.segment_count(), 80u);
  EXPECT_NEAR(r.initial_course_rad(), 13.0 * test::kDeg, 1e-9);
  for (std::size_t i = 0; i + 1 < r.waypoints().size(); ++i) {
    EXPECT_NEAR(geo::distance_m(r.waypoints()[i], r.waypoints()[i + 1]), test::kMile, 1e-3);
    EXPECT_NEAR(r.waypoint_distances_m()[i], i * test::kMile, 1e-6);
    EXPECT_NEAR(r.segment_course_rad(i), 13.0 * test::kDeg, 1.0 * test::kDeg);
  }
  const Route odd(test::kMonterey, test::study_b(10.5));
  EXPECT_EQ(odd.segment_count(), 11u);
  EXPECT_NEAR(odd.waypoint_distances_m().back() - odd.waypoint_distances_m()[10], 0.5 * test::kMile,
              1e-3);
  EXPECT_EQ(odd.segment_at(0.0), 0u);
  EXPECT_EQ(odd.segment_at(odd.distance_m()), 10u);
  EXPECT_EQ(odd.segment_at(1.5 * test::kMile), 1u);
}

TEST(Route, ReversedAndCourses) {
  const Route r(test::kMonterey, test::study_b(80.0));
  const Route back = r.reversed();
  EXPECT_NEAR(back.distance_m(), r.distance_m(), 1e-6);
  EXPECT_NEAR(back.origin().lat_deg, r.destination().lat_deg, 1e-12);
  // Courses there and back differ by 180° at the same point.
  const double there = r.course_at(r.distance_m() / 2);
  const double home = back.course_at(back.distance_m() / 2);
  EXPECT_NEAR(std::abs(angle_difference(there, home)), 3.14159265358979323846, 1e-6);
  EXPECT_NEAR(r.course_at(r.distance_m()), back.course_at(0.0) - 3.14159265358979323846, 1e-6);
}

TEST(FlightPlan, TooShortRouteIsAClearError) {
  // 5 mi now flies the truncated profile (short_route_test.cpp); 1.5 mi is shorter than even the
  // transitions (1.86 mi).
  const Route r(test::kMonterey, test::study_b(1.5));
  ProfileSpec p;
  p.close_altitude_budget();
  try {
    FlightPlan plan(r, p);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("too short"), std::string::npos) << what;
    EXPECT_NE(what.find("1.50 mi"), std::string::npos) << what;
    EXPECT_NE(what.find("1.86 mi"), std::string::npos) << what;
    EXPECT_NE(what.find("9.58 mi"), std::string::npos) << what;
  }
}

TEST(FlightPlan, SegmentsCoverTheRouteAndTheAltitudeBudget) {
  const Route r(test::kMonterey, test::study_b(80.0));
  ProfileSpec p;
  p.close_altitude_budget();
  const FlightPlan plan(r, p, 10.0, 40.0);
  double length = 0.0;
  double fixed = 0.0;
  for (const PlanSegment& s : plan.segments()) {
    length += s.length_m;
    fixed += s.duration_s;
    EXPECT_GT(s.density_kgpm3, 1.1);
    EXPECT_LE(s.length_m, test::kMile + 1e-6);
  }
  EXPECT_NEAR(length, r.distance_m(), 1e-6);
  EXPECT_NEAR(fixed,
              10 + 60 + plan.phase_duration_s(FlightPhase::climb) +
                  plan.phase_duration_s(FlightPhase::descent) + 60 + 10,
              1e-9);
  // Cruise 1450 ft above the higher vertiport; the climb absorbs the 30 m difference.
  EXPECT_NEAR(plan.cruise_altitude_m(), 40.0 + 1450 * kFoot, 1e-9);
  EXPECT_NEAR(plan.phase_altitude_change_m(FlightPhase::climb), 1100 * kFoot + 30.0, 1e-9);
  EXPECT_NEAR(plan.phase_altitude_change_m(FlightPhase::descent), -1100 * kFoot, 1e-9);
  EXPECT_NEAR(plan.segments().back().end_altitude_m, 40.0, 1e-9);
  EXPECT_EQ(plan.segments().front().phase, FlightPhase::hover_climb);
  EXPECT_EQ(plan.segments().back().phase, FlightPhase::hover_descent);
}

}  // namespace
}  // namespace vertisim::flight
