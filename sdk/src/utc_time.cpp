#include "vertisim/sdk/utc_time.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>
#include <utility>

namespace vertisim::sdk {
namespace {

bool is_leap(std::int64_t year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

int days_in_month(std::int64_t year, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap(year) ? 29 : kDays[month - 1];
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Reads exactly `count` digits at `pos`.
bool digits(std::string_view s, std::size_t& pos, std::size_t count, int& out) {
  if (pos + count > s.size()) return false;
  int value = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const char c = s[pos + i];
    if (!is_digit(c)) return false;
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

std::string two_digits(int value) {
  return (value < 10 ? "0" : "") + std::to_string(value);
}

// Inverse of days_from_civil.
void civil_from_days(std::int64_t z, std::int64_t& year, unsigned& month, unsigned& day) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const auto day_of_era = static_cast<unsigned>(z - era * 146097);  // [0, 146096]
  const unsigned year_of_era =
      (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const unsigned day_of_year =
      day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const unsigned shifted_month = (5 * day_of_year + 2) / 153;  // March = 0
  day = day_of_year - (153 * shifted_month + 2) / 5 + 1;
  month = shifted_month < 10 ? shifted_month + 3 : shifted_month - 9;
  year = static_cast<std::int64_t>(year_of_era) + era * 400 + (month <= 2 ? 1 : 0);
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

std::optional<double> parse_utc_time(std::string_view text, std::string* why, UtcReason reason) {
  const bool with_text = reason == UtcReason::with_text;
  auto quoted = [&] { return "'" + std::string(text) + "'"; };  // built only on failure
  auto fail = [&](std::string problem) -> std::optional<double> {
    if (why != nullptr) *why = std::move(problem);
    return std::nullopt;
  };
  // `part` + " in '<text>'" when the reason names the text: "day 29 in '2019-02-29'" + " does not
  // exist in 2019-02", "expected two digits of seconds in '2019-07-01T06:30:5'".
  auto in_text = [&](const std::string& part) {
    return with_text ? part + " in " + quoted() : part;
  };

  std::size_t pos = 0;
  int year = 0, month = 0, day = 0;
  if (!digits(text, pos, 4, year) || !expect(text, pos, '-') || !digits(text, pos, 2, month) ||
      !expect(text, pos, '-') || !digits(text, pos, 2, day)) {
    return fail("expected a UTC date or date-time such as 2019-07-01 or 2019-07-01T06:30:00Z" +
                (with_text ? ", found " + quoted() : std::string()));
  }
  if (month < 1 || month > 12)
    return fail(in_text("month " + std::to_string(month)) + " is not 1..12");
  if (day < 1 || day > days_in_month(year, month)) {
    return fail(in_text("day " + std::to_string(day)) + " does not exist in " +
                std::to_string(year) + "-" + two_digits(month));
  }
  std::int64_t seconds = days_from_civil(year, month, day) * 86400;
  if (pos == text.size()) return static_cast<double>(seconds);

  if (text[pos] != 'T' && text[pos] != 't' && text[pos] != ' ')
    return fail(in_text("expected 'T' or a space between the date and the time"));
  ++pos;
  int hour = 0, minute = 0, second = 0;
  if (!digits(text, pos, 2, hour) || !expect(text, pos, ':') || !digits(text, pos, 2, minute))
    return fail(in_text("expected a time hh:mm or hh:mm:ss after the date"));
  double fraction = 0.0;
  if (pos < text.size() && text[pos] == ':') {
    ++pos;
    if (!digits(text, pos, 2, second)) return fail(in_text("expected two digits of seconds"));
    if (pos < text.size() && (text[pos] == '.' || text[pos] == ',')) {
      ++pos;
      std::string decimal = "0.";
      while (pos < text.size() && is_digit(text[pos])) decimal += text[pos++];
      if (decimal.size() == 2) return fail(in_text("expected digits after the decimal point"));
      std::from_chars(decimal.data(), decimal.data() + decimal.size(), fraction);
    }
  } else if (pos < text.size() && (text[pos] == '.' || text[pos] == ',')) {
    return fail(in_text("a fraction of a second needs the seconds (hh:mm:ss.sss)"));
  }
  if (hour > 23) return fail(in_text("hour " + std::to_string(hour)) + " is not 0..23");
  if (minute > 59) return fail(in_text("minute " + std::to_string(minute)) + " is not 0..59");
  if (second > 59) return fail(in_text("second " + std::to_string(second)) + " is not 0..59");
  seconds += hour * 3600 + minute * 60 + second;

  if (pos < text.size()) {
    if (text[pos] == 'Z' || text[pos] == 'z') {
      ++pos;
    } else if (text[pos] == '+' || text[pos] == '-') {
      const int sign = text[pos] == '+' ? 1 : -1;
      ++pos;
      int offset_hour = 0, offset_minute = 0;
      if (!digits(text, pos, 2, offset_hour))
        return fail(in_text("expected a UTC offset such as +02:00, -0700 or +02"));
      if (pos < text.size()) {
        if (text[pos] == ':') ++pos;
        if (!digits(text, pos, 2, offset_minute))
          return fail(in_text("expected a UTC offset such as +02:00, -0700 or +02"));
      }
      if (offset_hour > 23 || offset_minute > 59)
        return fail(in_text("UTC offset") + " is out of range");
      // Local time = UTC + offset.
      seconds -= sign * (offset_hour * 3600 + offset_minute * 60);
    } else {
      return fail(in_text("expected 'Z' or a UTC offset such as +02:00 after the time"));
    }
    if (pos != text.size()) return fail(in_text("unexpected text after the time zone"));
  }
  return static_cast<double>(seconds) + fraction;
}

std::string format_utc_time(double unix_s) {
  if (!std::isfinite(unix_s) || std::abs(unix_s) > 9.2e18) return "invalid time";
  const auto t = static_cast<std::int64_t>(std::floor(unix_s));
  std::int64_t days = t / 86400;
  std::int64_t rem = t % 86400;
  if (rem < 0) {
    rem += 86400;
    --days;
  }
  std::int64_t year = 0;
  unsigned month = 0, day = 0;
  civil_from_days(days, year, month, day);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s%04lld-%02u-%02uT%02lld:%02lld:%02lldZ",
                year < 0 ? "-" : "", static_cast<long long>(year < 0 ? -year : year), month, day,
                static_cast<long long>(rem / 3600), static_cast<long long>(rem / 60 % 60),
                static_cast<long long>(rem % 60));
  return buffer;
}

}  // namespace vertisim::sdk
