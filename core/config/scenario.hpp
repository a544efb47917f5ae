#pragma once
// The scenario: what one run simulates, as plain structs in SI units, and its loader.
//
// Schema (every key; docs/scenario-reference.md has the long form). Quantities take units as
// strings ("80 mi", "24 h", "13 deg", "100 %"); a plain number is read in the unit noted.
//
//   name: monterey-80mi          required; [A-Za-z0-9_.-]+ (used in output folder names)
//   description: "..."           optional text
//   seed: 42                     optional integer 0..2^63-1, default 1 (master random seed)
//   start: 2019-07-01T00:00:00Z  optional UTC date or date-time of simulation time 0,
//                                default 2019-01-01 (forms: vertisim/sdk/utc_time.hpp)
//   horizon: 24 h                optional time > 0, plain number = hours, default 24 h
//   network:                     required
//     vertiports:                required list of >= 2 maps
//       - id: A                  required, unique, [A-Za-z0-9_-]+
//         name: Monterey         optional, default = id
//         position: {lat: 36.587, lon: -121.843}   degrees (plain numbers), lat in [-90, 90],
//                                                  lon in [-180, 180]
//         fato_pads: 1           integer >= 1, default 1
//         parking_pads: 8        integer >= 0, default 8
//         chargers: 8            integer 0..parking_pads, default = parking_pads
//         layout: single_fato    optional named layout (single_fato, two_fato): FATO count and
//                                ground times; explicit keys win over it
//         taxi_out / taxi_in / fato_separation: 30 s   optional, override `operations`
//       - id: B                  exactly one of position / from:
//         from: {vertiport: A, course: 13 deg, distance: 80 mi}
//                                the point at that great-circle initial course (plain number =
//                                degrees) and distance (plain number = metres, > 0) from an
//                                EARLIER vertiport of the list
//   fleet:                       required
//     size: 8                    required integer >= 1
//     initial_soc: 100 %         fraction (0.8 or "80 %"), default 1
//     placement: {A: 4, B: 4}    optional map vertiport id -> aircraft (integer >= 0), summing to
//                                size; default: size / count each in list order, the remainder
//                                one each to the first vertiports
//   operations:                  optional turnaround times at the vertiports
//     boarding: 2 min            time > 0 per trip with passengers, plain number = seconds
//     deboarding: 2 min
//     drain: 1 h                 after the horizon no passenger arrives; flights still land
//     taxi_out: 30 s             parking pad -> FATO        taxi_in: 30 s   FATO -> parking pad
//     fato_separation: 30 s      the FATO stays blocked this long after each take-off or landing
//     arrivals_first: true       aircraft holding at the fix use the FATO before departures
//   airspace:                    optional
//     separation: true           one-way routes with capacity-limited waypoint segments
//     waypoint_capacity: 1       aircraft per segment (waypoints: flight_profile.waypoint_spacing)
//   planning:                    optional: the fleet planner's grid (`vertisim plan`, and runs
//                                whose dispatch policy asks for a plan, e.g. dispatch.optimized)
//     step: 5 min                time step, a whole fraction of the horizon
//     soc_levels: 32             SoC levels above the reserve (integer >= 1)
//     max_wait: 5 min            the first passenger of a flight waits at most this long
//     plan: ../out/x/plan        optional: a folder written by `vertisim plan` (its plan.json),
//                                relative to the scenario file's folder (`vertisim plan` writes
//                                to <outputs.dir>/plan, relative to the working directory); the
//                                run flies that plan instead of solving one
//   flight_profile: {...}        optional: the seven-phase profile (docs/flight-model.md); read
//                                by the flight engine, which rejects unknown keys
//   plugins:                     required
//     path: [../build/plugins]   optional list of plugin folders, relative to the scenario file's
//                                folder (to the working directory for parse_scenario)
//     wind:     {plugin: wind.calm, params: {...}}   optional, default wind.calm, no params
//     aircraft: {plugin: aircraft.<model>, params: {...}}   required
//     charger:  {plugin: charger.<model>, params: {...}}    required
//     demand:   {plugin: demand.<model>, params: {...}}     required
//     dispatch: {plugin: dispatch.<model>, params: {...}}   required
//     planner:  {plugin: planner.<model>, params: {...}}    optional (optimizer-driven dispatch)
//   outputs:                     optional
//     dir: out/monterey          default out/<name>, relative to the working directory
//     sinks:                     optional list of {plugin: output.<model>, params: {...}}
//
// A plugin name is "<kind>.<model>" ([A-Za-z0-9_.-]) and its kind must match its slot. The
// `params` subtrees are not checked here: each plugin reads (and checks) its own through
// sdk::Params in configure. Every other key is checked: an unknown key is an error that names
// the closest valid key. All errors are sdk::ParamError "<file>:<line>:<col>: <key.path>: ...".

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "vertisim/sdk/network.hpp"
#include "vertisim/sdk/params.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::config {

struct PluginChoice {
  sdk::PluginKind kind = sdk::PluginKind::wind;
  std::string name;         // "wind.constant"
  sdk::ParamNode params;    // the `params:` subtree (an empty map if absent)
  std::string params_path;  // "plugins.wind.params" / "outputs.sinks.1.params"
  std::string instance;     // "plugins.wind" / "outputs.sinks.1"
  sdk::SourceMark mark;     // where the plugin name is written (line 0 for the built-in default)
};

struct FleetSpec {
  int size = 0;
  double initial_soc = 1.0;    // fraction of battery capacity, 0..1
  std::vector<int> placement;  // aircraft per vertiport index; sums to size
};

struct OperationsSpec {
  double boarding_s = 120.0;
  double deboarding_s = 120.0;
  double drain_s = 3600.0;
  double taxi_out_s = 30.0;
  double taxi_in_s = 30.0;
  double fato_separation_s = 30.0;
  bool arrivals_first = true;
  bool ground_delay = true;
  double max_ground_delay_s = std::numeric_limits<double>::infinity();  // none
  double min_energy_margin = 0.05;
  double diversion_margin = 0.0;
};

// Per-vertiport overrides of the operations' ground times, and a named layout preset (its names
// and values live with the vertiport model, network/vertiport.hpp; the host applies them).
struct VertiportOperations {
  std::string layout;  // "" when none is named
  sdk::SourceMark layout_mark;
  bool fato_pads_given = false;  // an explicit fato_pads wins over the preset's
  std::optional<double> taxi_out_s, taxi_in_s, fato_separation_s;
};

struct AirspaceOptions {
  bool separation = true;
  int waypoint_capacity = 1;
};

struct PlanningSpec {
  double step_s = 300.0;
  int soc_levels = 32;
  double max_wait_s = 300.0;
  bool limit_parking = true;       // the plan respects each vertiport's parking_pads
  std::filesystem::path plan_dir;  // absolute; empty: solve at the start of the run
  sdk::SourceMark plan_mark;
  bool replay = false;  // fly the plan in its own world (network/day_state.hpp, DayInputs::replay)
  sdk::SourceMark replay_mark;
};

struct Scenario {
  std::string name, description;
  std::uint64_t seed = 1;
  std::int64_t start_unix_s = 0;
  double horizon_s = 86400.0;
  sdk::NetworkInfo network;
  FleetSpec fleet;
  std::vector<std::filesystem::path> plugin_paths;  // absolute
  PluginChoice wind, aircraft, charger, demand, dispatch;
  std::optional<PluginChoice> planner;
  OperationsSpec operations;
  std::vector<VertiportOperations> vertiport_operations;  // parallel to network.vertiports
  AirspaceOptions airspace;
  PlanningSpec planning;
  sdk::ParamNode flight_profile;  // the `flight_profile:` subtree (an empty map if absent)
  std::vector<PluginChoice> outputs;
  std::filesystem::path output_dir;   // as written (relative to the working directory)
  std::filesystem::path source_file;  // absolute; "" when parsed from text
  // As the user named it (relative to the working directory, or absolute): what outputs
  // record, so that the same run from another folder writes the same bytes.
  std::filesystem::path given_file;
  sdk::ParamNode document;  // the whole tree after overrides

  sdk::ScenarioInfo info() const;  // name, given_file, seed, start, horizon
  std::string as_yaml() const;     // to_yaml(document): the scenario as run
};

// Reads `file`, applies `overrides` ("key.path=value", see overrides.hpp) in order, validates.
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& overrides = {});

// An override and the label its marks and errors carry instead of "--set" (overrides.hpp).
struct LabelledOverride {
  std::string assignment;
  std::string label = "--set";
};

// As load_scenario, each override located under its own label.
Scenario load_scenario_labelled(const std::filesystem::path& file,
                                const std::vector<LabelledOverride>& overrides);

// Validates a tree (after overrides). `file_label` names the source in errors about the document
// as a whole; relative plugin paths are resolved against `base_folder` (empty: the working
// directory).
Scenario parse_scenario(sdk::ParamNode document, const std::string& file_label,
                        const std::filesystem::path& base_folder = {});

}  // namespace vertisim::config
