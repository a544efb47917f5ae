#pragma once
// The long CSV format of gridded wind data, one row per (time, location, altitude):
//
//   # VertiSim++ wind, long format
//   # units: altitude=ft speed=mph
//   time,lat,lon,altitude,speed,direction
//   2019-01-01T00:00:00Z,36.587,-121.843,1500,25.5,226
//   2019-01-01T00:00:00Z,36.700,-121.810,1500,24.0,231
//   2019-01-01T01:00:00Z,36.587,-121.843,1500,26.1,228
//   ...
//
// Columns (any order, names case-insensitive): time; lat (or latitude), lon (or longitude) in
// degrees; altitude (or alt; optional, above mean sea level; absent = one level); and either
// speed + direction (meteorological: where the wind blows FROM, clockwise from true north) or
// u + v (east/north components of where the air moves TO). Extra columns are ignored.
// Units: in brackets after the name ("speed[mph]") or in a "# units: name=unit ..." comment
// before the header; defaults m for altitude, m/s for speed/u/v, deg for direction. Any unit of
// the SDK's tables is accepted (m, ft, km; m/s, mph, kt, km/h; deg, rad).
// time: ISO-8601 (UTC unless an offset is given: "2019-01-01T00:00:00Z", "2019-01-01 00:00")
// or unix seconds. Lines starting with '#' and blank lines are skipped.
// Structure: rows sorted by time (non-decreasing); every time holds the same set of
// (lat, lon, altitude) points, each once, in any order; every location has the same altitude
// levels. If the locations form a full lat × lon grid the field is rectilinear (bilinear
// interpolation), otherwise scattered (inverse-distance weighting).
// Ranges (values outside are errors): lat [-90, 90] deg, lon [-180, 360] deg, altitude
// [-500, 50000] m, direction [-360, 360] deg, speed [0, 200] m/s, u and v [-200, 200] m/s,
// time 1900-01-01 .. 2200-01-01. Limits: kMaxFileBytes per file, kMaxLineBytes per line.
// Any violation (missing column, unknown unit, NaN, unparsable or out-of-range value, time going
// backwards, a point missing or repeated at some time, a line or file beyond its limit, ...)
// throws sdk::ParamError located at "<file>:<line>:<column>" (values quoted in it are clipped to
// 60 characters). A file that cannot be opened throws
// std::runtime_error.

#include <cstddef>
#include <iosfwd>
#include <string>

#include "wind_field.hpp"

namespace vertisim::plugins::windfield {

inline constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;  // 1 GiB
inline constexpr std::size_t kMaxLineBytes = 4096;                  // characters per line

WindField read_wind_csv(const std::string& path);
// Same, from a stream; `name` is used in error messages.
WindField read_wind_csv(std::istream& in, const std::string& name);

}  // namespace vertisim::plugins::windfield
