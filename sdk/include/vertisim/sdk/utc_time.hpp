#pragma once
// ISO 8601 UTC dates and date-times to unix seconds and back, by civil-calendar arithmetic
// (proleptic Gregorian calendar; independent of the TZ environment and of the C library's time
// functions). One implementation for the host (scenario `start`, `vertisim fly --depart`) and the
// plugins (demand.csv times, wind data time stamps, output sinks).
//
// Accepted forms (the 'T' may also be 't' or a space; seconds are optional; a fraction of a
// second, after '.' or ',', needs the seconds; 'Z'/'z' or a UTC offset "+02:00", "-0700" or
// "+02" may follow the time; no suffix means UTC):
//   2019-07-01              2019-07-01T06:30:00Z       2019-07-01 06:30
//   2019-07-01T06:30Z       2019-07-01T08:30:00+02:00  2019-07-01T06:30:00.25Z
// Years 0000..9999; every field is range-checked (2019-02-29, 24:00 and 23:59:60 are rejected;
// offsets up to ±23:59). Nothing else is accepted: no surrounding spaces, no plain unix seconds
// (a caller that also takes those checks for a number first).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "vertisim/sdk/abi.hpp"

namespace vertisim::sdk {

// Days since 1970-01-01 of the civil date year-month-day (month 1..12, day 1..31; not checked).
VERTISIM_SDK_EXPORT std::int64_t days_from_civil(std::int64_t year, int month, int day);

// How parse_utc_time words its reason.
enum class UtcReason {
  // Self-contained, naming the text: "day 29 in '2019-02-29' does not exist in 2019-02",
  // "expected a UTC date or date-time such as 2019-07-01 or 2019-07-01T06:30:00Z, found 'x'".
  with_text,
  // For a caller that quotes the text itself ("cannot read the date-time '...'"):
  // "day 29 does not exist in 2019-02".
  without_text,
};

// Unix seconds of `text` (with the fraction of a second, if written), or std::nullopt with a
// one-line reason in `why` (when not null), worded as `reason` says.
VERTISIM_SDK_EXPORT std::optional<double> parse_utc_time(std::string_view text,
                                                         std::string* why = nullptr,
                                                         UtcReason reason = UtcReason::with_text);

// "2019-07-01T06:30:00Z" for unix seconds: the whole second at or before `unix_s` (floor). Years
// past 9999 get more digits, years before 0000 a minus sign ("-0001-12-31T00:00:00Z"); NaN, an
// infinity or a value beyond ±9.2e18 s gives "invalid time".
VERTISIM_SDK_EXPORT std::string format_utc_time(double unix_s);

}  // namespace vertisim::sdk
