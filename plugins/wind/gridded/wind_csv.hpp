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
// Any violation (missing column, unknown unit, NaN or unparsable value, time going backwards, a
// point missing or repeated at some time, ...) throws std::runtime_error("<file>:<line>: ...").

#include <iosfwd>
#include <string>

#include "wind_field.hpp"

namespace vertisim::plugins::windfield {

WindField read_wind_csv(const std::string& path);
// Same, from a stream; `name` is used in error messages.
WindField read_wind_csv(std::istream& in, const std::string& name);

}  // namespace vertisim::plugins::windfield
