#pragma once
// Time stamps of wind data (ISO-8601 UTC text and unix seconds) and data-file paths.

#include <optional>
#include <string>
#include <string_view>

namespace vertisim::plugins::windfield {

// Days since 1970-01-01 of a proleptic Gregorian date.
long long days_from_civil(long long year, unsigned month, unsigned day);

// Parses "2019-01-01T00:00:00Z", "2019-01-01 00:00", "2019-01-01T01:00:00+02:00",
// "2019-01-01" (midnight) or plain unix seconds ("1546300800"). Without an offset the time is
// UTC. std::nullopt if malformed.
std::optional<double> parse_time(std::string_view text);

// "2019-01-01T00:00:00Z" (whole seconds).
std::string format_time(double unix_s);

// `path` as given, or relative to the folder of `scenario_file` when it is relative and the
// scenario came from a file (ScenarioInfo::source_file).
std::string resolve_data_path(const std::string& path, const std::string& scenario_file);

}  // namespace vertisim::plugins::windfield
