#pragma once
// wind.calm and wind.constant.
//
// wind.calm: zero wind everywhere, always. No parameters.
//
// wind.constant: the same wind at every place and time (meteorological convention: `from` is
// where the wind blows FROM, clockwise from true north; converted once to the east/north vector
// the air moves to). Parameters (plain numbers: speed in m/s, angles in deg, altitudes in m):
//   speed: 25 mph          from: 226 deg
//   power_law:             optional altitude profile of the speed (direction unchanged):
//     exponent: 0.143      speed(z) = speed · ((z − ground_elevation) / reference_altitude)^α,
//     reference_altitude: 1500 ft     0 at or below the ground
//     ground_elevation: 0 m
// or, instead of speed/from/power_law, a table of levels (altitude above mean sea level):
//   levels:
//     - {altitude: 0 ft, speed: 10 mph, from: 200 deg}
//     - {altitude: 1500 ft, speed: 25 mph, from: 226 deg}
//   interpolated linearly in altitude on the u/v components (so a veering wind turns smoothly
//   and a reversal passes through calm), constant below the first and above the last level.

#include <vector>

#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::plugins {

class CalmWind final : public sdk::WindModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  sdk::WindVector wind(const sdk::WindQuery&) const override { return {}; }
};

class ConstantWind final : public sdk::WindModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  struct Level {
    double altitude_m = 0.0;
    sdk::WindVector wind;
  };

  ConstantWind() = default;
  // Direct construction (tests, tools): uniform wind of `speed_mps` from `from_rad`.
  ConstantWind(double speed_mps, double from_rad);

  void configure(const sdk::PluginContext& context) override;
  sdk::WindVector wind(const sdk::WindQuery& query) const override;

 private:
  sdk::WindVector base_;
  bool power_law_ = false;
  double exponent_ = 0.0;
  double reference_altitude_m_ = 1.0;
  double ground_elevation_m_ = 0.0;
  std::vector<Level> levels_;  // ascending altitude; empty unless configured
};

}  // namespace vertisim::plugins
