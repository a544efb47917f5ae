#pragma once
// The host's pipeline for one scenario: find plugin libraries, create and configure the
// scenario's plugins, generate the day's passengers, simulate the day and hand the records and
// the summary to the output plugins.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "flight/flight_profile.hpp"
#include "network/day_simulation.hpp"
#include "planning/planning_inputs.hpp"
#include "plugin/catalog.hpp"
#include "vertisim/sdk/sdk.hpp"

namespace spdlog {
class logger;
}

namespace vertisim::app {

struct HostOptions {
  std::vector<std::filesystem::path> plugin_paths;  // --plugin-path, first in the search order
  bool read_environment = true;                     // honour VERTISIM_PLUGIN_PATH
  bool probe_libraries =
      false;  // load each library in a child first (PluginCatalog::set_probe_in_child)
};

// The search path for a scenario (or none) and the catalog of every library found on it.
std::vector<plugin::SearchFolder> search_path(const HostOptions& options,
                                              const config::Scenario* scenario);
plugin::PluginCatalog open_catalog(const HostOptions& options, const config::Scenario* scenario);

// Every plugin of a scenario, created and configured. Members are declared so that plugin
// objects are destroyed before the loggers they write to.
struct ScenarioPlugins {
  std::vector<std::shared_ptr<spdlog::logger>> loggers;
  plugin::PluginInstance<sdk::WindModel> wind;
  plugin::PluginInstance<sdk::AircraftModel> aircraft;
  plugin::PluginInstance<sdk::ChargerModel> charger;
  plugin::PluginInstance<sdk::DemandModel> demand;
  plugin::PluginInstance<sdk::DispatchPolicy> dispatch;
  plugin::PluginInstance<sdk::FleetPlanner> planner;  // when the scenario names one
  std::vector<plugin::PluginInstance<sdk::OutputSink>> outputs;
  ScenarioPlugins() = default;
  ScenarioPlugins(ScenarioPlugins&&) = default;
  ScenarioPlugins& operator=(ScenarioPlugins&&) = default;
  ~ScenarioPlugins();
};

// The scenario's one trip-formation wait (sdk::TripRule::max_wait_s): `planning.max_wait`, used
// by the planner's flight demand and handed to the dispatch policy, which gets it as its
// `max_wait` parameter when it declares one. A `max_wait` written in the policy's own params is
// the deprecated alias of planning.max_wait: it then replaces it for both, and loading the
// plugins warns.
double trip_wait_s(const config::Scenario& scenario);

// Creates and configures every plugin the scenario names; throws sdk::ParamError or
// plugin::PluginError on the first problem.
// The planner is created when the scenario names one, when `with_planner`, or when the dispatch
// policy needs a plan and `planning.plan` gives none (then planner.fleet_milp by default).
ScenarioPlugins load_plugins(const plugin::PluginCatalog& catalog, const config::Scenario& scenario,
                             bool with_planner = false);

// The flight profile of a scenario's `flight_profile:` subtree (unknown keys rejected).
flight::ProfileSpec read_profile(const sdk::ParamNode& node);

// The vertiports' ground times and FATO counts: `operations`, then each vertiport's layout
// preset and its own keys. Throws sdk::ParamError for an unknown preset.
void apply_layouts(const config::Scenario& scenario, network::DayInputs& inputs);

// The day's passengers from the demand plugin, checked (valid vertiports, sorted, in the horizon).
std::vector<sdk::PassengerRequest> generate_passengers(const config::Scenario& scenario,
                                                       ScenarioPlugins& plugins);

// A fresh instance of the scenario's dispatch policy in `plugins` (a policy keeps the state of
// the day it flew; each run needs its own).
void reload_dispatch(const plugin::PluginCatalog& catalog, const config::Scenario& scenario,
                     ScenarioPlugins& plugins);

// The fleet planner's inputs for the scenario's `planning` grid and the given passengers (f from
// the flight-demand aggregation, τ and κ from the flight engine, γ from the charger plugin).
// `flights`, when given, replaces the flight engine (the study plans on cluster centroids).
sdk::PlanningInputs planning_inputs(const config::Scenario& scenario, ScenarioPlugins& plugins,
                                    const std::vector<sdk::PassengerRequest>& passengers,
                                    const planning::FlightFn& flights = {});

// The plan a plan-driven run flies: read from `planning.plan` (checked against `inputs`) or
// solved by the planner plugin. Throws when the planner finds no schedule.
sdk::RunPlan obtain_plan(const config::Scenario& scenario, ScenarioPlugins& plugins,
                         const sdk::PlanningInputs& inputs);

struct RunOptions {
  std::optional<std::filesystem::path> output_dir;  // overrides outputs.dir
  bool write_outputs = true;
  // Fail the run (no outputs published) when a dispatch command was rejected or an aircraft
  // landed below its reserve SoC, instead of only counting them in the metrics.
  bool strict = false;
  // Given by callers that run one scenario many times (the study's validation runs); each must
  // outlive the run.
  const sdk::WindModel* wind = nullptr;                            // instead of plugins.wind
  const std::vector<sdk::PassengerRequest>* passengers = nullptr;  // instead of the demand plugin
  std::shared_ptr<const sdk::RunPlan> plan;  // the plan to fly, instead of obtain_plan()
};

struct RunReport {
  sdk::RunSummary summary;
  network::AuditResult audit;
  std::uint64_t events = 0;
  std::size_t passengers = 0;
  double simulate_wall_s = 0.0;  // the day's simulation alone
  std::filesystem::path output_dir;
  std::vector<std::filesystem::path> written;  // files present in output_dir after the run
  std::shared_ptr<const sdk::RunPlan> plan;    // the plan flown, when the policy asked for one
  int fleet = 0;                               // aircraft simulated
};

// Runs the scenario. Outputs are published only when the run and its audit succeed; on any
// failure every sink is aborted (nothing half-written remains) and the error propagates.
RunReport run_scenario(const config::Scenario& scenario, ScenarioPlugins& plugins,
                       const RunOptions& options);

}  // namespace vertisim::app
