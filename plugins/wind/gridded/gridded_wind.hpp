#pragma once
// wind.gridded: hourly wind at grid points read from a CSV file (format: wind_csv.hpp),
// interpolated in space and time (wind_field.hpp).
//
// Parameters:
//   file: winds.csv               relative paths resolve against the scenario file's folder
//   interpolation: linear         linear: bilinear in (lat, lon) on a full lat × lon grid,
//                                 inverse-distance (power 2) of the `neighbors` nearest points
//                                 on scattered points; linear in altitude and time.
//                                 nearest: nearest point, level and record (the paper's choice
//                                 of "the closest grid points along the route").
//   neighbors: 4                  scattered points only, 1..16
//   time_origin: scenario         scenario: query time 0 = ScenarioInfo::start_unix_s;
//                                 data: query time 0 = the file's first record
//   outside_time: clamp           clamp | error | wrap (periodic over the data span)

#include <string>

#include "vertisim/sdk/wind_model.hpp"
#include "wind_field.hpp"

namespace vertisim::plugins {

class GriddedWind final : public sdk::WindModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  GriddedWind() = default;
  // Direct construction (tests, benchmarks).
  GriddedWind(windfield::WindField field, double time_origin_unix_s);

  void configure(const sdk::PluginContext& context) override;
  sdk::WindVector wind(const sdk::WindQuery& query) const override;

  const windfield::WindField& field() const { return field_; }
  // Unix time of query time 0.
  double time_origin_unix_s() const { return origin_; }

 private:
  windfield::WindField field_;
  double origin_ = 0.0;
};

}  // namespace vertisim::plugins
