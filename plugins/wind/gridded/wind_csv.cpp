#include "wind_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <vector>

#include "vertisim/sdk/params.hpp"
#include "vertisim/sdk/text_lines.hpp"
#include "vertisim/sdk/units.hpp"
#include "vertisim/sdk/utc_time.hpp"
#include "vertisim/sdk/wind_model.hpp"
#include "wind_time.hpp"

namespace vertisim::plugins::windfield {
namespace {

constexpr std::size_t kMaxQuoted = 60;      // characters of a value quoted in a message
constexpr double kMinTime = -2208988800.0;  // 1900-01-01T00:00Z
constexpr double kMaxTime = 7258118400.0;   // 2200-01-01T00:00Z

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

void split(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

enum Col { kTime, kLat, kLon, kAlt, kSpeed, kDir, kU, kV, kColCount };
constexpr const char* kColNames[kColCount] = {"time",  "lat",       "lon", "altitude",
                                              "speed", "direction", "u",   "v"};

std::optional<Col> column_of(const std::string& name) {
  if (name == "time") return kTime;
  if (name == "lat" || name == "latitude") return kLat;
  if (name == "lon" || name == "longitude") return kLon;
  if (name == "altitude" || name == "alt") return kAlt;
  if (name == "speed") return kSpeed;
  if (name == "direction" || name == "dir" || name == "from") return kDir;
  if (name == "u") return kU;
  if (name == "v") return kV;
  return std::nullopt;
}

sdk::Dimension dimension_of(Col c) {
  switch (c) {
    case kAlt: return sdk::Dimension::length;
    case kLat:
    case kLon:
    case kDir: return sdk::Dimension::angle;
    default: return sdk::Dimension::speed;
  }
}

// A value quoted in a message: at most kMaxQuoted characters of it, so that a huge field does
// not make a huge message.
std::string clip(std::string_view s) {
  if (s.size() <= kMaxQuoted) return std::string(s);
  return std::string(s.substr(0, kMaxQuoted)) + "... (" + std::to_string(s.size()) + " characters)";
}

// The accepted range of a column's values in SI (radians for angles), and how to say it.
struct ColumnRange {
  double min, max;
  const char* text;
};
ColumnRange range_of(int c) {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  switch (c) {
    case kLat: return {-90.0 * deg, 90.0 * deg, "[-90, 90] deg"};
    case kLon: return {-180.0 * deg, 360.0 * deg, "[-180, 360] deg"};
    case kAlt: return {-500.0, 50000.0, "[-500, 50000] m"};
    case kDir: return {-360.0 * deg, 360.0 * deg, "[-360, 360] deg"};
    case kSpeed: return {0.0, 200.0, "[0, 200] m/s"};
    default: return {-200.0, 200.0, "[-200, 200] m/s"};  // u, v
  }
}

struct Reader {
  std::string name;
  std::size_t line = 0;
  const std::string* text = nullptr;  // the line being read, for the column of a field

  // 1-based column of `field` in the current line (1 when it is not a view into it).
  int column_of(std::string_view field) const {
    if (text == nullptr || field.data() < text->data() ||
        field.data() > text->data() + text->size())
      return 1;
    return static_cast<int>(field.data() - text->data()) + 1;
  }

  // "<file>:<line>:<column>: <what>", as the demand CSV reader writes its errors.
  [[noreturn]] void fail(const std::string& what, int column = 1) const {
    throw sdk::ParamError(sdk::SourceMark{name, static_cast<int>(line), column}, "", what);
  }
  [[noreturn]] void fail_at(std::string_view field, Col c, const std::string& what) const {
    fail("column '" + std::string(kColNames[c]) + "': " + what, column_of(field));
  }

  double unit_factor(Col c, std::string_view unit) const {
    const auto u = sdk::find_unit(std::string(unit));
    const sdk::Dimension dim = dimension_of(c);
    if (!u || u->dimension != dim) {
      std::string known;
      for (auto s : sdk::units_of(dim)) known += (known.empty() ? "" : ", ") + std::string(s);
      fail("unknown unit '" + clip(unit) + "' for column '" + kColNames[c] + "' (known: " + known +
           ")");
    }
    if ((c == kLat || c == kLon) && u->symbol != "deg")
      fail("column '" + std::string(kColNames[c]) + "' must be in degrees");
    return u->to_si;
  }

  // The value of `field` times `factor` (to SI), range-checked.
  double number(std::string_view field, Col c, double factor = 1.0) const {
    if (field.empty())
      fail("missing value in column '" + std::string(kColNames[c]) + "'", column_of(field));
    double v = 0.0;
    const char* first = field.data();
    const char* last = field.data() + field.size();
    if (*first == '+') ++first;
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || end != last)
      fail_at(field, c, "'" + clip(field) + "' is not a number");
    if (!std::isfinite(v)) fail_at(field, c, "'" + clip(field) + "' is not a finite number");
    const double si = v * factor;
    const ColumnRange range = range_of(c);
    if (!(si >= range.min && si <= range.max))
      fail_at(field, c, "value " + clip(field) + " is out of range; expected " + range.text);
    return si;
  }
};

using Key = std::tuple<double, double, double>;  // lat, lon, altitude (SI)

}  // namespace

WindField read_wind_csv(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw sdk::ParamError(sdk::SourceMark{path, 0, 0}, "", "is a folder, not a wind CSV file");
  if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxFileBytes)
    throw sdk::ParamError(
        sdk::SourceMark{path, 0, 0}, "",
        "the wind file has " + std::to_string(size >> 20) + " MiB, beyond the reader's limit of " +
            std::to_string(kMaxFileBytes >> 20) + " MiB; crop it in time or space");
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open wind file");
  return read_wind_csv(in, path);
}

WindField read_wind_csv(std::istream& in, const std::string& name) {
  Reader r{name, 0};
  std::string text;
  r.text = &text;
  std::size_t total_bytes = 0;
  std::vector<std::string_view> fields;
  int index[kColCount];
  std::fill(std::begin(index), std::end(index), -1);
  double factor[kColCount];
  std::fill(std::begin(factor), std::end(factor), 1.0);
  std::string comment_unit[kColCount];
  bool have_header = false;
  std::size_t columns = 0;
  bool polar = true;

  // First time group: the point set.
  std::vector<Key> first_keys;
  std::set<Key> first_set;
  std::vector<std::size_t> first_slot;  // slot of the first time's i-th row
  std::vector<sdk::WindVector> group;   // this time's values, slot order
  std::vector<char> seen;
  std::map<Key, std::size_t> slot_of;  // after the first group
  std::vector<Key> slot_keys;
  std::size_t slots = 0;
  std::vector<double> times;
  std::vector<float> u_all, v_all;
  std::size_t expected = 0;  // fast path: rows in the first group's order
  std::size_t group_count = 0;
  std::size_t group_line = 0;
  double current_time = 0.0;
  // Filled when the first group closes.
  std::vector<double> lats, lons, alts;
  std::vector<sdk::GeoPoint> horizontal;
  bool rectilinear = false;

  const auto close_first_group = [&] {
    // Levels and locations of the first time; check the H × K structure.
    std::set<double> alt_set, lat_set, lon_set;
    std::vector<std::pair<double, double>> hp;
    std::set<std::pair<double, double>> hp_set;
    for (const Key& k : first_keys) {
      alt_set.insert(std::get<2>(k));
      lat_set.insert(std::get<0>(k));
      lon_set.insert(std::get<1>(k));
      if (hp_set.insert({std::get<0>(k), std::get<1>(k)}).second)
        hp.push_back({std::get<0>(k), std::get<1>(k)});
    }
    alts.assign(alt_set.begin(), alt_set.end());
    rectilinear = lat_set.size() * lon_set.size() == hp.size();
    const std::size_t n_h = hp.size();
    if (n_h * alts.size() != first_keys.size()) {
      r.line = group_line;
      r.fail("every location must have the same altitude levels (" + std::to_string(n_h) +
             " locations, " + std::to_string(alts.size()) + " levels, but " +
             std::to_string(first_keys.size()) + " points at the first time)");
    }
    std::map<std::pair<double, double>, std::size_t> h_of;
    if (rectilinear) {
      lats.assign(lat_set.begin(), lat_set.end());
      lons.assign(lon_set.begin(), lon_set.end());
      for (std::size_t i = 0; i < lats.size(); ++i)
        for (std::size_t j = 0; j < lons.size(); ++j)
          h_of[{lats[i], lons[j]}] = i * lons.size() + j;
    } else {
      for (std::size_t h = 0; h < hp.size(); ++h) {
        h_of[hp[h]] = h;
        horizontal.push_back(sdk::GeoPoint{hp[h].first, hp[h].second});
      }
    }
    slots = first_keys.size();
    slot_keys.assign(slots, Key{});
    std::vector<sdk::WindVector> ordered(slots);
    for (std::size_t i = 0; i < first_keys.size(); ++i) {
      const Key& k = first_keys[i];
      const std::size_t level = static_cast<std::size_t>(
          std::lower_bound(alts.begin(), alts.end(), std::get<2>(k)) - alts.begin());
      const std::size_t s = level * n_h + h_of[{std::get<0>(k), std::get<1>(k)}];
      slot_keys[s] = k;
      slot_of[k] = s;
      first_slot.push_back(s);
      ordered[s] = group[i];
    }
    first_set.clear();
    for (const auto& w : ordered) {
      u_all.push_back(static_cast<float>(w.east));
      v_all.push_back(static_cast<float>(w.north));
    }
    group.assign(slots, sdk::WindVector{});
    seen.assign(slots, 0);
  };

  const auto close_group = [&] {
    if (times.size() == 1) {
      close_first_group();
      return;
    }
    if (group_count != slots) {
      for (std::size_t s = 0; s < slots; ++s) {
        if (!seen[s]) {
          const Key& k = slot_keys[s];
          r.fail("time " + sdk::format_utc_time(current_time) + " (from line " +
                 std::to_string(group_line) + ") lacks point (" + std::to_string(std::get<0>(k)) +
                 ", " + std::to_string(std::get<1>(k)) + ", " + std::to_string(std::get<2>(k)) +
                 " m) present at the first time");
        }
      }
    }
    for (std::size_t s = 0; s < slots; ++s) {
      u_all.push_back(static_cast<float>(group[s].east));
      v_all.push_back(static_cast<float>(group[s].north));
    }
    std::fill(seen.begin(), seen.end(), 0);
  };

  for (sdk::LineRead status;
       (status = sdk::read_line_within(in, text, total_bytes, {kMaxLineBytes, kMaxFileBytes})) !=
       sdk::LineRead::end;) {
    ++r.line;
    if (status == sdk::LineRead::input_too_large)
      r.fail("the wind file is larger than " + std::to_string(kMaxFileBytes >> 20) +
             " MiB, the reader's limit; crop it in time or space");
    if (status == sdk::LineRead::line_too_long)
      r.fail("line longer than " + std::to_string(kMaxLineBytes) +
             " characters, the reader's limit (is this a wind CSV file?)");
    const std::string_view line = trim(text);
    if (line.empty()) continue;
    if (line.front() == '#') {
      // "# units: altitude=ft speed=mph"
      std::string_view body = trim(line.substr(1));
      if (lower(body.substr(0, 6)) == "units:") {
        body = trim(body.substr(6));
        std::size_t pos = 0;
        while (pos < body.size()) {
          std::size_t end = body.find_first_of(" ,;\t", pos);
          if (end == std::string_view::npos) end = body.size();
          const std::string_view item = body.substr(pos, end - pos);
          pos = end + 1;
          if (item.empty()) continue;
          const std::size_t eq = item.find('=');
          if (eq == std::string_view::npos)
            r.fail("units comment: expected name=unit, found '" + clip(item) + "'");
          const auto c = column_of(lower(trim(item.substr(0, eq))));
          if (!c) r.fail("units comment: unknown column '" + clip(item.substr(0, eq)) + "'");
          if (*c == kTime) r.fail("units comment: the time column has no unit");
          comment_unit[*c] = std::string(trim(item.substr(eq + 1)));
          r.unit_factor(*c, comment_unit[*c]);  // validates now, with this line's number
        }
      }
      continue;
    }
    split(line, fields);
    if (!have_header) {
      have_header = true;
      columns = fields.size();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        std::string label(fields[i]);
        std::string unit;
        const std::size_t open = label.find('[');
        if (open != std::string::npos) {
          const std::size_t close = label.find(']', open);
          if (close == std::string::npos)
            r.fail("unclosed '[' in column name '" + clip(label) + "'");
          unit = std::string(trim(std::string_view(label).substr(open + 1, close - open - 1)));
          label = std::string(trim(std::string_view(label).substr(0, open)));
        }
        const auto c = column_of(lower(label));
        if (!c) continue;  // extra column
        if (index[*c] >= 0) r.fail("column '" + std::string(kColNames[*c]) + "' appears twice");
        index[*c] = static_cast<int>(i);
        if (!unit.empty()) {
          if (*c == kTime) r.fail("the time column takes no unit");
          comment_unit[*c] = unit;
        }
      }
      for (Col c : {kTime, kLat, kLon}) {
        if (index[c] < 0) r.fail(std::string("missing column '") + kColNames[c] + "'");
      }
      const bool has_polar = index[kSpeed] >= 0 || index[kDir] >= 0;
      const bool has_uv = index[kU] >= 0 || index[kV] >= 0;
      if (has_polar && has_uv) r.fail("give either speed,direction or u,v columns, not both");
      if (!has_polar && !has_uv) r.fail("missing columns: speed,direction or u,v");
      polar = has_polar;
      const Col needed[2] = {polar ? kSpeed : kU, polar ? kDir : kV};
      for (Col c : needed) {
        if (index[c] < 0) r.fail(std::string("missing column '") + kColNames[c] + "'");
      }
      for (int c = kLat; c < kColCount; ++c) {
        if (index[c] < 0) continue;
        const std::string& unit = comment_unit[c];
        if (!unit.empty()) {
          factor[c] = r.unit_factor(static_cast<Col>(c), unit);
        } else {
          factor[c] = dimension_of(static_cast<Col>(c)) == sdk::Dimension::angle
                          ? r.unit_factor(static_cast<Col>(c), "deg")
                          : 1.0;
        }
      }
      continue;
    }
    if (fields.size() != columns)
      r.fail("expected " + std::to_string(columns) + " fields, found " +
             std::to_string(fields.size()));
    const std::string_view time_text = fields[index[kTime]];
    const auto t = parse_time(time_text);
    if (!t)
      r.fail_at(time_text, kTime,
                "'" + clip(time_text) + "' is not an ISO-8601 time or unix seconds");
    if (!(*t >= kMinTime && *t <= kMaxTime))
      r.fail_at(time_text, kTime,
                "'" + clip(time_text) +
                    "' is out of range; expected a time from 1900-01-01 to 2200-01-01 (unix "
                    "seconds -2208988800 to 7258118400)");
    // Latitudes and longitudes stay in degrees (their factor, to radians, is for the check).
    const double lat = r.number(fields[index[kLat]], kLat, factor[kLat]) / factor[kLat];
    const double lon = r.number(fields[index[kLon]], kLon, factor[kLon]) / factor[kLon];
    const double alt = index[kAlt] >= 0 ? r.number(fields[index[kAlt]], kAlt, factor[kAlt]) : 0.0;
    sdk::WindVector w;
    if (polar) {
      const std::string_view speed_text = fields[index[kSpeed]];
      if (!speed_text.empty() && speed_text.front() == '-')
        r.fail_at(speed_text, kSpeed, "negative speed " + clip(speed_text));
      const double speed = r.number(speed_text, kSpeed, factor[kSpeed]);
      const double dir = r.number(fields[index[kDir]], kDir, factor[kDir]);
      w = sdk::wind_from(speed, dir);
    } else {
      w = sdk::WindVector{r.number(fields[index[kU]], kU, factor[kU]),
                          r.number(fields[index[kV]], kV, factor[kV])};
    }
    const Key key{lat, lon, alt};

    if (times.empty() || *t != current_time) {
      if (!times.empty()) {
        if (*t < current_time)
          r.fail("time goes backwards: " + sdk::format_utc_time(*t) + " after " +
                 sdk::format_utc_time(current_time) + " (rows must be sorted by time)");
        close_group();
      }
      times.push_back(*t);
      current_time = *t;
      group_count = 0;
      group_line = r.line;
      expected = 0;
    }
    if (times.size() == 1) {
      if (!first_set.insert(key).second)
        r.fail("point (" + std::to_string(lat) + ", " + std::to_string(lon) +
               ") repeated at time " + sdk::format_utc_time(*t));
      first_keys.push_back(key);
      group.push_back(w);
      ++group_count;
      continue;
    }
    std::size_t s = 0;
    if (expected < first_keys.size() && first_keys[expected] == key) {
      s = first_slot[expected];
    } else {
      const auto it = slot_of.find(key);
      if (it == slot_of.end())
        r.fail("point (" + std::to_string(lat) + ", " + std::to_string(lon) + ", " +
               std::to_string(alt) + " m) is not among the points of the first time");
      s = it->second;
    }
    ++expected;
    if (seen[s])
      r.fail("point (" + std::to_string(lat) + ", " + std::to_string(lon) + ") repeated at time " +
             sdk::format_utc_time(*t));
    seen[s] = 1;
    group[s] = w;
    ++group_count;
  }
  if (!have_header) throw std::runtime_error(name + ": no header line (time,lat,lon,...)");
  if (times.empty()) throw std::runtime_error(name + ": no data rows");
  close_group();

  WindField f = rectilinear ? WindField::rectilinear(lats, lons, alts, times)
                            : WindField::scattered(horizontal, alts, times);
  std::copy(u_all.begin(), u_all.end(), f.u_data());
  std::copy(v_all.begin(), v_all.end(), f.v_data());
  return f;
}

}  // namespace vertisim::plugins::windfield
