#include "synthetic_wind.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace vertisim::plugins {
namespace {

constexpr double kEarthRadiusM = 6371008.8;
constexpr double kDeg = std::numbers::pi / 180.0;

// Standard normals from a fully specified engine, with our own (portable) transforms: the
// standard library's distributions are implementation-defined.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    double x, y, s;
    do {
      x = 2.0 * uniform() - 1.0;
      y = 2.0 * uniform() - 1.0;
      s = x * x + y * y;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = y * f;
    have_spare_ = true;
    return x * f;
  }

 private:
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

// Weibull shape k whose coefficient of variation is `cv`.
double weibull_shape_for(double cv) {
  const auto cv_of = [](double k) {
    const double g1 = std::tgamma(1.0 + 1.0 / k);
    const double g2 = std::tgamma(1.0 + 2.0 / k);
    return std::sqrt(std::max(0.0, g2 / (g1 * g1) - 1.0));
  };
  double lo = 0.2, hi = 50.0;  // cv decreases with k
  if (!(cv < cv_of(lo) && cv > cv_of(hi)))
    throw std::invalid_argument("wind.synthetic: speed_std / mean_speed = " + std::to_string(cv) +
                                " is outside what a Weibull speed distribution can give "
                                "(0.03 .. 4.6)");
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cv_of(mid) > cv ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Unit-variance field with separable exponential correlation: AR(1) filters along both axes.
void correlated_field(Normal& normal, std::size_t n_lat, std::size_t n_lon, double r_lat,
                      double r_lon, std::vector<double>& out) {
  const double c_lat = std::sqrt(1.0 - r_lat * r_lat);
  const double c_lon = std::sqrt(1.0 - r_lon * r_lon);
  for (std::size_t i = 0; i < n_lat; ++i) {
    for (std::size_t j = 0; j < n_lon; ++j) {
      const double e = normal();
      out[i * n_lon + j] = i == 0 ? e : r_lat * out[(i - 1) * n_lon + j] + c_lat * e;
    }
  }
  for (std::size_t i = 0; i < n_lat; ++i) {
    for (std::size_t j = 1; j < n_lon; ++j)
      out[i * n_lon + j] = r_lon * out[i * n_lon + j - 1] + c_lon * out[i * n_lon + j];
  }
}

}  // namespace

sdk::ParamSpecList SyntheticWind::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"mean_speed", K::quantity, "m/s", "25.5 mph", "[0.001, 200 m/s]", "mean wind speed"},
      {"speed_std", K::quantity, "m/s", "15.5 mph", "[0.001, 200 m/s]",
       "standard deviation of the speed"},
      {"direction", K::quantity, "deg", "226 deg", "", "mean direction the wind blows from"},
      {"direction_std", K::quantity, "deg", "98 deg", "[0, 10 rad]",
       "standard deviation of the direction"},
      {"hourly_correlation", K::number, "", "0.98", "[0, 0.999999]",
       "correlation of consecutive hours"},
      {"correlation_length", K::quantity, "mi", "250 mi", "[1 m, 1e8 m]",
       "spatial correlation length"},
      {"years", K::number, "", "5", "[1/8766, 50]", "length of the generated record"},
      {"bounds", K::map, "south, north, west, east", "36.4, 38.8, -122.1, -120.9", "",
       "the area, in degrees"},
      {"spacing", K::quantity, "mi", "8 mi", "[100 m, 1e7 m]", "grid spacing"},
      {"reference_altitude", K::quantity, "ft", "1500 ft", "[0.001 m, 1e5 m]",
       "altitude of the generated speeds"},
      {"power_law_exponent", K::number, "", "0", "[0, 1]",
       "altitude profile exponent (0: the same at every altitude)"},
      {"seed", K::integer, "", "the plugin's seed", "[0, 9e18]", "seed of the generated record"},
      {"interpolation", K::choice, "", "linear", "linear, nearest", "in space and time"},
  };
  return sdk::param_list(specs);
}

void SyntheticWind::configure(const sdk::PluginContext& context) {
  const sdk::Params& p = context.params;
  const SyntheticWindParams d;
  SyntheticWindParams s;
  const auto q = [&](std::string_view key, double fallback, std::string_view unit,
                     sdk::Range range) {
    return p.has(key) ? p.quantity(key, unit, range) : fallback;
  };
  s.mean_speed_mps = q("mean_speed", d.mean_speed_mps, "1 m/s", {1e-3, 200.0});
  s.speed_std_mps = q("speed_std", d.speed_std_mps, "1 m/s", {1e-3, 200.0});
  s.direction_rad = q("direction", d.direction_rad, "1 deg", {});
  s.direction_std_rad = q("direction_std", d.direction_std_rad, "1 deg", {0.0, 10.0});
  s.hourly_correlation = p.number("hourly_correlation", d.hourly_correlation, {0.0, 0.999999});
  s.correlation_length_m = q("correlation_length", d.correlation_length_m, "1 mi", {1.0, 1e8});
  s.years = p.number("years", d.years, {1.0 / 8766.0, 50.0});
  if (const auto b = p.optional_child("bounds")) {
    s.south_deg = b->require_number("south", {-90.0, 90.0});
    s.north_deg = b->require_number("north", {-90.0, 90.0});
    s.west_deg = b->require_number("west", {-360.0, 360.0});
    s.east_deg = b->require_number("east", {-360.0, 360.0});
    if (!(s.north_deg >= s.south_deg)) b->fail("north", "north must not lie south of south");
    if (!(s.east_deg >= s.west_deg)) b->fail("east", "east must not lie west of west");
  }
  s.spacing_m = q("spacing", d.spacing_m, "1 mi", {100.0, 1e7});
  s.reference_altitude_m = q("reference_altitude", d.reference_altitude_m, "1 ft", {1e-3, 1e5});
  s.power_law_exponent = p.number("power_law_exponent", d.power_law_exponent, {0.0, 1.0});
  s.seed = p.has("seed") ? static_cast<std::uint64_t>(p.integer("seed", 0, {0.0, 9.0e18}))
                         : context.seed;
  s.interpolation = p.choice("interpolation", {"linear", "nearest"}, "linear") == "nearest"
                        ? windfield::Interpolation::nearest
                        : windfield::Interpolation::linear;
  try {
    generate(s);
  } catch (const std::invalid_argument& e) {
    p.fail("", e.what());
  }
  if (context.log.enabled(sdk::LogLevel::info)) {
    context.log.info("wind.synthetic: " + std::to_string(field_.records()) + " hourly records x " +
                     std::to_string(field_.lats().size()) + " x " +
                     std::to_string(field_.lons().size()) + " grid nodes, seed " +
                     std::to_string(s.seed));
  }
}

void SyntheticWind::generate(const SyntheticWindParams& s) {
  if (!(s.mean_speed_mps > 0.0) || !(s.speed_std_mps > 0.0))
    throw std::invalid_argument("wind.synthetic: mean_speed and speed_std must be positive");
  if (!(s.hourly_correlation >= 0.0 && s.hourly_correlation < 1.0))
    throw std::invalid_argument("wind.synthetic: hourly_correlation must lie in [0, 1)");
  if (!(s.spacing_m > 0.0) || !(s.correlation_length_m > 0.0) || !(s.years > 0.0))
    throw std::invalid_argument("wind.synthetic: spacing, correlation_length, years must be > 0");
  params_ = s;
  shape_ = weibull_shape_for(s.speed_std_mps / s.mean_speed_mps);
  scale_ = s.mean_speed_mps / std::tgamma(1.0 + 1.0 / shape_);

  // Grid.
  const double dlat = s.spacing_m / kEarthRadiusM / kDeg;
  const double mid_lat = 0.5 * (s.south_deg + s.north_deg);
  const double dlon = dlat / std::max(0.01, std::cos(mid_lat * kDeg));
  const auto nodes = [](double lo, double hi, double step) {
    std::vector<double> out;
    const auto n = static_cast<std::size_t>(std::ceil((hi - lo) / step - 1e-9)) + 1;
    for (std::size_t i = 0; i < n; ++i) out.push_back(lo + static_cast<double>(i) * step);
    return out;
  };
  std::vector<double> lats = nodes(s.south_deg, s.north_deg, dlat);
  std::vector<double> lons = nodes(s.west_deg, s.east_deg, dlon);
  const std::size_t n_lat = lats.size(), n_lon = lons.size(), n_h = n_lat * n_lon;
  const auto records = static_cast<std::size_t>(std::max(1.0, std::round(s.years * 8766.0)));
  std::vector<double> times(records);
  for (std::size_t t = 0; t < records; ++t) times[t] = 3600.0 * static_cast<double>(t);

  windfield::WindField f =
      windfield::WindField::rectilinear(lats, lons, {s.reference_altitude_m}, std::move(times));
  f.set_interpolation(s.interpolation);
  f.set_time_outside(windfield::TimeOutside::wrap);

  const double r_lat = std::exp(-s.spacing_m / s.correlation_length_m);
  const double r_lon = r_lat;  // the east spacing equals the north spacing at mid latitude
  const double phi = s.hourly_correlation;
  const double innovation = std::sqrt(1.0 - phi * phi);

  // Two independent streams (speed, direction) from one seed.
  Normal speed_normal(s.seed);
  Normal dir_normal(s.seed ^ 0x9E3779B97F4A7C15ull);
  std::vector<double> zs(n_h), zd(n_h), es(n_h), ed(n_h);
  correlated_field(speed_normal, n_lat, n_lon, r_lat, r_lon, zs);
  correlated_field(dir_normal, n_lat, n_lon, r_lat, r_lon, zd);
  float* u = f.u_data();
  float* v = f.v_data();
  const double inv_k = 1.0 / shape_;
  for (std::size_t t = 0; t < records; ++t) {
    if (t > 0) {
      correlated_field(speed_normal, n_lat, n_lon, r_lat, r_lon, es);
      correlated_field(dir_normal, n_lat, n_lon, r_lat, r_lon, ed);
      for (std::size_t h = 0; h < n_h; ++h) {
        zs[h] = phi * zs[h] + innovation * es[h];
        zd[h] = phi * zd[h] + innovation * ed[h];
      }
    }
    for (std::size_t h = 0; h < n_h; ++h) {
      // Upper tail Φ(−z) = ½ erfc(z/√2) keeps precision for large z.
      const double tail = 0.5 * std::erfc(zs[h] * std::numbers::sqrt2 / 2.0);
      const double speed = scale_ * std::pow(-std::log(tail), inv_k);
      const double from = s.direction_rad + s.direction_std_rad * zd[h];
      const sdk::WindVector w = sdk::wind_from(speed, from);
      const std::size_t i = f.index(t, 0, h);
      u[i] = static_cast<float>(w.east);
      v[i] = static_cast<float>(w.north);
    }
  }
  field_ = std::move(f);
}

sdk::WindVector SyntheticWind::wind(const sdk::WindQuery& q) const {
  sdk::WindVector w = field_.sample(q.position, q.altitude_m, q.time_s);
  if (params_.power_law_exponent > 0.0) {
    if (q.altitude_m <= 0.0) return {};
    const double f =
        std::pow(q.altitude_m / params_.reference_altitude_m, params_.power_law_exponent);
    w.east *= f;
    w.north *= f;
  }
  return w;
}

}  // namespace vertisim::plugins
