// `vertisim plan-inputs` (the MILP's inputs, for inspection or editing) and `vertisim plan`
// (the fleet-size optimizer alone: fleet, flight and charge schedules, solver statistics).
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "app/output_folder.hpp"
#include "app/scenario_run.hpp"
#include "network/engine_flights.hpp"
#include "network/flight_demand.hpp"
#include "planning/plan_file.hpp"
#include "planning/plan_profile.hpp"
#include "planning/planning_inputs.hpp"
#include "vertisim/sdk/atomic_file.hpp"
#include "vertisim/sdk/json_text.hpp"

namespace vertisim::app {
namespace {

namespace fs = std::filesystem;

// The --step/--levels/--max-wait options as overrides of the scenario's `planning` keys, so that
// they are checked like the scenario itself.
config::Scenario load_with(const ScenarioOptions& scenario_options, const PlanOptions& o) {
  ScenarioOptions so = scenario_options;
  auto number = [](double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
  };
  if (o.step_min) so.overrides.push_back("planning.step=" + number(*o.step_min) + " min");
  if (o.soc_levels) so.overrides.push_back("planning.soc_levels=" + std::to_string(*o.soc_levels));
  if (o.max_wait_min)
    so.overrides.push_back("planning.max_wait=" + number(*o.max_wait_min) + " min");
  return load(so);
}

using sdk::json_number;
using sdk::json_string;

void publish(const fs::path& file, const std::function<void(std::ostream&)>& body) {
  sdk::AtomicFile out(file);
  body(out.stream());
  out.commit();
}

}  // namespace

int plan_inputs_command(const GlobalOptions& global, const ScenarioOptions& scenario_options,
                        const PlanOptions& options) {
  const config::Scenario scenario = load_with(scenario_options, options);
  const plugin::PluginCatalog catalog =
      open_catalog(HostOptions{global.plugin_paths, true}, &scenario);
  ScenarioPlugins plugins = load_plugins(catalog, scenario);
  const sdk::PlanningInputs in =
      planning_inputs(scenario, plugins, generate_passengers(scenario, plugins));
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

namespace {

// A limit as printed: "12" or "unlimited" (a negative count in the planning inputs).
std::string limit(const std::vector<int>& limits, std::size_t i) {
  return i < limits.size() && limits[i] >= 0 ? std::to_string(limits[i]) : "unlimited";
}

std::string clock_of(const sdk::PlanningInputs& in, int step) {
  const auto s = static_cast<long long>(std::llround(step * in.step_s));
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02lld:%02lld", s / 3600 % 100, s / 60 % 60);
  return buf;
}

// Per vertiport: the aircraft starting the day there and the peak use of chargers and pads; per
// ordered pair: flights planned / demanded.
void print_profile(const planning::PlanProfile& p, const sdk::PlanningInputs& in,
                   const std::vector<sdk::VertiportInfo>& ids) {
  const auto V = static_cast<std::size_t>(p.vertiports);
  if (V == 0 || p.charger_peak.size() != V) return;
  std::printf("  %-10s %8s %18s %18s\n", "vertiport", "at start", "chargers peak",
              "on ground peak");
  for (std::size_t i = 0; i < V; ++i) {
    const std::string chargers = std::to_string(p.charger_peak[i]) + "/" + limit(in.chargers, i) +
                                 " " + clock_of(in, p.charger_peak_step[i]);
    const std::string ground = std::to_string(p.ground_peak[i]) + "/" + limit(in.parking_pads, i) +
                               " " + clock_of(in, p.ground_peak_step[i]);
    std::printf("  %-10s %8d %18s %18s\n", ids[i].id.c_str(), p.fleet_at_start[i], chargers.c_str(),
                ground.c_str());
  }
  std::printf("  flights planned/demanded (row: from, column: to)\n  %-10s", "");
  for (std::size_t j = 0; j < V; ++j) std::printf(" %9s", ids[j].id.c_str());
  std::printf("\n");
  for (std::size_t i = 0; i < V; ++i) {
    std::printf("  %-10s", ids[i].id.c_str());
    for (std::size_t j = 0; j < V; ++j) {
      const std::string cell = i == j ? "-"
                                      : std::to_string(p.flights_planned[i * V + j]) + "/" +
                                            std::to_string(p.flights_demanded[i * V + j]);
      std::printf(" %9s", cell.c_str());
    }
    std::printf("\n");
  }
}

void write_profile_json(std::ostream& o, const planning::PlanProfile& p,
                        const sdk::PlanningInputs& in, const std::vector<sdk::VertiportInfo>& ids) {
  const auto V = static_cast<std::size_t>(p.vertiports);
  if (V == 0 || p.charger_peak.size() != V) return;
  auto limit_json = [](const std::vector<int>& limits, std::size_t i) {
    return i < limits.size() && limits[i] >= 0 ? std::to_string(limits[i]) : std::string("null");
  };
  o << ",\n  \"vertiports\": [";
  for (std::size_t i = 0; i < V; ++i)
    o << (i ? "," : "") << "\n    {\"id\": " << json_string(ids[i].id)
      << ", \"fleet_at_start\": " << p.fleet_at_start[i]
      << ", \"charger_peak\": " << p.charger_peak[i]
      << ", \"charger_peak_s\": " << p.charger_peak_step[i] * in.step_s
      << ", \"chargers\": " << limit_json(in.chargers, i)
      << ", \"ground_peak\": " << p.ground_peak[i]
      << ", \"ground_peak_s\": " << p.ground_peak_step[i] * in.step_s
      << ", \"parking_pads\": " << limit_json(in.parking_pads, i) << "}";
  o << "\n  ],\n  \"flights_by_pair\": [";
  bool first = true;
  for (std::size_t i = 0; i < V; ++i)
    for (std::size_t j = 0; j < V; ++j) {
      if (i == j) continue;
      o << (first ? "" : ",") << "\n    {\"from\": " << json_string(ids[i].id)
        << ", \"to\": " << json_string(ids[j].id)
        << ", \"planned\": " << p.flights_planned[i * V + j]
        << ", \"demanded\": " << p.flights_demanded[i * V + j] << "}";
      first = false;
    }
  o << "\n  ]";
}

}  // namespace

int plan_command(const GlobalOptions& global, const ScenarioOptions& scenario_options,
                 const PlanOptions& options) {
  config::Scenario scenario = load_with(scenario_options, options);
  scenario.planning.plan_dir.clear();  // `plan` always solves
  const plugin::PluginCatalog catalog =
      open_catalog(HostOptions{global.plugin_paths, true}, &scenario);
  ScenarioPlugins plugins = load_plugins(catalog, scenario, /*with_planner=*/true);
  // The plan's files are published as one set (app/output_folder.hpp); the folder is locked
  // before the solve, so a second `plan` into it fails at once rather than after its solve.
  // A plan without a schedule has no plan.json, and the set replaces the folder's earlier
  // plan.json, so a run that reads this folder never flies an older plan.
  const fs::path dir = options.output.empty() ? scenario.output_dir / "plan" : options.output;
  OutputFolder folder(dir, "plan-info.json", "plan");
  folder.open();
  folder.replaces("plan.json");
  sdk::RunPlan run;
  if (!options.inputs.empty()) {
    run.inputs = planning::read_planning_inputs_json(options.inputs);
    if (run.inputs.vertiports != static_cast<int>(scenario.network.vertiports.size())) {
      throw std::runtime_error("the planning inputs in '" + options.inputs.string() + "' have " +
                               std::to_string(run.inputs.vertiports) +
                               " vertiports, the scenario " +
                               std::to_string(scenario.network.vertiports.size()));
    }
  } else {
    run.inputs = planning_inputs(scenario, plugins, generate_passengers(scenario, plugins));
  }
  const sdk::PlanningInputs& in = run.inputs;
  run.plan = plugins.planner.call("plan", [&](sdk::FleetPlanner& p) { return p.plan(in); });
  const sdk::Plan& plan = run.plan;

  std::printf("plan for %s: %s, fleet %d, %zu flight groups, %zu charge groups\n",
              scenario.name.c_str(), sdk::to_string(plan.status), plan.fleet_size,
              plan.flights.size(), plan.charges.size());
  std::printf(
      "  rows %lld, columns %lld (%lld integer), objective %.6f, bound %.6f, gap %.4g, %.2f s\n",
      static_cast<long long>(plan.rows), static_cast<long long>(plan.columns),
      static_cast<long long>(plan.integer_columns), plan.objective, plan.best_bound,
      plan.relative_gap, plan.solve_s);
  if (!plan.message.empty()) std::printf("  %s\n", plan.message.c_str());

  const auto& ids = scenario.network.vertiports;
  const bool solved =
      plan.status == sdk::PlanStatus::optimal || plan.status == sdk::PlanStatus::feasible;
  const planning::PlanProfile profile = planning::plan_profile(run);
  if (solved) print_profile(profile, in, ids);

  const bool replaces_a_plan = !solved && fs::exists(dir / "plan.json");
  const auto stage = [&](const char* name, const std::function<void(std::ostream&)>& body) {
    publish(folder.staging() / name, body);
  };
  auto soc = [&](int level) { return in.reserve_soc + level * in.level_soc; };
  stage("flight_schedule.csv", [&](std::ostream& o) {
    o << "origin,destination,departure_step,departure_s,soc_level,soc,count\n";
    for (const auto& f : plan.flights) {
      o << ids[static_cast<std::size_t>(f.origin)].id << ','
        << ids[static_cast<std::size_t>(f.destination)].id << ',' << f.departure_step << ','
        << f.departure_step * in.step_s << ',' << f.soc_level << ',' << soc(f.soc_level) << ','
        << f.count << '\n';
    }
  });
  stage("charge_schedule.csv", [&](std::ostream& o) {
    o << "vertiport,start_step,start_s,from_level,to_level,initial_soc,target_soc,count\n";
    for (const auto& c : plan.charges) {
      o << ids[static_cast<std::size_t>(c.vertiport)].id << ',' << c.start_step << ','
        << c.start_step * in.step_s << ',' << c.from_level << ',' << c.to_level << ','
        << soc(c.from_level) << ',' << soc(c.to_level) << ',' << c.count << '\n';
    }
  });
  std::vector<std::string> names;
  for (const auto& v : ids) names.push_back(v.id);
  // Only a plan that can be flown becomes a plan file (planning.plan of a run reads it).
  if (solved)
    stage("plan.json", [&](std::ostream& o) { planning::write_plan_json(run, names, o); });
  stage("plan_summary.json", [&](std::ostream& o) {
    o.precision(17);
    o << "{\n  \"scenario\": " << json_string(scenario.name) << ",\n  \"status\": \""
      << sdk::to_string(plan.status) << "\",\n  \"fleet_size\": " << plan.fleet_size
      << ",\n  \"objective\": " << json_number(plan.objective)
      << ",\n  \"best_bound\": " << json_number(plan.best_bound)
      << ",\n  \"relative_gap\": " << json_number(plan.relative_gap)
      << ",\n  \"rows\": " << plan.rows << ",\n  \"columns\": " << plan.columns
      << ",\n  \"integer_columns\": " << plan.integer_columns << ",\n  \"steps\": " << in.steps
      << ",\n  \"step_s\": " << in.step_s << ",\n  \"soc_levels\": " << in.soc_levels
      << ",\n  \"message\": " << json_string(plan.message);
    if (solved) write_profile_json(o, profile, in, ids);
    o << "\n}\n";
  });
  folder.commit(
      {{"vertisim", json_string(VERTISIM_VERSION)},
       {"scenario_file", json_string(fs::absolute(scenario.source_file).string())},
       {"inputs_file", options.inputs.empty() ? std::string("null")
                                              : json_string(fs::absolute(options.inputs).string())},
       {"status", json_string(sdk::to_string(plan.status))},
       {"solve_s", json_number(plan.solve_s)}});
  if (replaces_a_plan)
    std::printf("the earlier plan.json in %s was removed: this plan has no schedule\n",
                dir.string().c_str());
  std::printf("schedules in %s\n", dir.string().c_str());
  return solved ? 0 : 1;
}

}  // namespace vertisim::app
