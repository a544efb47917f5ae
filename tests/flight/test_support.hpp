#pragma once
// Helpers for the flight tests: parameter trees built in code, a plugin context around them,
// temporary files, and the study's route.

#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <utility>

#include "geo/great_circle.hpp"
#include "vertisim/sdk/params.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::test {

inline constexpr double kMile = 1609.344;
inline constexpr double kMph = kMile / 3600.0;
inline constexpr double kFoot = 0.3048;
inline constexpr double kDeg = 3.14159265358979323846 / 180.0;
inline const sdk::GeoPoint kMonterey{36.587, -121.843};

// B on the 13° course from Monterey at `miles`.
inline sdk::GeoPoint study_b(double miles) {
  return geo::destination(kMonterey, 13.0 * kDeg, miles * kMile);
}

inline sdk::ParamNode scalar(std::string text) {
  return sdk::ParamNode::make_scalar(std::move(text));
}

inline sdk::ParamNode map(std::initializer_list<std::pair<const char*, sdk::ParamNode>> entries) {
  sdk::ParamNode n = sdk::ParamNode::make_map();
  for (const auto& [k, v] : entries) n.set(k, v);
  return n;
}

inline sdk::ParamNode seq(std::initializer_list<sdk::ParamNode> items) {
  sdk::ParamNode n = sdk::ParamNode::make_sequence();
  for (const auto& i : items) n.items.push_back(i);
  return n;
}

// Configures `plugin` with `params` as its params map, then rejects unknown keys as the host
// does.
template <class Plugin>
void configure(Plugin& plugin, const sdk::ParamNode& params, std::uint64_t seed = 1,
               std::int64_t start_unix_s = 0, std::string scenario_file = {}) {
  sdk::ScenarioInfo info;
  info.name = "test";
  info.seed = seed;
  info.start_unix_s = start_unix_s;
  info.source_file = std::move(scenario_file);
  const sdk::Params view(params, "plugins.test.params");
  const sdk::PluginContext context{view, sdk::Log{}, info, "plugins.test", seed};
  plugin.configure(context);
  view.check_no_unknown_keys();
}

// A file under the system temp folder, removed at scope exit.
class TempFile {
 public:
  explicit TempFile(const std::string& suffix, const std::string& content = {}) {
    static std::atomic<int> counter{0};
    path_ =
        (std::filesystem::temp_directory_path() / ("vertisim_flight_" + std::to_string(::getpid()) +
                                                   "_" + std::to_string(counter++) + suffix))
            .string();
    if (!content.empty()) {
      std::ofstream out(path_);
      out << content;
    }
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace vertisim::test
