#include "geo/great_circle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vertisim::geo {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double central_angle(GeoPoint a, GeoPoint b) {
  const double phi1 = a.lat_deg * kDeg, phi2 = b.lat_deg * kDeg;
  const double dphi = phi2 - phi1, dlambda = (b.lon_deg - a.lon_deg) * kDeg;
  const double h = std::sin(dphi / 2) * std::sin(dphi / 2) +
                   std::cos(phi1) * std::cos(phi2) * std::sin(dlambda / 2) * std::sin(dlambda / 2);
  return 2.0 * std::asin(std::min(1.0, std::sqrt(h)));
}

}  // namespace

double distance_m(GeoPoint from, GeoPoint to) { return kEarthRadiusM * central_angle(from, to); }

double initial_course_rad(GeoPoint from, GeoPoint to) {
  const double phi1 = from.lat_deg * kDeg, phi2 = to.lat_deg * kDeg;
  const double dlambda = (to.lon_deg - from.lon_deg) * kDeg;
  const double y = std::sin(dlambda) * std::cos(phi2);
  const double x = std::cos(phi1) * std::sin(phi2) - std::sin(phi1) * std::cos(phi2) * std::cos(dlambda);
  const double course = std::atan2(y, x);
  return course < 0 ? course + 2.0 * std::numbers::pi : course;
}

GeoPoint destination(GeoPoint from, double course_rad, double distance) {
  const double delta = distance / kEarthRadiusM;
  const double phi1 = from.lat_deg * kDeg, lambda1 = from.lon_deg * kDeg;
  const double phi2 =
      std::asin(std::sin(phi1) * std::cos(delta) + std::cos(phi1) * std::sin(delta) * std::cos(course_rad));
  const double lambda2 = lambda1 + std::atan2(std::sin(course_rad) * std::sin(delta) * std::cos(phi1),
                                              std::cos(delta) - std::sin(phi1) * std::sin(phi2));
  double lon = lambda2 / kDeg;
  lon = std::fmod(lon + 540.0, 360.0) - 180.0;  // normalise to [-180, 180)
  return GeoPoint{phi2 / kDeg, lon};
}

GeoPoint intermediate(GeoPoint from, GeoPoint to, double fraction) {
  const double delta = central_angle(from, to);
  if (delta < 1e-12) return from;
  const double phi1 = from.lat_deg * kDeg, lambda1 = from.lon_deg * kDeg;
  const double phi2 = to.lat_deg * kDeg, lambda2 = to.lon_deg * kDeg;
  const double a = std::sin((1.0 - fraction) * delta) / std::sin(delta);
  const double b = std::sin(fraction * delta) / std::sin(delta);
  const double x = a * std::cos(phi1) * std::cos(lambda1) + b * std::cos(phi2) * std::cos(lambda2);
  const double y = a * std::cos(phi1) * std::sin(lambda1) + b * std::cos(phi2) * std::sin(lambda2);
  const double z = a * std::sin(phi1) + b * std::sin(phi2);
  return GeoPoint{std::atan2(z, std::sqrt(x * x + y * y)) / kDeg, std::atan2(y, x) / kDeg};
}

}  // namespace vertisim::geo
