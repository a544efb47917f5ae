#include "config/time_parse.hpp"

#include <cctype>

namespace vertisim::config {
namespace {

bool is_leap(std::int64_t year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

int days_in_month(std::int64_t year, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap(year) ? 29 : kDays[month - 1];
}

// Reads exactly `count` digits at `pos`.
bool digits(std::string_view s, std::size_t& pos, std::size_t count, int& out) {
  if (pos + count > s.size()) return false;
  int value = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const char c = s[pos + i];
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    value = value * 10 + (c - '0');
  }
  pos += count;
  out = value;
  return true;
}

bool expect(std::string_view s, std::size_t& pos, char c) {
  if (pos >= s.size() || s[pos] != c) return false;
  ++pos;
  return true;
}

}  // namespace

std::int64_t days_from_civil(std::int64_t year, int month, int day) {
  // Count years from March 1 so that the leap day is the last day of the (shifted) year; eras of
  // 400 years (146097 days) repeat exactly.
  const std::int64_t y = month <= 2 ? year - 1 : year;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const std::int64_t year_of_era = y - era * 400;                            // [0, 399]
  const std::int64_t shifted_month = month > 2 ? month - 3 : month + 9;      // March = 0
  const std::int64_t day_of_year = (153 * shifted_month + 2) / 5 + day - 1;  // [0, 365]
  const std::int64_t day_of_era =
      year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;  // [0, 146096]
  return era * 146097 + day_of_era - 719468;  // 719468 = days from 0000-03-01 to 1970-01-01
}

std::optional<std::int64_t> parse_utc_time(std::string_view text, std::string* why) {
  const std::string quoted = "'" + std::string(text) + "'";
  auto fail = [&](const std::string& reason) -> std::optional<std::int64_t> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  const std::string form =
      "expected a UTC date or date-time such as 2019-07-01 or 2019-07-01T06:30:00Z, found " +
      quoted;

  std::size_t pos = 0;
  int year = 0, month = 0, day = 0;
  if (!digits(text, pos, 4, year) || !expect(text, pos, '-') || !digits(text, pos, 2, month) ||
      !expect(text, pos, '-') || !digits(text, pos, 2, day)) {
    return fail(form);
  }
  if (month < 1 || month > 12)
    return fail("month " + std::to_string(month) + " in " + quoted + " is not in 1..12");
  if (day < 1 || day > days_in_month(year, month)) {
    return fail("day " + std::to_string(day) + " in " + quoted + " does not exist in " +
                std::to_string(year) + "-" + (month < 10 ? "0" : "") + std::to_string(month));
  }
  std::int64_t seconds = days_from_civil(year, month, day) * 86400;
  if (pos == text.size()) return seconds;

  if (text[pos] != 'T' && text[pos] != 't' && text[pos] != ' ') return fail(form);
  ++pos;
  int hour = 0, minute = 0, second = 0;
  if (!digits(text, pos, 2, hour) || !expect(text, pos, ':') || !digits(text, pos, 2, minute))
    return fail(form);
  if (pos < text.size() && text[pos] == ':') {
    ++pos;
    if (!digits(text, pos, 2, second)) return fail(form);
  }
  if (pos < text.size() && (text[pos] == '.' || text[pos] == ',')) {
    return fail("fractional seconds are not supported in " + quoted);
  }
  if (hour > 23 || minute > 59 || second > 59) {
    return fail("time of day in " + quoted + " is out of range (00:00:00 to 23:59:59)");
  }
  seconds += hour * 3600 + minute * 60 + second;

  if (pos == text.size()) return seconds;
  if (text[pos] == 'Z' || text[pos] == 'z') {
    ++pos;
  } else if (text[pos] == '+' || text[pos] == '-') {
    const int sign = text[pos] == '+' ? 1 : -1;
    ++pos;
    int off_hour = 0, off_minute = 0;
    if (!digits(text, pos, 2, off_hour)) return fail(form);
    if (pos < text.size() && text[pos] == ':') ++pos;
    if (!digits(text, pos, 2, off_minute)) return fail(form);
    if (off_hour > 23 || off_minute > 59) {
      return fail("UTC offset in " + quoted + " is out of range");
    }
    // Local time = UTC + offset.
    seconds -= sign * (off_hour * 3600 + off_minute * 60);
  } else {
    return fail(form);
  }
  if (pos != text.size()) return fail(form);
  return seconds;
}

}  // namespace vertisim::config
