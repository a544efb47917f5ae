// `vertisim fly` (one flight, phase by phase) and `vertisim flight-table` (every departure hour
// of a wind period, every route and direction).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <sstream>

#include "app/commands.hpp"
#include "app/progress.hpp"
#include "app/scenario_run.hpp"
#include "flight/flight_table.hpp"
#include "network/engine_flights.hpp"
#include "vertisim/sdk/atomic_file.hpp"
#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::app {
namespace {

int vertiport_index(const config::Scenario& s, const std::string& id, int fallback) {
  if (id.empty()) return fallback;
  return sdk::require_vertiport(s.network, id, {"--from/--to", 0, 0}, "");
}

// Seconds since the scenario start: a plain number of seconds, or a UTC date-time.
double parse_time(const std::string& text, const config::Scenario& s, const char* what) {
  std::string why;
  if (const auto q = sdk::parse_quantity(text, sdk::Dimension::time, "s", &why)) return q->value_si;
  if (const auto t = sdk::parse_utc_time(text, &why))
    return *t - static_cast<double>(s.start_unix_s);
  throw sdk::ParamError({what, 0, 0}, "",
                        "expected seconds since the scenario start ('3600', '8 h') or a UTC time "
                        "('2019-07-01T08:00:00Z'), found '" +
                            text + "'",
                        why);
}

void write_output(const std::filesystem::path& file,
                  const std::function<void(std::ostream&)>& body) {
  if (file.empty() || file == "-") {
    body(std::cout);
    std::cout.flush();
    return;
  }
  sdk::AtomicFile out(file);
  body(out.stream());
  out.commit();
}

void print_phase_table(const flight::FlightResult& r, const std::string& from,
                       const std::string& to) {
  constexpr double kMile = 1609.344, kMph = kMile / 3600.0;
  std::printf("%s -> %s: %.1f mi, departure t = %.0f s, mass %.0f kg\n", from.c_str(), to.c_str(),
              r.distance_m / kMile, r.departure_time_s, r.mass_kg);
  std::printf("%-19s %9s %9s %9s %9s %10s %11s\n", "phase", "time_s", "dist_mi", "tas_mph",
              "gs_mph", "power_kw", "energy_kwh");
  for (const auto& p : r.phases) {
    std::printf("%-19s %9.1f %9.2f %9.1f %9.1f %10.1f %11.3f\n", sdk::to_string(p.phase),
                p.duration_s, p.distance_m / kMile, p.mean_tas_mps / kMph,
                p.mean_ground_speed_mps / kMph, p.mean_power_w / 1e3, p.energy_j / 3.6e6);
  }
  std::printf("%-19s %9.1f %9.2f %9s %9s %10s %11.3f\n", "total", r.duration_s,
              r.distance_m / kMile, "", "", "", r.energy_j / 3.6e6);
  std::printf("duration %.1f min, energy %.2f kWh, SoC %.1f %% -> %.1f %%%s, RTA fallbacks %u\n",
              r.duration_s / 60.0, r.energy_j / 3.6e6, 100 * r.initial_soc, 100 * r.final_soc,
              r.below_reserve ? " (BELOW RESERVE)" : "", r.rta_fallbacks);
}

}  // namespace

int fly_command(const GlobalOptions& global, const ScenarioOptions& scenario_options,
                const FlyOptions& options) {
  const config::Scenario scenario = load(scenario_options);
  const plugin::PluginCatalog catalog =
      open_catalog(HostOptions{global.plugin_paths, true}, &scenario);
  ScenarioPlugins plugins = load_plugins(catalog, scenario);
  const int from = vertiport_index(scenario, options.from, 0);
  const int to = vertiport_index(scenario, options.to, 1);
  if (from == to)
    throw sdk::ParamError({"--from/--to", 0, 0}, "",
                          "origin and destination are the same vertiport");

  const flight::ProfileSpec profile = read_profile(scenario.flight_profile);
  const network::EngineFlights engine(scenario.network, profile, *plugins.wind, *plugins.aircraft);
  flight::FlightConditions conditions;
  conditions.departure_time_s = parse_time(options.depart, scenario, "--depart");
  conditions.passengers = options.passengers;
  conditions.initial_soc = options.initial_soc;
  conditions.want_trajectory = !options.trajectory_file.empty();
  flight::FlightResult result;
  plugin::guarded_call(plugins.wind.name() + " or " + plugins.aircraft.name(), "", "a flight", [&] {
    flight::fly(engine.plan(from, to), conditions, *plugins.wind, *plugins.aircraft, result);
  });

  const auto& a = scenario.network.vertiports[static_cast<std::size_t>(from)];
  const auto& b = scenario.network.vertiports[static_cast<std::size_t>(to)];
  if (options.format == "csv") {
    write_output("-", [&](std::ostream& o) { flight::write_phase_table_csv(result, o); });
  } else if (options.format == "json") {
    write_output("-", [&](std::ostream& o) { flight::write_phase_table_json(result, o); });
  } else {
    print_phase_table(result, a.id, b.id);
  }
  if (!options.trajectory_file.empty()) {
    write_output(options.trajectory_file,
                 [&](std::ostream& o) { flight::write_trajectory_csv(result, o); });
  }
  return 0;
}

int flight_table_command(const GlobalOptions& global, const ScenarioOptions& scenario_options,
                         const FlightTableOptions& options) {
  const config::Scenario scenario = load(scenario_options);
  const plugin::PluginCatalog catalog =
      open_catalog(HostOptions{global.plugin_paths, true}, &scenario);
  ScenarioPlugins plugins = load_plugins(catalog, scenario);

  double start_s = 0.0, end_s = scenario.horizon_s;
  if (!options.period.empty()) {
    const auto slash = options.period.find('/');
    if (slash == std::string::npos) {
      throw sdk::ParamError({"--period", 0, 0}, "",
                            "expected <start>/<end>, found '" + options.period + "'",
                            "e.g. 2015-01-01/2020-01-01");
    }
    start_s = parse_time(options.period.substr(0, slash), scenario, "--period");
    end_s = parse_time(options.period.substr(slash + 1), scenario, "--period");
  }
  if (!(options.step_h > 0) || !(end_s > start_s)) {
    throw sdk::ParamError({"--period/--step", 0, 0}, "",
                          "the period must be non-empty and the step positive");
  }

  flight::FlightTableSpec spec;
  for (std::size_t i = 0; i < scenario.network.vertiports.size(); ++i) {
    for (std::size_t j = i + 1; j < scenario.network.vertiports.size(); ++j) {
      const auto& a = scenario.network.vertiports[i];
      const auto& b = scenario.network.vertiports[j];
      spec.routes.push_back({{a.id, a.position, 0.0}, {b.id, b.position, 0.0}});
    }
  }
  spec.both_directions = true;
  spec.departure_times_s = flight::hourly_departures(start_s, end_s, options.step_h * 3600.0);
  spec.passengers = options.passengers;
  spec.threads = options.threads;

  const std::size_t total = spec.departure_times_s.size() * spec.routes.size() * 2;
  Progress progress("flight table", total);
  std::mutex progress_mutex;
  const flight::ProfileSpec profile = read_profile(scenario.flight_profile);
  const auto t0 = std::chrono::steady_clock::now();
  flight::FlightTable table;
  plugin::guarded_call(plugins.wind.name() + " or " + plugins.aircraft.name(), "",
                       "the flight table", [&] {
                         table = flight::compute_flight_table(
                             spec, *plugins.wind, *plugins.aircraft, profile,
                             [&](std::size_t done, std::size_t all) {
                               const std::lock_guard lock(progress_mutex);
                               progress.update(done * total / std::max<std::size_t>(all, 1));
                             });
                       });
  progress.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_output(options.output, [&](std::ostream& o) { flight::write_flight_table_csv(table, o); });
  spdlog::info("{} flights ({} routes x 2 directions x {} departures) in {:.2f} s",
               table.rows.size(), spec.routes.size(), spec.departure_times_s.size(), seconds);
  return 0;
}

}  // namespace vertisim::app
