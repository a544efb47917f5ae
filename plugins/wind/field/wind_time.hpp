#pragma once
// Time stamps of wind data (ISO-8601 UTC text or unix seconds) and data-file paths. Calendar
// arithmetic and formatting are the SDK's (vertisim/sdk/utc_time.hpp): sdk::days_from_civil,
// sdk::format_utc_time.

#include <optional>
#include <string>
#include <string_view>

namespace vertisim::plugins::windfield {

// Plain unix seconds ("1546300800", "1546300800.5") or any form of sdk::parse_utc_time
// ("2019-01-01T00:00:00Z", "2019-01-01 00:00", "2019-01-01T01:00:00+02:00", "2019-01-01" =
// midnight; no offset means UTC). Spaces, tabs and a CR around the text are ignored.
// std::nullopt if malformed.
std::optional<double> parse_time(std::string_view text);

// `path` as given, or relative to the folder of `scenario_file` when it is relative and the
// scenario came from a file (ScenarioInfo::source_file).
std::string resolve_data_path(const std::string& path, const std::string& scenario_file);

}  // namespace vertisim::plugins::windfield
