#pragma once
// The subcommands of `vertisim`, one function each; main.cpp only parses the command line.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/scenario.hpp"

namespace vertisim::app {

struct GlobalOptions {
  std::string log_level = "info";
  std::vector<std::filesystem::path> plugin_paths;
};

struct ScenarioOptions {
  std::filesystem::path file;
  std::vector<std::string> overrides;  // --set key.path=value
  std::optional<std::uint64_t> seed;   // --seed
};

struct RunCommandOptions {
  std::optional<std::filesystem::path> output_dir;
  bool no_outputs = false;
};

// Loads the scenario with --set and --seed applied (--seed wins over a --set seed=...).
config::Scenario load(const ScenarioOptions& options);

int run_command(const GlobalOptions& global, const ScenarioOptions& scenario,
                const RunCommandOptions& options);
int validate_command(const GlobalOptions& global, const ScenarioOptions& scenario);
int plugins_command(const GlobalOptions& global, const std::string& scenario_file);

}  // namespace vertisim::app
