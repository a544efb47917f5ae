#include "flight/route.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "geo/great_circle.hpp"

namespace vertisim::flight {

Route::Route(GeoPoint origin, GeoPoint destination, double waypoint_spacing_m)
    : spacing_m_(waypoint_spacing_m) {
  if (!(waypoint_spacing_m > 0.0) || !std::isfinite(waypoint_spacing_m))
    throw std::invalid_argument("route: waypoint spacing must be positive");
  for (const GeoPoint& p : {origin, destination}) {
    if (!std::isfinite(p.lat_deg) || !std::isfinite(p.lon_deg) || std::abs(p.lat_deg) > 90.0)
      throw std::invalid_argument("route: invalid coordinates (" + std::to_string(p.lat_deg) +
                                  ", " + std::to_string(p.lon_deg) + ")");
  }
  distance_m_ = geo::distance_m(origin, destination);
  initial_course_rad_ = geo::initial_course_rad(origin, destination);
  const auto full = static_cast<std::size_t>(std::floor(distance_m_ / spacing_m_));
  waypoints_.reserve(full + 2);
  along_m_.reserve(full + 2);
  waypoints_.push_back(origin);
  along_m_.push_back(0.0);
  for (std::size_t i = 1; i <= full; ++i) {
    const double s = static_cast<double>(i) * spacing_m_;
    // A remainder below a millimetre would make a degenerate last segment: end there instead.
    if (distance_m_ - s < 1e-3) break;
    waypoints_.push_back(geo::intermediate(origin, destination, s / distance_m_));
    along_m_.push_back(s);
  }
  if (distance_m_ > 0.0) {
    waypoints_.push_back(destination);
    along_m_.push_back(distance_m_);
  }
  courses_.reserve(waypoints_.size());
  for (std::size_t i = 0; i + 1 < waypoints_.size(); ++i)
    courses_.push_back(geo::initial_course_rad(waypoints_[i], waypoints_[i + 1]));
}

GeoPoint Route::point_at(double s) const {
  if (distance_m_ <= 0.0) return waypoints_.front();
  s = std::clamp(s, 0.0, distance_m_);
  if (s == 0.0) return waypoints_.front();
  if (s == distance_m_) return waypoints_.back();
  return geo::intermediate(waypoints_.front(), waypoints_.back(), s / distance_m_);
}

double Route::course_at(double s) const {
  if (distance_m_ <= 0.0) return initial_course_rad_;
  s = std::clamp(s, 0.0, distance_m_);
  // The course at a point is the initial course from it to the destination; at the destination
  // itself, the course looking back, reversed.
  if (distance_m_ - s < 1e-3) {
    const double back = geo::initial_course_rad(waypoints_.back(), point_at(s - 1.0));
    return std::fmod(back + std::numbers::pi, 2.0 * std::numbers::pi);
  }
  return geo::initial_course_rad(point_at(s), waypoints_.back());
}

std::size_t Route::segment_at(double s) const {
  if (segment_count() == 0) return 0;
  const auto it = std::upper_bound(along_m_.begin(), along_m_.end(), s);
  std::size_t i = it == along_m_.begin() ? 0 : static_cast<std::size_t>(it - along_m_.begin()) - 1;
  return std::min(i, segment_count() - 1);
}

Route Route::reversed() const {
  return Route(waypoints_.back(), waypoints_.front(), spacing_m_);
}

}  // namespace vertisim::flight
