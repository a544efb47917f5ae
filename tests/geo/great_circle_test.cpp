#include "geo/great_circle.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace vertisim::geo {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMile = 1609.344;
const GeoPoint kMonterey{36.587, -121.843};

TEST(GreatCircle, DestinationRoundTripsDistanceAndCourse) {
  for (double miles : {20.0, 80.0, 150.0}) {
    const GeoPoint b = destination(kMonterey, 13.0 * kDeg, miles * kMile);
    EXPECT_NEAR(distance_m(kMonterey, b), miles * kMile, 1e-6 * miles * kMile);
    EXPECT_NEAR(initial_course_rad(kMonterey, b), 13.0 * kDeg, 1e-9);
  }
}

TEST(GreatCircle, OneDegreeOfLatitudeIsAbout111Km) {
  EXPECT_NEAR(distance_m({0.0, 0.0}, {1.0, 0.0}), 111195.0, 1.0);
  EXPECT_NEAR(initial_course_rad({0.0, 0.0}, {0.0, 1.0}), 90.0 * kDeg, 1e-12);
}

TEST(GreatCircle, IntermediatePointsLieOnThePath) {
  const GeoPoint b = destination(kMonterey, 13.0 * kDeg, 80 * kMile);
  const GeoPoint mid = intermediate(kMonterey, b, 0.25);
  EXPECT_NEAR(distance_m(kMonterey, mid), 20 * kMile, 1e-3);
  EXPECT_NEAR(distance_m(mid, b), 60 * kMile, 1e-3);
  const GeoPoint end = intermediate(kMonterey, b, 1.0);
  EXPECT_NEAR(end.lat_deg, b.lat_deg, 1e-12);
  EXPECT_NEAR(end.lon_deg, b.lon_deg, 1e-12);
}

}  // namespace
}  // namespace vertisim::geo
