#include "csv_demand.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

namespace vertisim::plugins {
namespace {

namespace fs = std::filesystem;

struct Field {
  std::string text;
  int column = 0;  // 1-based, where the field starts in the line
};

bool is_space(char c) {
  return c == ' ' || c == '\t';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Splits one line at commas; a field may be quoted, with "" for a quote. Returns false (and the
// column in `bad_column`) for an unterminated quote or text after a closing quote.
bool split(std::string_view line, std::vector<Field>& fields, int& bad_column) {
  fields.clear();
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && is_space(line[i])) ++i;
    Field field;
    field.column = static_cast<int>(i) + 1;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field.text += '"';
            i += 2;
            continue;
          }
          ++i;
          closed = true;
          break;
        }
        field.text += line[i++];
      }
      while (i < line.size() && is_space(line[i])) ++i;
      if (!closed || (i < line.size() && line[i] != ',')) {
        bad_column = field.column;
        return false;
      }
    } else {
      const std::size_t end = std::min(line.find(',', i), line.size());
      field.text = std::string(trim(line.substr(i, end - i)));
      i = end;
    }
    fields.push_back(std::move(field));
    if (i >= line.size()) return true;
    ++i;  // the comma
  }
}

std::string format_seconds(double s) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, s);
  return (ec == std::errc() ? std::string(buffer, end) : std::to_string(s)) + " s";
}

// Reads exactly `digits` decimal digits at text[pos].
bool read_digits(std::string_view text, std::size_t& pos, int digits, int& value) {
  if (pos + static_cast<std::size_t>(digits) > text.size()) return false;
  value = 0;
  for (int i = 0; i < digits; ++i) {
    const char c = text[pos + static_cast<std::size_t>(i)];
    if (c < '0' || c > '9') return false;
    value = value * 10 + (c - '0');
  }
  pos += static_cast<std::size_t>(digits);
  return true;
}

bool is_leap(std::int64_t year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

unsigned days_in_month(std::int64_t year, unsigned month) {
  static constexpr unsigned kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap(year) ? 29 : kDays[month - 1];
}

// "1234-12-31" at the start of `text`.
bool looks_like_date(std::string_view text) {
  if (text.size() < 10 || text[4] != '-' || text[7] != '-') return false;
  for (std::size_t i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (text[i] < '0' || text[i] > '9') return false;
  return true;
}

}  // namespace

std::int64_t CsvDemand::days_from_civil(std::int64_t year, unsigned month, unsigned day) {
  // Count from 0000-03-01 so that the leap day ends each 4/100/400-year cycle.
  const std::int64_t y = month <= 2 ? year - 1 : year;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t year_of_era = y - era * 400;                           // [0, 399]
  const std::int64_t month_from_march = month > 2 ? month - 3 : month + 9;  // [0, 11]
  const std::int64_t day_of_year = (153 * month_from_march + 2) / 5 + day - 1;
  const std::int64_t day_of_era =
      year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;  // 719468: days from 0000-03-01 to 1970-01-01
}

std::optional<double> CsvDemand::parse_utc(std::string_view text, std::string* why) {
  auto bad = [why](std::string problem) -> std::optional<double> {
    if (why) *why = std::move(problem);
    return std::nullopt;
  };
  std::size_t pos = 0;
  int year = 0, month = 0, day = 0;
  if (!read_digits(text, pos, 4, year) || pos >= text.size() || text[pos++] != '-' ||
      !read_digits(text, pos, 2, month) || pos >= text.size() || text[pos++] != '-' ||
      !read_digits(text, pos, 2, day))
    return bad("expected a date YYYY-MM-DD");
  if (month < 1 || month > 12) return bad("month " + std::to_string(month) + " is not 1..12");
  if (day < 1 || static_cast<unsigned>(day) > days_in_month(year, static_cast<unsigned>(month)))
    return bad("day " + std::to_string(day) + " does not exist in " + std::to_string(year) + "-" +
               (month < 10 ? "0" : "") + std::to_string(month));
  double seconds_of_day = 0.0;
  if (pos < text.size()) {
    if (text[pos] != 'T' && text[pos] != 't' && text[pos] != ' ')
      return bad("expected 'T' between date and time");
    ++pos;
    int hour = 0, minute = 0, second = 0;
    if (!read_digits(text, pos, 2, hour) || pos >= text.size() || text[pos++] != ':' ||
        !read_digits(text, pos, 2, minute))
      return bad("expected a time hh:mm or hh:mm:ss");
    double fraction = 0.0;
    if (pos < text.size() && text[pos] == ':') {
      ++pos;
      if (!read_digits(text, pos, 2, second)) return bad("expected seconds ss after hh:mm:");
      if (pos < text.size() && text[pos] == '.') {
        const std::size_t start = pos;
        ++pos;
        while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9') ++pos;
        if (pos == start + 1) return bad("expected digits after the decimal point");
        std::from_chars(text.data() + start, text.data() + pos, fraction);
      }
    }
    if (hour > 23) return bad("hour " + std::to_string(hour) + " is not 0..23");
    if (minute > 59) return bad("minute " + std::to_string(minute) + " is not 0..59");
    if (second > 59) return bad("second " + std::to_string(second) + " is not 0..59");
    seconds_of_day = hour * 3600.0 + minute * 60.0 + second + fraction;
    if (pos < text.size()) {
      const char zone = text[pos++];
      if (zone == 'Z' || zone == 'z') {
        // UTC
      } else if (zone == '+' || zone == '-') {
        int offset_h = 0, offset_m = 0;
        if (!read_digits(text, pos, 2, offset_h)) return bad("expected a UTC offset +hh:mm");
        if (pos < text.size() && text[pos] == ':') ++pos;
        if (!read_digits(text, pos, 2, offset_m)) return bad("expected a UTC offset +hh:mm");
        if (offset_h > 23 || offset_m > 59) return bad("UTC offset out of range");
        const double offset = offset_h * 3600.0 + offset_m * 60.0;
        seconds_of_day -= zone == '+' ? offset : -offset;  // local = UTC + offset
      } else {
        return bad("expected 'Z' or a UTC offset after the time");
      }
    }
  }
  if (pos != text.size()) return bad("unexpected text after the date-time");
  const std::int64_t days =
      days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day));
  return static_cast<double>(days) * 86400.0 + seconds_of_day;
}

void CsvDemand::fail(int line, int column, std::string problem, std::string hint) const {
  throw sdk::ParamError(sdk::SourceMark{file_, line, column}, "", std::move(problem),
                        std::move(hint));
}

void CsvDemand::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  const std::string written = params.require_string("file");
  if (written.empty()) params.fail("file", "the file name is empty");
  fs::path path(written);
  if (path.is_relative() && !context.scenario.source_file.empty())
    path = fs::path(context.scenario.source_file).parent_path() / path;
  file_ = path.lexically_normal().string();
  rows_.clear();

  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    params.fail("file", "cannot open '" + file_ + "': " + std::strerror(error),
                fs::path(written).is_relative()
                    ? "a relative path is resolved against the scenario file's folder"
                    : "");
  }

  const double start = static_cast<double>(context.scenario.start_unix_s);
  std::string text;
  std::vector<Field> fields;
  int line_number = 0;
  int time_index = -1, origin_index = -1, destination_index = -1;
  std::size_t columns = 0;
  bool header_seen = false;
  double previous_time = 0.0;
  int previous_line = 0;  // 0: no row yet
  while (std::getline(in, text)) {
    ++line_number;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (line_number == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 BOM
    const std::string_view content = trim(text);
    if (content.empty() || content.front() == '#') continue;
    int bad_column = 0;
    if (!split(text, fields, bad_column))
      fail(line_number, bad_column, "unterminated quote or text after a closing quote");

    if (!header_seen) {
      header_seen = true;
      columns = fields.size();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        int* slot = fields[i].text == "time"          ? &time_index
                    : fields[i].text == "origin"      ? &origin_index
                    : fields[i].text == "destination" ? &destination_index
                                                      : nullptr;
        if (slot == nullptr) continue;
        if (*slot >= 0)
          fail(line_number, fields[i].column, "column '" + fields[i].text + "' appears twice");
        *slot = static_cast<int>(i);
      }
      for (const auto& [index, name] : {std::pair{time_index, "time"},
                                        {origin_index, "origin"},
                                        {destination_index, "destination"}}) {
        if (index < 0)
          fail(line_number, 1, std::string("the header lacks the column '") + name + "'",
               "expected a header line such as time,origin,destination");
      }
      continue;
    }

    if (fields.size() != columns) {
      const int column =
          fields.size() < columns ? static_cast<int>(text.size()) + 1 : fields[columns].column;
      fail(line_number, column,
           "the row has " + std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(columns),
           fields.size() < columns ? "a column is missing" : "remove the extra field");
    }
    const Field& time_field = fields[static_cast<std::size_t>(time_index)];
    const Field& origin_field = fields[static_cast<std::size_t>(origin_index)];
    const Field& destination_field = fields[static_cast<std::size_t>(destination_index)];

    Row row;
    row.line = line_number;
    row.time_column = time_field.column;
    row.origin_column = origin_field.column;
    row.destination_column = destination_field.column;
    const std::string& t = time_field.text;
    if (t.empty()) fail(line_number, time_field.column, "the time is missing");
    if (looks_like_date(t)) {
      std::string why;
      const auto utc = parse_utc(t, &why);
      if (!utc) fail(line_number, time_field.column, "cannot read the date-time '" + t + "'", why);
      row.time_s = *utc - start;
    } else {
      double value = 0.0;
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
      if (ec != std::errc() || end != t.data() + t.size())
        fail(line_number, time_field.column, "cannot read the time '" + t + "'",
             "expected seconds since the scenario start (e.g. 75.5) or an ISO-8601 UTC "
             "date-time (e.g. 2019-07-01T06:30:00Z)");
      if (!std::isfinite(value))
        fail(line_number, time_field.column, "the time '" + t + "' is not a finite number");
      row.time_s = value;
    }
    if (row.time_s < 0.0)
      fail(line_number, time_field.column,
           "the time " + format_seconds(row.time_s) + " is before the scenario start",
           looks_like_date(t)
               ? "the scenario starts at Unix time " + std::to_string(context.scenario.start_unix_s)
               : std::string());
    if (previous_line > 0 && row.time_s < previous_time)
      fail(line_number, time_field.column,
           "the time " + format_seconds(row.time_s) + " is earlier than the " +
               format_seconds(previous_time) + " of line " + std::to_string(previous_line),
           "rows must be sorted by time");
    row.origin = origin_field.text;
    row.destination = destination_field.text;
    if (row.origin.empty()) fail(line_number, origin_field.column, "the origin is missing");
    if (row.destination.empty())
      fail(line_number, destination_field.column, "the destination is missing");
    if (row.origin == row.destination)
      fail(line_number, destination_field.column,
           "origin and destination are both '" + row.origin + "'");
    previous_time = row.time_s;
    previous_line = line_number;
    rows_.push_back(std::move(row));
  }
  if (in.bad()) params.fail("file", "cannot read '" + file_ + "': " + std::strerror(errno));
  if (!header_seen)
    fail(line_number + 1, 1, "the file has no header line",
         "expected a header line such as time,origin,destination");
}

std::vector<sdk::PassengerRequest> CsvDemand::generate(const sdk::NetworkInfo& network,
                                                       double horizon_s) {
  std::map<std::string, int, std::less<>> index;
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < network.vertiports.size(); ++i) {
    index.emplace(network.vertiports[i].id, static_cast<int>(i));
    ids.push_back(network.vertiports[i].id);
  }
  auto resolve = [&](const std::string& id, int line, int column) {
    const auto it = index.find(id);
    if (it != index.end()) return it->second;
    const auto guess = sdk::closest_match(id, ids);
    std::string known;
    for (const auto& k : ids) known += (known.empty() ? "" : ", ") + k;
    fail(line, column, "unknown vertiport '" + id + "'",
         (guess ? "did you mean '" + *guess + "'? " : std::string()) + "(vertiports: " + known +
             ")");
  };

  std::vector<sdk::PassengerRequest> out;
  out.reserve(rows_.size());
  for (const Row& row : rows_) {
    if (!(row.time_s < horizon_s))
      fail(row.line, row.time_column,
           "the time " + format_seconds(row.time_s) + " is not before the horizon (" +
               format_seconds(horizon_s) + ")");
    out.push_back({row.time_s, resolve(row.origin, row.line, row.origin_column),
                   resolve(row.destination, row.line, row.destination_column)});
  }
  // The file is sorted by time; order equal times by origin, then destination.
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    if (a.arrival_time_s != b.arrival_time_s) return a.arrival_time_s < b.arrival_time_s;
    if (a.origin != b.origin) return a.origin < b.origin;
    return a.destination < b.destination;
  });
  return out;
}

}  // namespace vertisim::plugins
