#pragma once
// wind.grib2: hourly winds from GRIB2 files (NOAA RAP, HRRR, GFS, ...) read with ecCodes.
//
// Selection: UGRD (discipline 0, category 2, number 2) and VGRD (number 3) messages whose
// typeOfLevel and level match `level_type` / `level` (e.g. heightAboveGround 80 for the 80 m
// AGL wind, isobaricInhPa 925); other messages are skipped. Each message's validity time
// (validityDate/validityTime) is its record time; every time needs both components, on the
// same grid in every message and file. Files may come in any order. Each edition 2 message's
// structure is checked before ecCodes decodes it (grib2_message_check.hpp: supported templates,
// lengths and counts that agree); edition 1 messages are skipped.
//
// Grid-relative winds: when a message says its u/v are relative to the grid (the
// resolution-and-component flag, ecCodes key uvRelativeToGrid = 1), as RAP and HRRR do on their
// Lambert conformal grids, they are rotated to earth-relative (east/north) with the Lambert
// rotation angle α = n (λ − LoV), n the cone constant (sin Latin1 for a tangent cone, the
// secant formula otherwise): u_e = cos α u_g + sin α v_g, v_e = −sin α u_g + cos α v_g.
// On regular_ll, regular_gg and mercator grids the grid axes are east/north and no rotation is
// needed; grid-relative winds on any other projection are refused.
//
// Layout: a regular_ll grid (or its crop) is used as a lat × lon grid with bilinear
// interpolation; any other grid becomes scattered points (inverse-distance weighting of the
// nearest `neighbors`, or the nearest point), so crop it with `bounds` to the region of interest
// (required above 20000 points: a CONUS RAP grid has 151 k).
//
// Parameters:
//   files: [rap_2019010100.grib2, ...]   (or file: one path; relative to the scenario folder)
//   level_type: heightAboveGround         level: 80      (required)
//   bounds: {south: 36, north: 39.5, west: -123, east: -120.5}   (deg, optional crop)
//   interpolation: linear | nearest   neighbors: 4
//   time_origin: scenario | data      outside_time: clamp | error | wrap

#include <string>
#include <vector>

#include "vertisim/sdk/wind_model.hpp"
#include "wind_field.hpp"

namespace vertisim::plugins {

struct Grib2Options {
  std::vector<std::string> files;
  std::string level_type = "heightAboveGround";
  long level = 80;
  bool crop = false;
  double south_deg = -90.0, north_deg = 90.0, west_deg = -180.0, east_deg = 180.0;
};

// Reads and assembles the field; throws std::runtime_error("<file>: message <n>: ...").
windfield::WindField read_grib2_wind(const Grib2Options& options);

class Grib2Wind final : public sdk::WindModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  Grib2Wind() = default;
  Grib2Wind(windfield::WindField field, double time_origin_unix_s)
      : field_(std::move(field)), origin_(time_origin_unix_s) {}

  void configure(const sdk::PluginContext& context) override;
  sdk::WindVector wind(const sdk::WindQuery& query) const override;

  const windfield::WindField& field() const { return field_; }
  double time_origin_unix_s() const { return origin_; }

 private:
  windfield::WindField field_;
  double origin_ = 0.0;
};

}  // namespace vertisim::plugins
