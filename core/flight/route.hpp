#pragma once
// The great-circle route between two vertiports with airspace waypoints every `spacing` metres
// (paper: 1 mile) from the origin; the last segment ends at the destination and may be shorter.
// Build once per (origin, destination) pair and reuse: flights never recompute the geometry.

#include <cstddef>
#include <vector>

#include "vertisim/sdk/geo.hpp"

namespace vertisim::flight {

using sdk::GeoPoint;

class Route {
 public:
  // Throws std::invalid_argument for a non-positive spacing or invalid coordinates.
  Route(GeoPoint origin, GeoPoint destination, double waypoint_spacing_m = 1609.344);

  GeoPoint origin() const { return waypoints_.front(); }
  GeoPoint destination() const { return waypoints_.back(); }
  double distance_m() const { return distance_m_; }
  double spacing_m() const { return spacing_m_; }
  // Initial true course at the origin, radians clockwise from north.
  double initial_course_rad() const { return initial_course_rad_; }

  // Waypoints w_0 = origin .. w_n = destination and their along-track distances from the origin.
  const std::vector<GeoPoint>& waypoints() const { return waypoints_; }
  const std::vector<double>& waypoint_distances_m() const { return along_m_; }
  // n = waypoints().size() − 1 segments (0 when origin == destination).
  std::size_t segment_count() const { return waypoints_.size() - 1; }
  // True course of segment i (w_i → w_{i+1}), radians clockwise from north.
  double segment_course_rad(std::size_t i) const { return courses_[i]; }

  // The point at along-track distance s (clamped to [0, distance]) on the great circle.
  GeoPoint point_at(double along_track_m) const;
  // The great-circle course at along-track distance s (direction of travel there).
  double course_at(double along_track_m) const;
  // Index of the segment holding along-track distance s (the last one for s = distance).
  std::size_t segment_at(double along_track_m) const;

  // The same route flown from destination to origin (waypoints restart from the new origin).
  Route reversed() const;

 private:
  double distance_m_ = 0.0;
  double spacing_m_ = 0.0;
  double initial_course_rad_ = 0.0;
  std::vector<GeoPoint> waypoints_;
  std::vector<double> along_m_;
  std::vector<double> courses_;
};

}  // namespace vertisim::flight
