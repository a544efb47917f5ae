#include "wind_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::plugins::windfield {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check_axis(const std::vector<double>& a, const char* name) {
  if (a.empty()) throw std::invalid_argument(std::string("wind field: no ") + name);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]))
      throw std::invalid_argument(std::string("wind field: non-finite ") + name);
    if (i > 0 && !(a[i] > a[i - 1]))
      throw std::invalid_argument(std::string("wind field: ") + name +
                                  " must be strictly ascending");
  }
}

}  // namespace

WindField WindField::rectilinear(std::vector<double> lats, std::vector<double> lons,
                                 std::vector<double> altitudes, std::vector<double> times) {
  check_axis(lats, "latitudes");
  check_axis(lons, "longitudes");
  check_axis(altitudes, "altitudes");
  check_axis(times, "times");
  WindField f;
  f.rectilinear_ = true;
  f.lats_ = std::move(lats);
  f.lons_ = std::move(lons);
  f.n_h_ = f.lats_.size() * f.lons_.size();
  f.altitudes_ = std::move(altitudes);
  f.times_ = std::move(times);
  f.init_times();
  f.lat_u_ = uniformity(f.lats_);
  f.lon_u_ = uniformity(f.lons_);
  f.alt_u_ = uniformity(f.altitudes_);
  const std::size_t n = f.n_h_ * f.altitudes_.size() * f.times_.size();
  f.u_.assign(n, 0.0f);
  f.v_.assign(n, 0.0f);
  return f;
}

WindField WindField::scattered(std::vector<GeoPoint> points, std::vector<double> altitudes,
                               std::vector<double> times) {
  if (points.empty()) throw std::invalid_argument("wind field: no locations");
  check_axis(altitudes, "altitudes");
  check_axis(times, "times");
  WindField f;
  f.rectilinear_ = false;
  f.points_ = std::move(points);
  f.n_h_ = f.points_.size();
  for (const GeoPoint& p : f.points_) {
    if (!std::isfinite(p.lat_deg) || !std::isfinite(p.lon_deg) || std::abs(p.lat_deg) > 90.0)
      throw std::invalid_argument(
          "wind field: a scattered point is not a finite latitude and "
          "longitude");
    const double phi = p.lat_deg * kDeg, lambda = p.lon_deg * kDeg;
    f.unit_x_.push_back(std::cos(phi) * std::cos(lambda));
    f.unit_y_.push_back(std::cos(phi) * std::sin(lambda));
    f.unit_z_.push_back(std::sin(phi));
  }
  f.build_index();
  f.altitudes_ = std::move(altitudes);
  f.times_ = std::move(times);
  f.init_times();
  f.alt_u_ = uniformity(f.altitudes_);
  const std::size_t n = f.n_h_ * f.altitudes_.size() * f.times_.size();
  f.u_.assign(n, 0.0f);
  f.v_.assign(n, 0.0f);
  return f;
}

void WindField::build_index() {
  const std::size_t n = n_h_;
  if (n > std::numeric_limits<std::uint32_t>::max() - 1)
    throw std::invalid_argument("wind field: too many scattered points");
  const std::vector<double>* axes[3] = {&unit_x_, &unit_y_, &unit_z_};
  double extent[3];
  for (int a = 0; a < 3; ++a) {
    const auto [mn, mx] = std::minmax_element(axes[a]->begin(), axes[a]->end());
    lo_[a] = *mn;
    extent[a] = *mx - *mn;
  }
  // The points lie on a patch of the sphere: size the cells for about two points each over the
  // patch's two largest extents, and never more cells than four per point.
  double e[3] = {extent[0], extent[1], extent[2]};
  std::sort(e, e + 3);
  const double area = std::max(e[2] * std::max(e[1], 1e-9 * std::max(e[2], 1e-9)), 1e-18);
  cell_ = std::max(std::sqrt(2.0 * area / static_cast<double>(n)), 1e-9);
  const double cap = 4.0 * static_cast<double>(n) + 8.0;
  // Unit vectors span at most 2 per axis, so this ends after a few dozen rounds.
  for (int round = 0; round < 200; ++round) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= std::floor(extent[a] / cell_) + 1.0;
    if (cells <= cap) break;
    cell_ *= 1.25;
  }
  for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(std::floor(extent[a] / cell_)) + 1;
  const std::size_t cells = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) *
                            static_cast<std::size_t>(n_[2]);
  std::vector<std::uint32_t> cell_of(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t h = 0; h < n; ++h) {
    std::size_t c = 0;
    for (int a = 0; a < 3; ++a) {
      const int i = std::clamp(static_cast<int>(((*axes[a])[h] - lo_[a]) / cell_), 0, n_[a] - 1);
      c = c * static_cast<std::size_t>(n_[a]) + static_cast<std::size_t>(i);
    }
    cell_of[h] = static_cast<std::uint32_t>(c);
    ++cell_start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_points_.assign(n, 0);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t h = 0; h < n; ++h)  // ascending h within each cell
    cell_points_[fill[cell_of[h]]++] = static_cast<std::uint32_t>(h);
}

int WindField::nearest(double x, double y, double z, int k, double* best_d,
                       std::size_t* best_i) const {
  int have = 0;
  // Keeps the k best by (distance, index).
  const auto offer = [&](std::size_t h) {
    const double dx = unit_x_[h] - x, dy = unit_y_[h] - y, dz = unit_z_[h] - z;
    const double d = dx * dx + dy * dy + dz * dz;
    if (have == k && (d > best_d[k - 1] || (d == best_d[k - 1] && h > best_i[k - 1]))) return;
    int pos = have < k ? have++ : k - 1;
    while (pos > 0 && (best_d[pos - 1] > d || (best_d[pos - 1] == d && best_i[pos - 1] > h))) {
      best_d[pos] = best_d[pos - 1];
      best_i[pos] = best_i[pos - 1];
      --pos;
    }
    best_d[pos] = d;
    best_i[pos] = h;
  };
  const double q[3] = {x, y, z};
  int c[3];
  for (int a = 0; a < 3; ++a)
    c[a] = std::clamp(static_cast<int>(std::floor((q[a] - lo_[a]) / cell_)), 0, n_[a] - 1);
  const int rings = std::max({n_[0], n_[1], n_[2]});
  for (int r = 0; r <= rings; ++r) {
    // The cells at Chebyshev distance exactly r from c.
    for (int i = std::max(0, c[0] - r); i <= std::min(n_[0] - 1, c[0] + r); ++i)
      for (int j = std::max(0, c[1] - r); j <= std::min(n_[1] - 1, c[1] + r); ++j) {
        const bool face = std::abs(i - c[0]) == r || std::abs(j - c[1]) == r;
        const int l_lo = std::max(0, c[2] - r), l_hi = std::min(n_[2] - 1, c[2] + r);
        for (int l = l_lo; l <= l_hi; ++l) {
          if (!face && std::abs(l - c[2]) != r) {
            if (l < c[2] + r) l = c[2] + r - 1;  // jump to the far side of the ring
            continue;
          }
          const std::size_t cell = (static_cast<std::size_t>(i) * static_cast<std::size_t>(n_[1]) +
                                    static_cast<std::size_t>(j)) *
                                       static_cast<std::size_t>(n_[2]) +
                                   static_cast<std::size_t>(l);
          for (std::uint32_t p = cell_start_[cell]; p < cell_start_[cell + 1]; ++p)
            offer(cell_points_[p]);
        }
      }
    // Every point in a cell beyond ring r differs from the query by at least r cells' width
    // along some axis (the query lies in cell c, or beyond the grid on the clamped side).
    if (have == k) {
      const double reach = static_cast<double>(r) * cell_;
      if (best_d[k - 1] < reach * reach) break;
    }
  }
  return have;
}

WindField::Uniform WindField::uniformity(const std::vector<double>& a) {
  Uniform u;
  if (a.size() < 2) return u;
  const double step = (a.back() - a.front()) / static_cast<double>(a.size() - 1);
  bool uniform = true;
  for (std::size_t i = 1; i < a.size() && uniform; ++i)
    uniform = std::abs((a[i] - a[i - 1]) - step) <= 1e-9 * step;
  u.uniform = uniform;
  u.step = uniform ? step : 0.0;
  return u;
}

void WindField::init_times() {
  const Uniform u = uniformity(times_);
  uniform_time_ = u.uniform;
  time_step_ = u.step;
}

void WindField::set_neighbors(int k) {
  if (k < 1 || k > 16) throw std::invalid_argument("wind field: neighbors must lie in 1..16");
  neighbors_ = k;
}

GeoPoint WindField::location(std::size_t h) const {
  if (!rectilinear_) return points_[h];
  return GeoPoint{lats_[h / lons_.size()], lons_[h % lons_.size()]};
}

// One axis: indices and weights of the bracketing nodes (clamped at the ends).
void WindField::axis(const std::vector<double>& a, Uniform u, double x, Axis2& s) const {
  s.n = 1;
  s.weight[0] = 1.0;
  if (a.size() == 1 || !(x > a.front())) {
    s.index[0] = 0;
    return;
  }
  if (x >= a.back()) {
    s.index[0] = a.size() - 1;
    return;
  }
  std::size_t lo = 0;
  if (u.uniform) {
    lo = std::min(static_cast<std::size_t>((x - a.front()) / u.step), a.size() - 2);
    // Rounding at a node: step to the bracket that really holds x.
    if (x < a[lo] && lo > 0) --lo;
    if (x >= a[lo + 1] && lo + 2 < a.size()) ++lo;
  } else {
    lo = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), x) - a.begin()) - 1;
  }
  const std::size_t hi = lo + 1;
  const double w = std::clamp((x - a[lo]) / (a[hi] - a[lo]), 0.0, 1.0);
  if (mode_ == Interpolation::nearest) {
    s.index[0] = w < 0.5 ? lo : hi;
    return;
  }
  s.index[0] = lo;
  s.weight[0] = 1.0 - w;
  s.index[1] = hi;
  s.weight[1] = w;
  s.n = 2;
}

void WindField::horizontal(GeoPoint p, Stencil& s) const {
  s.n = 0;
  if (rectilinear_) {
    double lon = p.lon_deg;
    const double ref = lons_.front();
    while (lon < ref - 180.0) lon += 360.0;
    while (lon >= ref + 180.0) lon -= 360.0;
    Axis2 a, b;
    axis(lats_, lat_u_, p.lat_deg, a);
    axis(lons_, lon_u_, lon, b);
    for (int i = 0; i < a.n; ++i) {
      for (int j = 0; j < b.n; ++j) {
        s.index[s.n] = grid_index(a.index[i], b.index[j]);
        s.weight[s.n] = a.weight[i] * b.weight[j];
        ++s.n;
      }
    }
    return;
  }
  // Scattered: the k nearest by chord distance on the unit sphere.
  const double phi = p.lat_deg * kDeg, lambda = p.lon_deg * kDeg;
  const double x = std::cos(phi) * std::cos(lambda), y = std::cos(phi) * std::sin(lambda),
               z = std::sin(phi);
  const int k =
      mode_ == Interpolation::nearest ? 1 : std::min<int>(neighbors_, static_cast<int>(n_h_));
  double best_d[16] = {};
  std::size_t best_i[16] = {};
  const int have = nearest(x, y, z, k, best_d, best_i);
  // A query on a data point (within ~1 m) takes its value exactly.
  if (have == 1 || best_d[0] < 2.5e-14) {
    s.index[0] = best_i[0];
    s.weight[0] = 1.0;
    s.n = 1;
    return;
  }
  double sum = 0.0;
  for (int i = 0; i < have; ++i) {
    s.index[i] = best_i[i];
    s.weight[i] = 1.0 / best_d[i];  // 1/d² (chord² ∝ d² for nearby points)
    sum += s.weight[i];
  }
  for (int i = 0; i < have; ++i) s.weight[i] /= sum;
  s.n = have;
}

void WindField::time_stencil(double t, Axis2& s) const {
  if (!std::isfinite(t)) throw std::invalid_argument("wind data: query time is not finite");
  const double first = times_.front(), last = times_.back();
  if (t < first || t > last) {
    switch (outside_) {
      case TimeOutside::error:
        throw std::out_of_range("wind data: time " + sdk::format_utc_time(t) +
                                " lies outside the data (" + sdk::format_utc_time(first) + " .. " +
                                sdk::format_utc_time(last) + ")");
      case TimeOutside::wrap: {
        const double period = (last - first) + (uniform_time_ ? time_step_ : 0.0);
        if (period > 0.0) {
          t = first + std::fmod(t - first, period);
          if (t < first) t += period;
        }
        break;
      }
      case TimeOutside::clamp: break;
    }
  }
  s.n = 0;
  if (times_.size() == 1 || t <= first) {
    s.index[0] = 0;
    s.weight[0] = 1.0;
    s.n = 1;
    return;
  }
  std::size_t lo = 0, hi = 0;
  double w = 0.0;
  if (t >= last) {
    // Only reachable after a wrap past the last record: blend back into the first one.
    if (outside_ == TimeOutside::wrap && uniform_time_ && t > last) {
      lo = times_.size() - 1;
      hi = 0;
      w = (t - last) / time_step_;
    } else {
      s.index[0] = times_.size() - 1;
      s.weight[0] = 1.0;
      s.n = 1;
      return;
    }
  } else if (uniform_time_) {
    const double x = (t - first) / time_step_;
    lo = std::min(static_cast<std::size_t>(x), times_.size() - 2);
    if (t < times_[lo] && lo > 0) --lo;
    if (t >= times_[lo + 1] && lo + 2 < times_.size()) ++lo;
    hi = lo + 1;
    w = (t - times_[lo]) / (times_[hi] - times_[lo]);
  } else {
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    hi = static_cast<std::size_t>(it - times_.begin());
    lo = hi - 1;
    w = (t - times_[lo]) / (times_[hi] - times_[lo]);
  }
  w = std::clamp(w, 0.0, 1.0);
  if (mode_ == Interpolation::nearest) {
    s.index[0] = w < 0.5 ? lo : hi;
    s.weight[0] = 1.0;
    s.n = 1;
    return;
  }
  s.index[0] = lo;
  s.weight[0] = 1.0 - w;
  s.index[1] = hi;
  s.weight[1] = w;
  s.n = 2;
}

WindVector WindField::sample(GeoPoint p, double altitude_m, double t_unix) const {
  Stencil hs;
  Axis2 as, ts;
  horizontal(p, hs);
  axis(altitudes_, alt_u_, altitude_m, as);
  time_stencil(t_unix, ts);
  double u = 0.0, v = 0.0;
  const std::size_t levels = altitudes_.size();
  for (int it = 0; it < ts.n; ++it) {
    for (int ia = 0; ia < as.n; ++ia) {
      const double wta = ts.weight[it] * as.weight[ia];
      const std::size_t base = (ts.index[it] * levels + as.index[ia]) * n_h_;
      for (int ih = 0; ih < hs.n; ++ih) {
        const double w = wta * hs.weight[ih];
        u += w * static_cast<double>(u_[base + hs.index[ih]]);
        v += w * static_cast<double>(v_[base + hs.index[ih]]);
      }
    }
  }
  return WindVector{u, v};
}

}  // namespace vertisim::plugins::windfield
