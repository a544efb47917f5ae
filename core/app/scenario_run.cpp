#include "app/scenario_run.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

#include "app/output_folder.hpp"
#include "app/output_volume.hpp"
#include "kernel/random_streams.hpp"
#include "network/engine_flights.hpp"
#include "network/flight_demand.hpp"
#include "planning/plan_file.hpp"
#include "planning/planning_inputs.hpp"
#include "plugin/guarded_models.hpp"
#include "plugin/host_log.hpp"
#include "vertisim/sdk/json_text.hpp"

namespace vertisim::app {
namespace fs = std::filesystem;

ScenarioPlugins::~ScenarioPlugins() {
  // Outputs and policies may hold references to models: drop them first, loggers last.
  outputs.clear();
  planner.reset();
  dispatch.reset();
  demand.reset();
  charger.reset();
  aircraft.reset();
  wind.reset();
}

std::vector<plugin::SearchFolder> search_path(const HostOptions& options,
                                              const config::Scenario* scenario) {
  plugin::SearchPathInputs in;
  in.command_line = options.plugin_paths;
  if (options.read_environment) {
    if (const char* env = std::getenv("VERTISIM_PLUGIN_PATH")) in.environment = env;
  }
  if (scenario) in.scenario = scenario->plugin_paths;
  return plugin::plugin_search_path(in);
}

plugin::PluginCatalog open_catalog(const HostOptions& options, const config::Scenario* scenario) {
  plugin::PluginCatalog catalog;
  catalog.set_probe_in_child(options.probe_libraries);
  catalog.scan(search_path(options, scenario));
  for (const auto& r : catalog.refusals())
    spdlog::debug("plugin library refused: {}: {}", r.library.string(), r.reason);
  return catalog;
}

namespace {

template <class Interface>
plugin::PluginInstance<Interface> create(const plugin::PluginCatalog& catalog,
                                         const config::Scenario& scenario,
                                         const sdk::ScenarioInfo& info,
                                         const config::PluginChoice& choice,
                                         std::vector<std::shared_ptr<spdlog::logger>>& loggers) {
  const sdk::Params params(choice.params, choice.params_path);
  // One logger per instance name: a plugin created again (reload_dispatch) writes to the same.
  auto same = std::find_if(loggers.begin(), loggers.end(),
                           [&](const auto& l) { return l->name() == choice.instance; });
  if (same == loggers.end()) {
    loggers.push_back(plugin::make_plugin_logger(choice.instance));
    same = std::prev(loggers.end());
  }
  spdlog::logger& logger = **same;
  const kernel::RandomStreams streams(scenario.seed);
  const sdk::PluginContext context{params, plugin::make_plugin_log(logger), info, choice.instance,
                                   streams.seed_for("plugin:" + choice.instance)};
  return catalog.create<Interface>(choice.name, context, choice.mark);
}

// The dispatch policy as the scenario chooses it, with the scenario's trip-formation wait: a
// policy that declares `max_wait` gets trip_wait_s() there (see scenario_run.hpp).
config::PluginChoice dispatch_choice(const plugin::PluginCatalog& catalog,
                                     const config::Scenario& scenario) {
  config::PluginChoice choice = scenario.dispatch;
  const double wait_s = trip_wait_s(scenario);
  if (choice.params.find("max_wait")) {
    spdlog::warn(
        "{}.max_wait is deprecated: the trip-formation wait is the scenario's planning.max_wait, "
        "shared by the planner's flight demand and the dispatch policy; this run uses {} s for "
        "both (set planning.max_wait instead)",
        choice.params_path, wait_s);
    return choice;
  }
  const plugin::PluginInfo* info = catalog.find(choice.name);
  if (info && choice.params.type == sdk::ParamNode::Type::map &&
      std::any_of(info->parameters.begin(), info->parameters.end(),
                  [](const plugin::ParamInfo& p) { return p.name == "max_wait"; })) {
    char buf[64];
    const auto end = std::to_chars(buf, buf + sizeof buf, wait_s).ptr;
    choice.params.set("max_wait",
                      sdk::ParamNode::make_scalar(std::string(buf, end) + " s", choice.mark));
  }
  return choice;
}

void check_demand(const std::vector<sdk::PassengerRequest>& passengers, const config::Scenario& s,
                  const std::string& plugin) {
  const int n = static_cast<int>(s.network.vertiports.size());
  double last = -INFINITY;
  for (std::size_t i = 0; i < passengers.size(); ++i) {
    const auto& p = passengers[i];
    std::string why;
    if (p.origin < 0 || p.origin >= n || p.destination < 0 || p.destination >= n)
      why = "unknown vertiport index";
    else if (p.origin == p.destination)
      why = "origin equals destination";
    else if (!(p.arrival_time_s >= 0.0 && p.arrival_time_s < s.horizon_s))
      why = "arrival time outside [0, horizon)";
    else if (p.arrival_time_s < last)
      why = "arrivals not sorted by time";
    if (!why.empty()) {
      throw plugin::PluginError("plugin '" + plugin + "' (plugins.demand) returned passenger " +
                                std::to_string(i) + " with " + why);
    }
    last = p.arrival_time_s;
  }
}

// Fans rows out to every output sink; the events' times tell the volume watcher how far the
// day has come.
class SinkFanOut final : public network::RecordSink {
 public:
  SinkFanOut(std::vector<plugin::PluginInstance<sdk::OutputSink>>& sinks, OutputVolume* volume)
      : sinks_(sinks), volume_(volume) {}
  void row(std::size_t table, std::span<const sdk::Value> values) override {
    for (auto& s : sinks_) s.call("row", [&](sdk::OutputSink& sink) { sink.row(table, values); });
    if (volume_ && table == network::DaySimulation::kEvents && !values.empty())
      if (const double* t = std::get_if<double>(&values[0])) volume_->at(*t);
  }

 private:
  std::vector<plugin::PluginInstance<sdk::OutputSink>>& sinks_;
  OutputVolume* volume_;
};

config::PluginChoice default_planner() {
  config::PluginChoice c;
  c.kind = sdk::PluginKind::planner;
  c.name = "planner.fleet_milp";
  c.params = sdk::ParamNode::make_map();
  c.params_path = "plugins.planner.params";
  c.instance = "plugins.planner";
  return c;
}

}  // namespace

flight::ProfileSpec read_profile(const sdk::ParamNode& node) {
  const sdk::Params params(node, "flight_profile");
  flight::ProfileSpec spec = flight::ProfileSpec::from_params(params);
  params.check_no_unknown_keys();
  return spec;
}

void apply_layouts(const config::Scenario& scenario, network::DayInputs& inputs) {
  inputs.layout.taxi_out_s = scenario.operations.taxi_out_s;
  inputs.layout.taxi_in_s = scenario.operations.taxi_in_s;
  inputs.layout.fato_separation_s = scenario.operations.fato_separation_s;
  inputs.layouts.assign(inputs.network.vertiports.size(), inputs.layout);
  for (std::size_t i = 0; i < scenario.vertiport_operations.size() && i < inputs.layouts.size();
       ++i) {
    const config::VertiportOperations& o = scenario.vertiport_operations[i];
    sdk::VertiportInfo& info = inputs.network.vertiports[i];
    network::VertiportLayout& layout = inputs.layouts[i];
    if (!o.layout.empty()) {
      const int fato_pads = info.fato_pads;
      try {
        network::apply_layout_preset(o.layout, info, layout);
      } catch (const std::invalid_argument& e) {
        throw sdk::ParamError(o.layout_mark, "network.vertiports." + std::to_string(i) + ".layout",
                              e.what());
      }
      if (o.fato_pads_given) info.fato_pads = fato_pads;
    }
    if (o.taxi_out_s) layout.taxi_out_s = *o.taxi_out_s;
    if (o.taxi_in_s) layout.taxi_in_s = *o.taxi_in_s;
    if (o.fato_separation_s) layout.fato_separation_s = *o.fato_separation_s;
  }
}

std::vector<sdk::PassengerRequest> generate_passengers(const config::Scenario& scenario,
                                                       ScenarioPlugins& plugins) {
  auto passengers = plugins.demand.call("generate", [&](sdk::DemandModel& d) {
    return d.generate(scenario.network, scenario.horizon_s);
  });
  check_demand(passengers, scenario, plugins.demand.name());
  return passengers;
}

double trip_wait_s(const config::Scenario& scenario) {
  if (scenario.dispatch.params.find("max_wait")) {
    const sdk::Params alias(scenario.dispatch.params, scenario.dispatch.params_path);
    return alias.quantity("max_wait", "5 min", {0.0, std::numeric_limits<double>::infinity()});
  }
  return scenario.planning.max_wait_s;
}

ScenarioPlugins load_plugins(const plugin::PluginCatalog& catalog, const config::Scenario& scenario,
                             bool with_planner) {
  ScenarioPlugins p;
  const sdk::ScenarioInfo info = scenario.info();
  p.wind = create<sdk::WindModel>(catalog, scenario, info, scenario.wind, p.loggers);
  p.aircraft = create<sdk::AircraftModel>(catalog, scenario, info, scenario.aircraft, p.loggers);
  p.charger = create<sdk::ChargerModel>(catalog, scenario, info, scenario.charger, p.loggers);
  p.demand = create<sdk::DemandModel>(catalog, scenario, info, scenario.demand, p.loggers);
  p.dispatch = create<sdk::DispatchPolicy>(catalog, scenario, info,
                                           dispatch_choice(catalog, scenario), p.loggers);
  const bool needs_plan =
      p.dispatch.call("needs_plan", [](const sdk::DispatchPolicy& d) { return d.needs_plan(); });
  if (scenario.planner) {
    p.planner = create<sdk::FleetPlanner>(catalog, scenario, info, *scenario.planner, p.loggers);
  } else if (with_planner || (needs_plan && scenario.planning.plan_dir.empty())) {
    p.planner = create<sdk::FleetPlanner>(catalog, scenario, info, default_planner(), p.loggers);
  }
  for (const auto& o : scenario.outputs)
    p.outputs.push_back(create<sdk::OutputSink>(catalog, scenario, info, o, p.loggers));
  read_profile(scenario.flight_profile);  // checked with the plugins, so `validate` reports it too
  return p;
}

void reload_dispatch(const plugin::PluginCatalog& catalog, const config::Scenario& scenario,
                     ScenarioPlugins& plugins) {
  plugins.dispatch.reset();
  plugins.dispatch = create<sdk::DispatchPolicy>(
      catalog, scenario, scenario.info(), dispatch_choice(catalog, scenario), plugins.loggers);
}

sdk::PlanningInputs planning_inputs(const config::Scenario& scenario, ScenarioPlugins& plugins,
                                    const std::vector<sdk::PassengerRequest>& passengers,
                                    const planning::FlightFn& flights_given) {
  planning::PlanningGrid grid;
  grid.step_s = scenario.planning.step_s;
  const double steps = scenario.horizon_s / grid.step_s;
  // Checked here, not when the scenario is read: only planning needs the horizon on the grid.
  if (std::abs(steps - std::round(steps)) > 1e-9 || std::round(steps) < 1) {
    throw sdk::ParamError({scenario.source_file.string(), 0, 0}, "planning.step",
                          "the horizon (" + std::to_string(scenario.horizon_s) +
                              " s) is not a whole number (>= 1) of planning steps of " +
                              std::to_string(grid.step_s) + " s",
                          "set planning.step to a divisor of the horizon, e.g. 5 min for 24 h");
  }
  grid.steps = static_cast<int>(std::round(steps));
  grid.soc_levels = scenario.planning.soc_levels;
  grid.limit_parking = scenario.planning.limit_parking;
  // On the ground around each flight: boarding and taxi out, taxi in and deboarding.
  grid.before_flight_s = scenario.operations.boarding_s + scenario.operations.taxi_out_s;
  grid.after_flight_s = scenario.operations.taxi_in_s + scenario.operations.deboarding_s;

  const sdk::AircraftSpec spec =
      plugins.aircraft.call("spec", [](const sdk::AircraftModel& a) { return a.spec(); });
  std::vector<int> demand = network::aggregate_flight_demand(
      passengers, static_cast<int>(scenario.network.vertiports.size()), grid.steps, grid.step_s,
      spec.seats, trip_wait_s(scenario));
  const plugin::GuardedWind wind(*plugins.wind, plugins.wind.name(), plugins.wind.instance());
  const plugin::GuardedAircraft aircraft(plugins.aircraft);
  std::optional<network::EngineFlights> engine;
  if (!flights_given)
    engine.emplace(scenario.network, read_profile(scenario.flight_profile), wind, aircraft,
                   plugins.wind.name() + " or " + plugins.aircraft.name());
  const planning::FlightFn flights =
      flights_given ? flights_given : [&](int o, int d, int seats, double departure_s) {
        return engine->leg(o, d, seats, departure_s).estimate();
      };
  return plugins.charger.call("time_to_charge_s", [&](const sdk::ChargerModel& charger) {
    return planning::build_planning_inputs(grid, scenario.network, spec, flights, charger,
                                           std::move(demand));
  });
}

sdk::RunPlan obtain_plan(const config::Scenario& scenario, ScenarioPlugins& plugins,
                         const sdk::PlanningInputs& inputs) {
  std::vector<std::string> ids;
  for (const auto& v : scenario.network.vertiports) ids.push_back(v.id);
  if (!scenario.planning.plan_dir.empty()) {
    const fs::path file = scenario.planning.plan_dir / "plan.json";
    if (!fs::exists(file)) {
      throw sdk::ParamError(
          scenario.planning.plan_mark, "planning.plan",
          "no plan.json in '" + scenario.planning.plan_dir.string() + "'",
          "write one with `vertisim plan SCENARIO -o " + scenario.planning.plan_dir.string() + "`");
    }
    sdk::RunPlan run = planning::read_plan_json(file, ids);
    const auto mismatch = planning::plan_mismatch(run.inputs, inputs, ids);
    if (!mismatch.empty()) {
      throw sdk::ParamError(scenario.planning.plan_mark, "planning.plan",
                            "the plan in '" + file.string() +
                                "' was made for other planning inputs: " + mismatch.front(),
                            "solve it again with `vertisim plan` for this scenario");
    }
    spdlog::info("plan read from {}: fleet {}", file.string(), run.plan.fleet_size);
    return run;
  }
  if (!plugins.planner) throw std::logic_error("obtain_plan: no planner plugin loaded");
  sdk::RunPlan run;
  run.inputs = inputs;
  run.plan = plugins.planner.call("plan", [&](sdk::FleetPlanner& p) { return p.plan(inputs); });
  const sdk::Plan& plan = run.plan;
  if (plan.status != sdk::PlanStatus::optimal && plan.status != sdk::PlanStatus::feasible) {
    throw std::runtime_error("the planner '" + plugins.planner.name() + "' found no plan (" +
                             sdk::to_string(plan.status) + ")" +
                             (plan.message.empty() ? "" : ": " + plan.message));
  }
  spdlog::info("plan: {}, fleet {}, objective {:.6f}, bound {:.6f}, {:.2f} s",
               sdk::to_string(plan.status), plan.fleet_size, plan.objective, plan.best_bound,
               plan.solve_s);
  return run;
}

// --strict: what a run tolerates and reports in its metrics, made an error: dispatch commands
// the host rejected and landings below the reserve SoC.
static void check_strict(const sdk::RunSummary& summary) {
  std::string why;
  for (const sdk::Metric& m : summary.metrics) {
    if (m.name == "dispatch.rejected_commands" && m.value > 0)
      why += "; " + std::to_string(static_cast<long long>(m.value)) +
             " dispatch commands were rejected";
    if (m.name == "aircraft.reserve_violations" && m.value > 0)
      why += "; " + std::to_string(static_cast<long long>(m.value)) +
             " landings were below the reserve SoC";
  }
  if (!why.empty())
    throw std::runtime_error("--strict: the run is not clean:" + why.substr(1) +
                             " (the log's warnings say which; without --strict they are only "
                             "counted)");
}

RunReport run_scenario(const config::Scenario& scenario, ScenarioPlugins& plugins,
                       const RunOptions& options) {
  RunReport report;
  report.output_dir = options.output_dir.value_or(scenario.output_dir);
  const bool outputs = options.write_outputs && !plugins.outputs.empty();

  network::DayInputs inputs;
  inputs.network = scenario.network;
  inputs.aircraft =
      plugins.aircraft.call("spec", [](const sdk::AircraftModel& a) { return a.spec(); });
  inputs.fleet.aircraft_per_vertiport = scenario.fleet.placement;
  inputs.fleet.initial_soc = scenario.fleet.initial_soc;
  inputs.horizon_s = scenario.horizon_s;
  inputs.operations.boarding_s = scenario.operations.boarding_s;
  inputs.operations.deboarding_s = scenario.operations.deboarding_s;
  inputs.operations.drain_s = scenario.operations.drain_s;
  inputs.operations.arrivals_first = scenario.operations.arrivals_first;
  inputs.operations.ground_delay = scenario.operations.ground_delay;
  inputs.operations.max_ground_delay_s = scenario.operations.max_ground_delay_s;
  inputs.operations.min_energy_margin = scenario.operations.min_energy_margin;
  inputs.operations.diversion_margin = scenario.operations.diversion_margin;
  apply_layouts(scenario, inputs);
  inputs.airspace.enabled = scenario.airspace.separation;
  inputs.airspace.capacity = scenario.airspace.waypoint_capacity;
  inputs.passengers =
      options.passengers ? *options.passengers : generate_passengers(scenario, plugins);
  report.passengers = inputs.passengers.size();
  const sdk::WindModel& wind = options.wind ? *options.wind : *plugins.wind;
  if (plugins.dispatch.call("needs_plan",
                            [](const sdk::DispatchPolicy& d) { return d.needs_plan(); })) {
    // The plan sizes and places the fleet: its state at step 0, each aircraft at its level.
    auto plan =
        options.plan
            ? options.plan
            : std::make_shared<const sdk::RunPlan>(obtain_plan(
                  scenario, plugins, planning_inputs(scenario, plugins, inputs.passengers)));
    inputs.fleet.aircraft.emplace();
    for (const sdk::StartingAircraft& a : sdk::fleet_at_start(*plan))
      inputs.fleet.aircraft->push_back({a.vertiport, plan->inputs.soc_of_level(a.soc_level),
                                        a.available_step * plan->inputs.step_s});
    spdlog::info("fleet of {} aircraft from the plan (scenario fleet.size {} not used)",
                 inputs.fleet.aircraft->size(), scenario.fleet.size);
    inputs.plan = plan;
    inputs.replay = scenario.planning.replay;
    report.plan = plan;
  } else if (scenario.planning.replay) {
    throw sdk::ParamError(scenario.planning.replay_mark, "planning.replay",
                          "a replay flies a fleet plan, but dispatch '" + plugins.dispatch.name() +
                              "' does not fly one",
                          "use a plan-driven dispatch, e.g. dispatch.optimized");
  }
  report.fleet =
      inputs.fleet.aircraft ? static_cast<int>(inputs.fleet.aircraft->size()) : scenario.fleet.size;

  // The run's files are written into the folder's staging area and published as one set once
  // the run and its audit succeed (app/output_folder.hpp); the folder is locked meanwhile.
  std::optional<OutputFolder> folder;
  if (outputs) {
    folder.emplace(report.output_dir, "run-info.json", "run");
    folder->open();
  }
  std::size_t begun = 0;  // sinks whose begin() was called

  std::optional<OutputVolume> volume;
  if (outputs)
    volume.emplace(OutputVolume::of_folder(folder->staging()),
                   scenario.horizon_s + scenario.operations.drain_s);
  SinkFanOut fan_out(plugins.outputs, volume ? &*volume : nullptr);
  try {
    if (outputs) {
      sdk::RunInfo run{scenario.info(), scenario.as_yaml(), folder->staging().string(),
                       network::DaySimulation::tables(), report.output_dir.string()};
      for (auto& s : plugins.outputs) {
        ++begun;
        s.call("begin", [&](sdk::OutputSink& sink) { sink.begin(run); });
      }
    }
    const flight::ProfileSpec profile = read_profile(scenario.flight_profile);
    // The domain layer sees the plugins through their SDK interfaces, each call guarded so
    // that an exception names the plugin.
    const plugin::GuardedWind guarded_wind(wind, plugins.wind.name(), plugins.wind.instance());
    const plugin::GuardedAircraft guarded_aircraft(plugins.aircraft);
    plugin::GuardedDispatch dispatch(plugins.dispatch);
    const plugin::GuardedCharger charger(plugins.charger);
    network::EngineFlights flights(scenario.network, profile, guarded_wind, guarded_aircraft,
                                   plugins.wind.name() + " or " + plugins.aircraft.name());
    inputs.airspace.waypoint_spacing_m = profile.waypoint_spacing_m;
    network::DaySimulation day(std::move(inputs), dispatch, charger, flights.calculator(),
                               outputs ? &fan_out : nullptr, &plugin::rethrow_with_context);
    const auto t0 = std::chrono::steady_clock::now();
    network::DayResult result = day.run();
    report.simulate_wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.summary = std::move(result.summary);
    report.audit = std::move(result.audit);
    report.events = result.events;
    if (!report.audit.passed) {
      std::string all;
      for (const auto& f : report.audit.failures) all += "\n  " + f;
      throw std::runtime_error("end-of-run audit failed:" + all);
    }
    if (options.strict) check_strict(report.summary);
    if (outputs) {
      for (auto& s : plugins.outputs)
        s.call("finish", [&](sdk::OutputSink& sink) { sink.finish(report.summary); });
    }
  } catch (...) {
    for (std::size_t i = 0; i < begun; ++i) {
      try {
        plugins.outputs[i]->abort();
      } catch (...) {
        // Aborting is best effort; the original error is the one to report.
      }
    }
    throw;  // `folder` drops its staging area: the folder keeps its previous set
  }
  if (outputs) {
    // What differs between identical runs goes into the record, not into the outputs.
    std::vector<OutputFolder::Field> fields = {
        {"vertisim", sdk::json_string(VERTISIM_VERSION)},
        {"scenario_file", sdk::json_string(fs::absolute(scenario.source_file).string())},
        {"seed", std::to_string(scenario.seed)},
        {"simulation_wall_s", sdk::json_number(report.simulate_wall_s)}};
    if (report.plan && !options.plan && scenario.planning.plan_dir.empty())
      fields.emplace_back("plan_solve_s", sdk::json_number(report.plan->plan.solve_s));
    for (const std::string& name : folder->commit(fields))
      report.written.push_back(report.output_dir / name);
    report.written.push_back(report.output_dir / "run-info.json");
  }
  return report;
}

}  // namespace vertisim::app
