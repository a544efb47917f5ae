#pragma once
// WindField: hourly (or any monotone time axis) u/v wind on a set of horizontal locations and
// altitude levels, with the space-time interpolation the wind plugins share.
//
// Horizontal layouts:
// - rectilinear: every (lat, lon) of two ascending axes (a regular lat/lon grid, spacing free):
//   bilinear interpolation in (lat, lon), or the nearest grid point;
// - scattered: any list of points (e.g. the grid points nearest a route, as the paper picks
//   them, or a cropped projected grid): inverse-distance weighting (power 2) of the nearest
//   `neighbors` points by great-circle chord distance, or the nearest point. The points are
//   indexed in a uniform grid of cells over their unit vectors (about two points per cell): a
//   query visits the cells around it ring by ring until no unvisited cell can hold a nearer
//   point, so its cost stays near O(neighbors) for a query inside the data whatever the number
//   of points. Ties in distance go to the point listed first (as a full scan would).
// Altitude: linear between levels (nearest level in nearest mode), constant beyond the ends.
// Time: linear between records (nearest record in nearest mode); outside the data range:
// clamp to the first/last record, throw, or wrap around periodically.
// Outside the horizontal extent the edge values hold (no extrapolation).
// Values are stored as float (u east, v north, m/s, where the air moves to).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vertisim/sdk/geo.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::plugins::windfield {

using sdk::GeoPoint;
using sdk::WindVector;

enum class Interpolation { linear, nearest };
enum class TimeOutside { clamp, error, wrap };

class WindField {
 public:
  WindField() = default;
  // Axes must be strictly ascending and non-empty; times in unix seconds (UTC).
  static WindField rectilinear(std::vector<double> lats, std::vector<double> lons,
                               std::vector<double> altitudes, std::vector<double> times);
  static WindField scattered(std::vector<GeoPoint> points, std::vector<double> altitudes,
                             std::vector<double> times);

  bool is_rectilinear() const { return rectilinear_; }
  std::size_t locations() const { return n_h_; }
  std::size_t levels() const { return altitudes_.size(); }
  std::size_t records() const { return times_.size(); }
  const std::vector<double>& lats() const { return lats_; }
  const std::vector<double>& lons() const { return lons_; }
  const std::vector<GeoPoint>& points() const { return points_; }
  const std::vector<double>& altitudes() const { return altitudes_; }
  const std::vector<double>& times() const { return times_; }
  // The location index of (i_lat, i_lon) on a rectilinear field.
  std::size_t grid_index(std::size_t i_lat, std::size_t i_lon) const {
    return i_lat * lons_.size() + i_lon;
  }
  GeoPoint location(std::size_t h) const;

  std::size_t index(std::size_t record, std::size_t level, std::size_t location) const {
    return (record * altitudes_.size() + level) * n_h_ + location;
  }
  void set(std::size_t record, std::size_t level, std::size_t location, WindVector w) {
    const std::size_t i = index(record, level, location);
    u_[i] = static_cast<float>(w.east);
    v_[i] = static_cast<float>(w.north);
  }
  WindVector at(std::size_t record, std::size_t level, std::size_t location) const {
    const std::size_t i = index(record, level, location);
    return WindVector{u_[i], v_[i]};
  }
  float* u_data() { return u_.data(); }
  float* v_data() { return v_.data(); }

  void set_interpolation(Interpolation mode) { mode_ = mode; }
  void set_neighbors(int k);  // scattered linear mode, 1..16 (default 4)
  void set_time_outside(TimeOutside mode) { outside_ = mode; }
  Interpolation interpolation() const { return mode_; }
  TimeOutside time_outside() const { return outside_; }

  // The wind at `p`, `altitude_m` (MSL) and unix time `t`. Thread-safe (const, no caches).
  // Throws std::out_of_range for a time outside the data with TimeOutside::error.
  WindVector sample(GeoPoint p, double altitude_m, double t_unix) const;

 private:
  struct Stencil {
    std::size_t index[16];
    double weight[16];
    int n = 0;
  };
  struct Axis2 {  // one axis: up to two nodes
    std::size_t index[2] = {0, 0};
    double weight[2] = {1.0, 0.0};
    int n = 1;
  };
  struct Uniform {  // a uniformly spaced axis is indexed directly, others by binary search
    bool uniform = false;
    double step = 0.0;
  };
  static Uniform uniformity(const std::vector<double>& axis);
  void init_times();
  void horizontal(GeoPoint p, Stencil& s) const;
  // The k nearest scattered points to the unit vector (x, y, z): squared chord distances and
  // indices, nearest first (ties: lower index first). Returns how many (min(k, points)).
  int nearest(double x, double y, double z, int k, double* best_d, std::size_t* best_i) const;
  void build_index();
  void axis(const std::vector<double>& axis, Uniform u, double x, Axis2& s) const;
  void time_stencil(double t, Axis2& s) const;

  bool rectilinear_ = true;
  std::vector<double> lats_, lons_;
  Uniform lat_u_, lon_u_, alt_u_;
  std::vector<GeoPoint> points_;
  std::vector<double> unit_x_, unit_y_, unit_z_;  // scattered points on the unit sphere
  // The cell index of the scattered points: cells of side cell_ over [lo_, lo_ + n_ * cell_)
  // per axis; points of cell c are cell_points_[cell_start_[c] .. cell_start_[c + 1]).
  double lo_[3] = {0, 0, 0};
  double cell_ = 1.0;
  int n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cell_start_, cell_points_;
  std::size_t n_h_ = 0;
  std::vector<double> altitudes_;
  std::vector<double> times_;
  bool uniform_time_ = false;
  double time_step_ = 0.0;
  std::vector<float> u_, v_;
  Interpolation mode_ = Interpolation::linear;
  TimeOutside outside_ = TimeOutside::clamp;
  int neighbors_ = 4;
};

}  // namespace vertisim::plugins::windfield
