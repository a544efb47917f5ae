#pragma once
// Great-circle geometry on a spherical Earth (mean radius): distances, courses and points along
// the route between two vertiports. Angles in radians, distances in metres.

#include "vertisim/sdk/geo.hpp"

namespace vertisim::geo {

using sdk::GeoPoint;

inline constexpr double kEarthRadiusM = 6371008.8;  // IUGG mean radius

// Great-circle distance in m (haversine).
double distance_m(GeoPoint from, GeoPoint to);
// Initial true course from `from` towards `to`, radians clockwise from north in [0, 2π).
double initial_course_rad(GeoPoint from, GeoPoint to);
// The point `distance` metres from `from` along initial true course `course_rad`.
GeoPoint destination(GeoPoint from, double course_rad, double distance);
// The point at `fraction` (0..1) of the great-circle path from `from` to `to`.
GeoPoint intermediate(GeoPoint from, GeoPoint to, double fraction);

}  // namespace vertisim::geo
