#pragma once
// The scenario of one variant of a comparison (`vertisim compare`, `vertisim sweep`): the
// scenario file with overrides, where overrides that swap a slot's plugin start that slot from
// the new plugin's default params — the params written for the old plugin would not fit it.

#include <filesystem>
#include <string>
#include <vector>

#include "config/scenario.hpp"

namespace vertisim::app {

// Every plugin slot of a scenario: wind, aircraft, charger, demand, dispatch, the planner (when
// named) and each output sink.
std::vector<const config::PluginChoice*> plugin_slots(const config::Scenario& scenario);

struct VariantScenario {
  config::Scenario scenario;
  // Every override in the order applied: `before`, one `<params_path>={}` per slot whose plugin
  // differs from the base's, `swapping`, `after`. What a child process gets as --set.
  std::vector<config::LabelledOverride> overrides;
  // One line per reset slot: "plugins.dispatch is dispatch.optimized instead of
  // dispatch.on_demand; plugins.dispatch.params start from its defaults".
  std::vector<std::string> resets;
};

// Loads `file` with `before`, `swapping` and `after` applied in this order. Every slot whose
// plugin is then not the one of `base` has its params reset to {} before `swapping`, so the
// params `swapping` sets itself still apply; `reset_label` labels those resets in errors
// ("variant 'optimized', reset"). Throws sdk::ParamError as config::load_scenario_labelled.
VariantScenario load_variant_scenario(const std::filesystem::path& file,
                                      const config::Scenario& base,
                                      const std::vector<config::LabelledOverride>& before,
                                      const std::vector<config::LabelledOverride>& swapping,
                                      const std::vector<config::LabelledOverride>& after,
                                      const std::string& reset_label);

}  // namespace vertisim::app
