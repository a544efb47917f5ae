#pragma once
// wind.synthetic: a seeded, multi-year, hourly wind field on a regular lat/lon grid, generated
// once at configure time (queries are const lookups, thread-safe, bit-identical for a seed).
//
// Model. Two latent standard-normal space-time processes per grid node, Z_s (speed) and Z_d
// (direction), independent of each other, each with separable correlation
//   corr(Z(x, t), Z(x', t')) = φ^|t − t'| (hours) · exp(−|Δnorth| / L) · exp(−|Δeast| / L)
// (AR(1) in time with lag-1 correlation φ; spatial innovations made by AR(1) filters along the
// north and east grid axes, so nearby points along a route see similar winds and the correlation
// decays with distance). Marginals by transformation:
//   speed = Weibull quantile of Φ(Z_s), shape k and scale λ set so that the mean and standard
//           deviation of the speed equal mean_speed and speed_std;
//   from-direction = direction + direction_std · Z_d (a wrapped normal), whose circular mean is
//           `direction` and whose circular standard deviation sqrt(−2 ln R̄) is direction_std.
// Why the strong default correlation: with a 98° direction spread, a latent decorrelation of
// 1 − ρ turns into direction differences of about 98° · sqrt(2 (1 − ρ)); φ = 0.98 and L = 250 mi
// keep hour-to-hour and 8-mile changes near 20°, as in smooth mesoscale analyses.
// No diurnal or seasonal cycle. Beyond the generated span the field repeats (periodic);
// outside the grid the edge values hold; inside, bilinear in space and linear in time.
//
// Parameters (defaults are the paper's RAP statistics, 2015–2019 at 1500 ft AGL):
//   mean_speed: 25.5 mph     speed_std: 15.5 mph
//   direction: 226 deg       direction_std: 98 deg       (from-direction statistics)
//   hourly_correlation: 0.98 (φ)                          correlation_length: 250 mi (L)
//   years: 5                 (hourly records: round(years · 8766))
//   bounds: {south: 36.4, north: 38.8, west: -122.1, east: -120.9}   (deg; Monterey–Sacramento)
//   spacing: 8 mi            (grid spacing, as the RAP grid)
//   reference_altitude: 1500 ft   power_law_exponent: 0  (speed · (z / z_ref)^α; 0 = no change)
//   seed: <the plugin's stream seed>    interpolation: linear | nearest
// Query time 0 is record 0 (the scenario start). Memory: 8 bytes per node and hour
// (≈ 77 MB for the default 220 nodes × 5 years).

#include <cstdint>

#include "vertisim/sdk/wind_model.hpp"
#include "wind_field.hpp"

namespace vertisim::plugins {

struct SyntheticWindParams {
  double mean_speed_mps = 25.5 * 1609.344 / 3600.0;
  double speed_std_mps = 15.5 * 1609.344 / 3600.0;
  double direction_rad = 226.0 * 3.14159265358979323846 / 180.0;
  double direction_std_rad = 98.0 * 3.14159265358979323846 / 180.0;
  double hourly_correlation = 0.98;
  double correlation_length_m = 250.0 * 1609.344;
  double years = 5.0;
  double south_deg = 36.4, north_deg = 38.8, west_deg = -122.1, east_deg = -120.9;
  double spacing_m = 8.0 * 1609.344;
  double reference_altitude_m = 1500.0 * 0.3048;
  double power_law_exponent = 0.0;
  std::uint64_t seed = 1;
  windfield::Interpolation interpolation = windfield::Interpolation::linear;
};

class SyntheticWind final : public sdk::WindModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  SyntheticWind() = default;
  explicit SyntheticWind(const SyntheticWindParams& params) { generate(params); }

  void configure(const sdk::PluginContext& context) override;
  sdk::WindVector wind(const sdk::WindQuery& query) const override;

  const windfield::WindField& field() const { return field_; }
  const SyntheticWindParams& params() const { return params_; }
  // The Weibull shape k and scale λ (m/s) of the speed marginal.
  double weibull_shape() const { return shape_; }
  double weibull_scale() const { return scale_; }

 private:
  void generate(const SyntheticWindParams& params);

  SyntheticWindParams params_;
  windfield::WindField field_;
  double shape_ = 0.0;
  double scale_ = 0.0;
};

}  // namespace vertisim::plugins
