#pragma once
// ISO 8601 UTC dates and date-times to unix seconds, by civil-calendar arithmetic (proleptic
// Gregorian calendar; independent of the TZ environment and of the C library's time functions).
//
// Accepted forms (the 'T' may be a space or 't'; seconds are optional; 'Z' or an offset
// "+02:00" / "-0700" may follow the time, no suffix means UTC):
//   2019-07-01            2019-07-01T06:30:00Z      2019-07-01 06:30
//   2019-07-01T06:30Z     2019-07-01T08:30:00+02:00
// Years 0000..9999; fields are range-checked (2019-02-29 is rejected); fractional seconds are not
// accepted (simulation start times are whole seconds).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace vertisim::config {

// Days since 1970-01-01 of the civil date year-month-day (month 1..12, day 1..31).
std::int64_t days_from_civil(std::int64_t year, int month, int day);

// Unix seconds of `text`, or std::nullopt with the reason in `why`.
std::optional<std::int64_t> parse_utc_time(std::string_view text, std::string* why = nullptr);

}  // namespace vertisim::config
