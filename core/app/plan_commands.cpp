// `vertisim plan-inputs` (the MILP's inputs, for inspection or editing) and `vertisim plan`
// (the fleet-size optimizer alone: fleet, flight and charge schedules, solver statistics).
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.hpp"
#include "app/scenario_run.hpp"
#include "network/engine_flights.hpp"
#include "network/flight_demand.hpp"
#include "planning/planning_inputs.hpp"
#include "vertisim/sdk/atomic_file.hpp"

namespace vertisim::app {
namespace {

namespace fs = std::filesystem;

sdk::PlanningInputs make_inputs(const config::Scenario& scenario, ScenarioPlugins& plugins,
                                const PlanOptions& o) {
  planning::PlanningGrid grid;
  grid.step_s = o.step_min * 60.0;
  const double steps = scenario.horizon_s / grid.step_s;
  if (!(grid.step_s > 0) || std::abs(steps - std::round(steps)) > 1e-9 || steps < 1) {
    throw sdk::ParamError({"--step", 0, 0}, "",
                          "the horizon (" + std::to_string(scenario.horizon_s) +
                              " s) must be a whole number of steps of " +
                              std::to_string(grid.step_s) + " s");
  }
  if (o.soc_levels < 1)
    throw sdk::ParamError({"--levels", 0, 0}, "", "need at least one SoC level");
  grid.steps = static_cast<int>(std::round(steps));
  grid.soc_levels = o.soc_levels;
  // On the ground around each flight: boarding and taxi out, taxi in and deboarding.
  grid.before_flight_s = scenario.operations.boarding_s + scenario.operations.taxi_out_s;
  grid.after_flight_s = scenario.operations.taxi_in_s + scenario.operations.deboarding_s;

  const sdk::AircraftSpec spec =
      plugins.aircraft.call("spec", [](const sdk::AircraftModel& a) { return a.spec(); });
  const auto passengers = generate_passengers(scenario, plugins);
  std::vector<int> demand = network::aggregate_flight_demand(
      passengers, static_cast<int>(scenario.network.vertiports.size()), grid.steps, grid.step_s,
      spec.seats, o.max_wait_min * 60.0);
  network::EngineFlights engine(scenario.network, read_profile(scenario.flight_profile),
                                *plugins.wind, *plugins.aircraft,
                                plugins.wind.name() + " or " + plugins.aircraft.name());
  auto flights = [&](int o, int d, int passengers, double departure_s) {
    return engine.leg(o, d, passengers, departure_s).estimate();
  };
  return plugins.charger.call("time_to_charge_s", [&](const sdk::ChargerModel& charger) {
    return planning::build_planning_inputs(grid, scenario.network, spec, flights, charger,
                                           std::move(demand));
  });
}

config::PluginChoice default_planner() {
  config::PluginChoice c;
  c.kind = sdk::PluginKind::planner;
  c.name = "planner.fleet_milp";
  c.params = sdk::ParamNode::make_map();
  c.params_path = "plugins.planner.params";
  c.instance = "plugins.planner";
  return c;
}

void publish(const fs::path& file, const std::function<void(std::ostream&)>& body) {
  sdk::AtomicFile out(file);
  body(out.stream());
  out.commit();
}

}  // namespace

int plan_inputs_command(const GlobalOptions& global, const ScenarioOptions& scenario_options,
                        const PlanOptions& options) {
  const config::Scenario scenario = load(scenario_options);
  const plugin::PluginCatalog catalog =
      open_catalog(HostOptions{global.plugin_paths, true}, &scenario);
  ScenarioPlugins plugins = load_plugins(catalog, scenario);
  const sdk::PlanningInputs in = make_inputs(scenario, plugins, options);
  if (options.output.empty() || options.output == "-") {
    planning::write_planning_inputs_json(in, std::cout);
  } else {
    publish(options.output, [&](std::ostream& o) { planning::write_planning_inputs_json(in, o); });
  }
  int flights = 0;
  for (int f : in.flight_demand) flights += f;
  spdlog::info("{} vertiports, {} steps of {} s, {} SoC levels, {} flights demanded", in.vertiports,
               in.steps, in.step_s, in.soc_levels, flights);
  return 0;
}

int plan_command(const GlobalOptions& global, const ScenarioOptions& scenario_options,
                 const PlanOptions& options) {
  config::Scenario scenario = load(scenario_options);
  if (!scenario.planner) scenario.planner = default_planner();
  const plugin::PluginCatalog catalog =
      open_catalog(HostOptions{global.plugin_paths, true}, &scenario);
  ScenarioPlugins plugins = load_plugins(catalog, scenario);
  const sdk::PlanningInputs in = make_inputs(scenario, plugins, options);
  const sdk::Plan plan =
      plugins.planner.call("plan", [&](sdk::FleetPlanner& p) { return p.plan(in); });

  std::printf("plan for %s: %s, fleet %d, %zu flight groups, %zu charge groups\n",
              scenario.name.c_str(), sdk::to_string(plan.status), plan.fleet_size,
              plan.flights.size(), plan.charges.size());
  std::printf(
      "  rows %lld, columns %lld (%lld integer), objective %.6f, bound %.6f, gap %.4g, %.2f s\n",
      static_cast<long long>(plan.rows), static_cast<long long>(plan.columns),
      static_cast<long long>(plan.integer_columns), plan.objective, plan.best_bound,
      plan.relative_gap, plan.solve_s);
  if (!plan.message.empty()) std::printf("  %s\n", plan.message.c_str());

  const fs::path dir = options.output.empty() ? scenario.output_dir / "plan" : options.output;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw std::runtime_error("cannot create output folder '" + dir.string() + "': " + ec.message());
  const auto& ids = scenario.network.vertiports;
  auto soc = [&](int level) { return in.reserve_soc + level * in.level_soc; };
  publish(dir / "flight_schedule.csv", [&](std::ostream& o) {
    o << "origin,destination,departure_step,departure_s,soc_level,soc,count\n";
    for (const auto& f : plan.flights) {
      o << ids[static_cast<std::size_t>(f.origin)].id << ','
        << ids[static_cast<std::size_t>(f.destination)].id << ',' << f.departure_step << ','
        << f.departure_step * in.step_s << ',' << f.soc_level << ',' << soc(f.soc_level) << ','
        << f.count << '\n';
    }
  });
  publish(dir / "charge_schedule.csv", [&](std::ostream& o) {
    o << "vertiport,start_step,start_s,from_level,to_level,initial_soc,target_soc,count\n";
    for (const auto& c : plan.charges) {
      o << ids[static_cast<std::size_t>(c.vertiport)].id << ',' << c.start_step << ','
        << c.start_step * in.step_s << ',' << c.from_level << ',' << c.to_level << ','
        << soc(c.from_level) << ',' << soc(c.to_level) << ',' << c.count << '\n';
    }
  });
  publish(dir / "plan_summary.json", [&](std::ostream& o) {
    o.precision(17);
    o << "{\n  \"scenario\": \"" << scenario.name << "\",\n  \"status\": \""
      << sdk::to_string(plan.status) << "\",\n  \"fleet_size\": " << plan.fleet_size
      << ",\n  \"objective\": " << plan.objective << ",\n  \"best_bound\": " << plan.best_bound
      << ",\n  \"relative_gap\": " << plan.relative_gap << ",\n  \"solve_s\": " << plan.solve_s
      << ",\n  \"rows\": " << plan.rows << ",\n  \"columns\": " << plan.columns
      << ",\n  \"integer_columns\": " << plan.integer_columns << ",\n  \"steps\": " << in.steps
      << ",\n  \"step_s\": " << in.step_s << ",\n  \"soc_levels\": " << in.soc_levels << "\n}\n";
  });
  std::printf("schedules in %s\n", dir.string().c_str());
  const bool solved =
      plan.status == sdk::PlanStatus::optimal || plan.status == sdk::PlanStatus::feasible;
  return solved ? 0 : 1;
}

}  // namespace vertisim::app
