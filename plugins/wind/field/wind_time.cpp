#include "wind_time.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::plugins::windfield {

std::optional<double> parse_time(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  if (s.empty()) return std::nullopt;
  // Plain unix seconds: a number without '-' after the first character.
  if (s.find('-', 1) == std::string_view::npos && s.find(':') == std::string_view::npos) {
    double v = 0.0;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || end != last || !std::isfinite(v)) return std::nullopt;
    return v;
  }
  return sdk::parse_utc_time(s);
}

std::string resolve_data_path(const std::string& path, const std::string& scenario_file) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || scenario_file.empty()) return path;
  return (std::filesystem::path(scenario_file).parent_path() / p).string();
}

}  // namespace vertisim::plugins::windfield
