#include "grib2_wind.hpp"

#include <eccodes.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <stdexcept>
#include <system_error>

#include "grib2_message_check.hpp"
#include "vertisim/sdk/params.hpp"
#include "vertisim/sdk/utc_time.hpp"
#include "wind_time.hpp"

namespace vertisim::plugins {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::size_t kMaxScattered = 20000;

struct HandleDeleter {
  void operator()(codes_handle* h) const { codes_handle_delete(h); }
};
using Handle = std::unique_ptr<codes_handle, HandleDeleter>;

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};

struct Message {
  std::string where;  // "<file>: message <n>"
  // ecCodes decodes from these bytes without copying them: declared before the handle, so the
  // handle goes first.
  std::vector<std::uint8_t> bytes;
  Handle handle;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(where + ": " + what);
  }
  long get_long(const char* key) const {
    long v = 0;
    const int err = codes_get_long(handle.get(), key, &v);
    if (err != CODES_SUCCESS)
      fail(std::string("cannot read key '") + key + "': " + codes_get_error_message(err));
    return v;
  }
  long get_long_or(const char* key, long fallback) const {
    if (!codes_is_defined(handle.get(), key)) return fallback;
    long v = 0;
    return codes_get_long(handle.get(), key, &v) == CODES_SUCCESS ? v : fallback;
  }
  double get_double(const char* key) const {
    double v = 0;
    const int err = codes_get_double(handle.get(), key, &v);
    if (err != CODES_SUCCESS)
      fail(std::string("cannot read key '") + key + "': " + codes_get_error_message(err));
    return v;
  }
  std::string get_string(const char* key) const {
    char buf[256];
    std::size_t len = sizeof buf;
    if (codes_get_string(handle.get(), key, buf, &len) != CODES_SUCCESS) return {};
    return std::string(buf);
  }
};

double normalize_lon(double lon) {
  lon = std::fmod(lon + 180.0, 360.0);
  if (lon < 0) lon += 360.0;
  return lon - 180.0;
}

struct Grid {
  std::string type;
  std::vector<double> lats, lons;  // per point, lons in [-180, 180)
  double cone = 0.0;               // Lambert cone constant
  double lov_deg = 0.0;
};

struct Component {
  std::vector<double> values;
  bool grid_relative = false;
  std::string where;
};

}  // namespace

windfield::WindField read_grib2_wind(const Grib2Options& opt) {
  if (opt.files.empty()) throw std::runtime_error("wind.grib2: no files given");
  Grid grid;
  bool have_grid = false;
  std::map<double, std::pair<Component, Component>> by_time;  // time → (u, v)
  std::set<std::pair<double, int>> have;

  for (const std::string& path : opt.files) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec) && std::filesystem::exists(path, ec))
      throw std::runtime_error(path + ": not a regular file (a folder or a device?)");
    std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) throw std::runtime_error(path + ": cannot open GRIB2 file");
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) throw std::runtime_error(path + ": cannot read the file's size: " + ec.message());
    // The messages are cut out of the file and checked here (grib2_message_check.hpp): ecCodes
    // trusts the lengths a message declares, reading the file and decoding it.
    std::uint64_t offset = 0;
    GribMessage bytes;
    for (int n = 1;; ++n) {
      const std::string where = path + ": message " + std::to_string(n);
      if (!read_grib_message(file.get(), size, offset, bytes, where)) break;
      if (bytes.edition != 2) continue;
      check_grib2_message(bytes.bytes, where);
      Message m{where, std::move(bytes.bytes), nullptr};
      m.handle.reset(codes_handle_new_from_message(nullptr, m.bytes.data(), m.bytes.size()));
      if (!m.handle) m.fail("ecCodes cannot decode the message");
      if (m.get_long_or("discipline", -1) != 0 || m.get_long_or("parameterCategory", -1) != 2)
        continue;
      const long number = m.get_long_or("parameterNumber", -1);
      if (number != 2 && number != 3) continue;
      if (m.get_string("typeOfLevel") != opt.level_type) continue;
      if (m.get_long_or("level", -1) != opt.level) continue;

      // ecCodes works out the validity time by stepping through the forecast time, which takes
      // minutes for a hostile one: only the units of WMO code table 4.4, at most ten years ahead.
      {
        const long unit = m.get_long_or("indicatorOfUnitOfTimeRange", 1);
        const long forecast = m.get_long_or("forecastTime", 0);
        const std::map<long, double> unit_s = {
            {0, 60.0},          {1, 3600.0},        {2, 86400.0},        {3, 2.6e6},
            {4, 3.2e7},         {5, 3.2e8},         {6, 9.5e8},          {7, 3.2e9},
            {10, 3.0 * 3600.0}, {11, 6.0 * 3600.0}, {12, 12.0 * 3600.0}, {13, 1.0}};
        const auto u = unit_s.find(unit);
        if (u == unit_s.end() || std::abs(static_cast<double>(forecast)) * u->second > 3.2e8)
          m.fail("forecast time " + std::to_string(forecast) + " in unit " + std::to_string(unit) +
                 " (code table 4.4) is not a time up to ten years ahead");
      }
      const long date = m.get_long("validityDate");
      const long hhmm = m.get_long("validityTime");
      const long long day = sdk::days_from_civil(date / 10000, static_cast<int>(date / 100 % 100),
                                                 static_cast<int>(date % 100));
      const double t =
          static_cast<double>(day * 86400LL + (hhmm / 100) * 3600LL + (hhmm % 100) * 60LL);
      if (!have.insert({t, static_cast<int>(number)}).second) {
        m.fail(std::string("a second ") + (number == 2 ? "UGRD" : "VGRD") + " message for " +
               sdk::format_utc_time(t));
      }

      std::size_t count = 0;
      if (codes_get_size(m.handle.get(), "values", &count) != CODES_SUCCESS || count == 0)
        m.fail("no values");
      // ecCodes' grid iterator allocates by the grid's own Ni x Nj, not by the values, and aborts
      // the process when that allocation fails: refuse dimensions that do not match the values.
      int missing_err = 0;
      const long ni = m.get_long_or("Ni", -1), nj = m.get_long_or("Nj", -1);
      if (ni >= 0 && nj >= 0 && !codes_is_missing(m.handle.get(), "Ni", &missing_err) &&
          static_cast<unsigned long long>(ni) * static_cast<unsigned long long>(nj) != count)
        m.fail("the grid's " + std::to_string(ni) + " x " + std::to_string(nj) +
               " points do not match its " + std::to_string(count) + " values");
      std::vector<double> lats(count), lons(count), values(count);
      const int gerr = codes_grib_get_data(m.handle.get(), lats.data(), lons.data(), values.data());
      if (gerr != CODES_SUCCESS)
        m.fail(std::string("cannot decode the grid: ") + codes_get_error_message(gerr));
      if (m.get_long_or("bitmapPresent", 0) != 0) {
        const double missing = m.get_double("missingValue");
        for (double v : values) {
          if (v == missing) m.fail("missing values in the wind field (bitmap)");
        }
      }
      for (double v : values) {
        if (!std::isfinite(v)) m.fail("non-finite wind value");
      }
      for (std::size_t i = 0; i < count; ++i) {  // e.g. a projection with impossible parameters
        if (!std::isfinite(lats[i]) || !std::isfinite(lons[i]))
          m.fail("non-finite coordinates at grid point " + std::to_string(i));
      }
      for (double& lon : lons) lon = normalize_lon(lon);

      const std::string type = m.get_string("gridType");
      if (!have_grid) {
        grid.type = type;
        grid.lats = lats;
        grid.lons = lons;
        if (type == "lambert") {
          const double l1 = m.get_double("Latin1InDegrees") * kDeg;
          const double l2 = m.get_double("Latin2InDegrees") * kDeg;
          grid.lov_deg = m.get_double("LoVInDegrees");
          grid.cone = std::abs(l1 - l2) < 1e-9
                          ? std::sin(l1)
                          : std::log(std::cos(l1) / std::cos(l2)) /
                                std::log(std::tan(std::numbers::pi / 4 + l2 / 2) /
                                         std::tan(std::numbers::pi / 4 + l1 / 2));
        }
        have_grid = true;
      } else {
        if (type != grid.type || lats.size() != grid.lats.size())
          m.fail("grid differs from the first message's (" + grid.type + ", " +
                 std::to_string(grid.lats.size()) + " points)");
        for (std::size_t i = 0; i < lats.size(); ++i) {
          if (std::abs(lats[i] - grid.lats[i]) > 1e-6 || std::abs(lons[i] - grid.lons[i]) > 1e-6)
            m.fail("grid differs from the first message's at point " + std::to_string(i));
        }
      }
      Component c;
      c.values = std::move(values);
      c.grid_relative = m.get_long_or("uvRelativeToGrid", 0) != 0;
      c.where = m.where;
      if (c.grid_relative && type != "lambert" && type != "regular_ll" && type != "regular_gg" &&
          type != "mercator") {
        m.fail("grid-relative winds on a '" + type + "' grid are not supported");
      }
      auto& slot = by_time[t];
      (number == 2 ? slot.first : slot.second) = std::move(c);
    }
  }
  if (by_time.empty()) {
    throw std::runtime_error("wind.grib2: no UGRD/VGRD messages at " + opt.level_type + " " +
                             std::to_string(opt.level) + " in " + opt.files.front() +
                             (opt.files.size() > 1 ? " and the other files" : ""));
  }
  for (const auto& [t, uv] : by_time) {
    if (uv.first.values.empty() || uv.second.values.empty()) {
      throw std::runtime_error("wind.grib2: " + sdk::format_utc_time(t) + " has " +
                               (uv.first.values.empty() ? "VGRD but no UGRD" : "UGRD but no VGRD") +
                               " (" + (uv.first.values.empty() ? uv.second.where : uv.first.where) +
                               ")");
    }
  }

  // Points kept (crop).
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < grid.lats.size(); ++i) {
    if (!opt.crop || (grid.lats[i] >= opt.south_deg && grid.lats[i] <= opt.north_deg &&
                      grid.lons[i] >= opt.west_deg && grid.lons[i] <= opt.east_deg))
      keep.push_back(i);
  }
  if (keep.empty()) throw std::runtime_error("wind.grib2: no grid point inside the bounds");

  std::vector<double> times;
  for (const auto& entry : by_time) times.push_back(entry.first);

  // Rectilinear if the kept points form a full lat × lon product (regular_ll grids do).
  std::set<double> lat_set, lon_set;
  for (std::size_t i : keep) {
    lat_set.insert(grid.lats[i]);
    lon_set.insert(grid.lons[i]);
  }
  const bool rect = (grid.type == "regular_ll" || grid.type == "regular_gg") &&
                    lat_set.size() * lon_set.size() == keep.size();
  windfield::WindField f;
  std::vector<std::size_t> slot(keep.size());
  if (rect) {
    std::vector<double> lats(lat_set.begin(), lat_set.end()), lons(lon_set.begin(), lon_set.end());
    f = windfield::WindField::rectilinear(lats, lons, {0.0}, times);
    for (std::size_t k = 0; k < keep.size(); ++k) {
      const std::size_t i = keep[k];
      const auto a = static_cast<std::size_t>(
          std::lower_bound(lats.begin(), lats.end(), grid.lats[i]) - lats.begin());
      const auto b = static_cast<std::size_t>(
          std::lower_bound(lons.begin(), lons.end(), grid.lons[i]) - lons.begin());
      slot[k] = f.grid_index(a, b);
    }
  } else {
    if (keep.size() > kMaxScattered) {
      throw std::runtime_error("wind.grib2: " + std::to_string(keep.size()) + " points on a '" +
                               grid.type + "' grid: give `bounds` to crop it to the region of " +
                               "interest (at most " + std::to_string(kMaxScattered) + " points)");
    }
    std::vector<sdk::GeoPoint> pts;
    for (std::size_t i : keep) pts.push_back(sdk::GeoPoint{grid.lats[i], grid.lons[i]});
    f = windfield::WindField::scattered(std::move(pts), {0.0}, times);
    for (std::size_t k = 0; k < keep.size(); ++k) slot[k] = k;
  }

  // Rotation angles for grid-relative Lambert winds.
  std::vector<double> cos_a, sin_a;
  if (grid.type == "lambert") {
    for (std::size_t i : keep) {
      double dl = grid.lons[i] - grid.lov_deg;
      dl = normalize_lon(dl);
      const double a = grid.cone * dl * kDeg;
      cos_a.push_back(std::cos(a));
      sin_a.push_back(std::sin(a));
    }
  }
  std::size_t record = 0;
  for (const auto& [t, uv] : by_time) {
    const bool rotate =
        grid.type == "lambert" && (uv.first.grid_relative || uv.second.grid_relative);
    if (uv.first.grid_relative != uv.second.grid_relative) {
      throw std::runtime_error("wind.grib2: " + sdk::format_utc_time(t) +
                               ": UGRD and VGRD disagree on grid-relative components");
    }
    for (std::size_t k = 0; k < keep.size(); ++k) {
      const double ug = uv.first.values[keep[k]], vg = uv.second.values[keep[k]];
      sdk::WindVector w{ug, vg};
      if (rotate)
        w = sdk::WindVector{cos_a[k] * ug + sin_a[k] * vg, -sin_a[k] * ug + cos_a[k] * vg};
      f.set(record, 0, slot[k], w);
    }
    ++record;
  }
  return f;
}

sdk::ParamSpecList Grib2Wind::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"file", K::string, "", "", "", "one GRIB2 file (or `files`); relative to the scenario file"},
      {"files", K::list, "strings", "", "", "several GRIB2 files"},
      {"level_type", K::string, "", "heightAboveGround", "", "the GRIB2 level type of the wind"},
      {"level", K::integer, "", "", "required", "the level (e.g. 80 for 80 m above ground)"},
      {"bounds", K::map, "south, north, west, east", "", "", "crop to these degrees"},
      {"interpolation", K::choice, "", "linear", "linear, nearest", "in space and time"},
      {"neighbors", K::integer, "", "4", "[1, 16]", "grid points used around a query"},
      {"time_origin", K::choice, "", "scenario", "scenario, data",
       "time 0 of the data: the scenario start or the first record"},
      {"outside_time", K::choice, "", "clamp", "clamp, error, wrap",
       "a query outside the data's period"},
  };
  return sdk::param_list(specs);
}

void Grib2Wind::configure(const sdk::PluginContext& context) {
  const sdk::Params& p = context.params;
  Grib2Options opt;
  if (p.has("file") && p.has("files")) p.fail("files", "give either 'file' or 'files'");
  if (p.has("file")) {
    opt.files.push_back(p.require_string("file"));
  } else {
    opt.files = p.strings("files");
    if (opt.files.empty()) p.fail("files", "at least one GRIB2 file is required");
  }
  for (std::string& f : opt.files)
    f = windfield::resolve_data_path(f, context.scenario.source_file);
  opt.level_type = p.string("level_type", "heightAboveGround");
  opt.level = static_cast<long>(p.require_integer("level"));
  if (const auto b = p.optional_child("bounds")) {
    opt.crop = true;
    opt.south_deg = b->require_number("south", {-90.0, 90.0});
    opt.north_deg = b->require_number("north", {-90.0, 90.0});
    opt.west_deg = b->require_number("west", {-180.0, 180.0});
    opt.east_deg = b->require_number("east", {-180.0, 180.0});
  }
  const std::string interpolation = p.choice("interpolation", {"linear", "nearest"}, "linear");
  const int neighbors = static_cast<int>(p.integer("neighbors", 4, {1, 16}));
  const std::string origin = p.choice("time_origin", {"scenario", "data"}, "scenario");
  const std::string outside = p.choice("outside_time", {"clamp", "error", "wrap"}, "clamp");

  // Bad data is bad input (exit 2), located on the parameter that named the file(s).
  windfield::WindField f;
  try {
    f = read_grib2_wind(opt);
  } catch (const sdk::ParamError&) {
    throw;
  } catch (const std::exception& e) {
    p.fail(p.has("file") ? "file" : "files", e.what());
  }
  f.set_interpolation(interpolation == "nearest" ? windfield::Interpolation::nearest
                                                 : windfield::Interpolation::linear);
  f.set_neighbors(neighbors);
  f.set_time_outside(outside == "error"  ? windfield::TimeOutside::error
                     : outside == "wrap" ? windfield::TimeOutside::wrap
                                         : windfield::TimeOutside::clamp);
  origin_ =
      origin == "data" ? f.times().front() : static_cast<double>(context.scenario.start_unix_s);
  field_ = std::move(f);
  if (context.log.enabled(sdk::LogLevel::info)) {
    context.log.info("wind.grib2: " + std::to_string(field_.records()) + " records (" +
                     sdk::format_utc_time(field_.times().front()) + " .. " +
                     sdk::format_utc_time(field_.times().back()) + ") x " +
                     std::to_string(field_.locations()) + " points from " +
                     std::to_string(opt.files.size()) + " file(s)");
  }
}

sdk::WindVector Grib2Wind::wind(const sdk::WindQuery& q) const {
  return field_.sample(q.position, q.altitude_m, origin_ + q.time_s);
}

}  // namespace vertisim::plugins
