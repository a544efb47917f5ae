#include "app/commands.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/scenario_run.hpp"
#include "vertisim/sdk/atomic_file.hpp"

namespace vertisim::app {

config::Scenario load(const ScenarioOptions& options) {
  std::vector<std::string> overrides = options.overrides;
  if (options.seed) overrides.push_back("seed=" + std::to_string(*options.seed));
  return config::load_scenario(options.file, overrides);
}

namespace {

HostOptions host_options(const GlobalOptions& global) {
  return HostOptions{global.plugin_paths, true};
}

// `plugins` and `validate` check libraries: each is loaded in a child process first, so one
// that crashes while loading is listed as refused instead of taking the command down.
HostOptions probing_host_options(const GlobalOptions& global) {
  HostOptions options = host_options(global);
  options.probe_libraries = true;
  return options;
}

void print_summary(const config::Scenario& s, const RunReport& r) {
  std::printf(
      "scenario %s (seed %llu): %zu vertiports, fleet %d, %zu passengers, %llu events in %.1f ms\n",
      s.name.c_str(), static_cast<unsigned long long>(s.seed), s.network.vertiports.size(), r.fleet,
      r.passengers, static_cast<unsigned long long>(r.events), r.simulate_wall_s * 1e3);
  std::size_t width = 0;
  for (const auto& m : r.summary.metrics) width = std::max(width, m.name.size());
  for (const auto& m : r.summary.metrics) {
    std::printf("  %-*s %14.6g %s\n", static_cast<int>(width), m.name.c_str(), m.value,
                m.unit == "1" ? "" : m.unit.c_str());
  }
  if (!r.written.empty()) {
    std::printf("outputs in %s:\n", r.output_dir.string().c_str());
    for (const auto& f : r.written) std::printf("  %s\n", f.filename().string().c_str());
  }
}

}  // namespace

int run_command(const GlobalOptions& global, const ScenarioOptions& scenario_options,
                const RunCommandOptions& options) {
  const config::Scenario scenario = load(scenario_options);
  const plugin::PluginCatalog catalog = open_catalog(host_options(global), &scenario);
  ScenarioPlugins plugins = load_plugins(catalog, scenario);
  RunOptions run;
  run.output_dir = options.output_dir;
  run.write_outputs = !options.no_outputs;
  run.strict = options.strict;
  const RunReport report = run_scenario(scenario, plugins, run);
  print_summary(scenario, report);
  if (!options.result.empty()) {
    // One metric a line, name TAB value TAB unit: what `vertisim sweep` reads back.
    sdk::AtomicFile out(options.result);
    char value[32];
    std::vector<sdk::Metric> metrics = report.summary.metrics;
    // The sweep records the day's wall time too (the outputs leave it out: run-info.json).
    metrics.push_back({"simulation.wall_s", report.simulate_wall_s, "s"});
    for (const sdk::Metric& m : metrics) {
      std::snprintf(value, sizeof value, "%.17g", m.value);
      out.stream() << m.name << '\t' << value << '\t' << m.unit << '\n';
    }
    out.commit();
  }
  return 0;
}

int validate_command(const GlobalOptions& global, const ScenarioOptions& scenario_options) {
  const config::Scenario scenario = load(scenario_options);
  const plugin::PluginCatalog catalog = open_catalog(probing_host_options(global), &scenario);
  ScenarioPlugins plugins = load_plugins(catalog, scenario);
  const std::size_t passengers =
      generate_passengers(scenario, plugins).size();  // demand errors too
  network::DayInputs layouts;
  layouts.network = scenario.network;
  apply_layouts(scenario, layouts);  // layout-preset errors too
  std::printf(
      "%s: valid scenario '%s': %zu vertiports, fleet %d, plugins %s %s %s %s %s, %zu output "
      "sinks, %zu passengers\n",
      scenario_options.file.string().c_str(), scenario.name.c_str(),
      scenario.network.vertiports.size(), scenario.fleet.size, scenario.wind.name.c_str(),
      scenario.aircraft.name.c_str(), scenario.charger.name.c_str(), scenario.demand.name.c_str(),
      scenario.dispatch.name.c_str(), scenario.outputs.size(), passengers);
  return 0;
}

int plugins_command(const GlobalOptions& global, const std::string& scenario_file) {
  std::optional<config::Scenario> scenario;
  if (!scenario_file.empty()) scenario = config::load_scenario(scenario_file);
  const plugin::PluginCatalog catalog =
      open_catalog(probing_host_options(global), scenario ? &*scenario : nullptr);

  std::printf("search path:\n");
  for (const auto& f : catalog.folders()) {
    std::error_code ec;
    const bool found = std::filesystem::is_directory(f.folder, ec);
    std::printf("  %s (%s%s)\n", f.folder.string().c_str(), f.origin.c_str(),
                found ? "" : ", missing");
  }
  std::size_t name_w = 4, version_w = 7;
  for (const auto& p : catalog.plugins()) {
    name_w = std::max(name_w, p.name.size());
    version_w = std::max(version_w, p.version.size());
  }
  std::printf("\n%-*s  %-8s  %-*s  %s\n", static_cast<int>(name_w), "NAME", "KIND",
              static_cast<int>(version_w), "VERSION", "LIBRARY");
  for (const auto& p : catalog.plugins()) {
    std::printf("%-*s  %-8s  %-*s  %s\n", static_cast<int>(name_w), p.name.c_str(),
                sdk::to_string(p.kind), static_cast<int>(version_w), p.version.c_str(),
                p.library.string().c_str());
  }
  for (const auto& p : catalog.plugins()) spdlog::debug("{}: {}", p.name, p.summary);
  if (!catalog.refusals().empty()) {
    std::printf("\nrefused libraries:\n");
    for (const auto& r : catalog.refusals())
      std::printf("  %s: %s\n", r.library.string().c_str(), r.reason.c_str());
  }
  if (!catalog.shadowed().empty()) {
    std::printf("\nshadowed by a library of the same name earlier in the search path:\n");
    for (const auto& s : catalog.shadowed()) std::printf("  %s\n", s.string().c_str());
  }
  return 0;
}

namespace {

// "power (kW)", "fraction", "list of strings", "map (south, north, west, east)".
std::string kind_text(const plugin::ParamInfo& p) {
  switch (p.kind) {
    case sdk::ParamKind::quantity: {
      const auto unit = sdk::find_unit(p.unit);
      return std::string(unit ? sdk::to_string(unit->dimension) : "quantity") + " (" + p.unit + ")";
    }
    case sdk::ParamKind::list: return p.unit.empty() ? "list" : "list of " + p.unit;
    case sdk::ParamKind::map: return p.unit.empty() ? "map" : "map (" + p.unit + ")";
    default: return sdk::to_string(p.kind);
  }
}

std::string range_text(const plugin::ParamInfo& p) {
  if (p.kind == sdk::ParamKind::choice && !p.range.empty()) return "one of " + p.range;
  return p.range;
}

std::string default_text(const plugin::ParamInfo& p) {
  if (!p.fallback.empty()) return p.fallback;
  return p.range == "required" ? std::string() : std::string("none");
}

// A Markdown table cell: '|' escaped.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

void print_markdown(const plugin::PluginInfo& info) {
  if (!info.declares_parameters) {
    std::printf("`%s` does not declare its parameters.\n", info.name.c_str());
    return;
  }
  if (info.parameters.empty()) {
    std::printf("`%s` takes no parameters.\n", info.name.c_str());
    return;
  }
  std::printf("| key | kind / unit | default | range | meaning |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const auto& p : info.parameters) {
    const std::string fallback = default_text(p);
    const std::string range = range_text(p);
    std::printf("| `%s` | %s | %s | %s | %s |\n", p.name.c_str(), cell(kind_text(p)).c_str(),
                fallback.empty() ? "—" : ("`" + cell(fallback) + "`").c_str(),
                range.empty() ? "—" : cell(range).c_str(), cell(p.doc).c_str());
  }
}

void print_table(const plugin::PluginInfo& info) {
  std::printf("%s: %s plugin, version %s\n", info.name.c_str(), sdk::to_string(info.kind),
              info.version.c_str());
  std::printf("library: %s\n", info.library.string().c_str());
  std::printf("summary: %s\n", info.summary.c_str());
  if (!info.declares_parameters) {
    std::printf("\nparameters: not declared\n");
    return;
  }
  if (info.parameters.empty()) {
    std::printf("\nparameters: none\n");
    return;
  }
  struct Row {
    std::string name, kind, fallback, range, doc;
  };
  std::vector<Row> rows{{"NAME", "KIND/UNIT", "DEFAULT", "RANGE", "DOC"}};
  for (const auto& p : info.parameters) {
    const std::string fallback = default_text(p);
    const std::string range = range_text(p);
    rows.push_back({p.name, kind_text(p), fallback.empty() ? "-" : fallback,
                    range.empty() ? "-" : range, p.doc});
  }
  // Widths in characters, not bytes (the docs use "≤", "α", "—").
  const auto width = [](const std::string& s) {
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  std::size_t w[4] = {0, 0, 0, 0};
  for (const auto& r : rows) {
    w[0] = std::max(w[0], width(r.name));
    w[1] = std::max(w[1], width(r.kind));
    w[2] = std::max(w[2], width(r.fallback));
    w[3] = std::max(w[3], width(r.range));
  }
  const auto padded = [&](const std::string& s, std::size_t n) {
    return s + std::string(n - width(s), ' ');
  };
  std::printf("\nparameters:\n");
  for (const auto& r : rows) {
    std::printf("  %s  %s  %s  %s  %s\n", padded(r.name, w[0]).c_str(),
                padded(r.kind, w[1]).c_str(), padded(r.fallback, w[2]).c_str(),
                padded(r.range, w[3]).c_str(), r.doc.c_str());
  }
}

}  // namespace

int describe_plugin_command(const GlobalOptions& global, const std::string& scenario_file,
                            const std::string& name, bool markdown) {
  std::optional<config::Scenario> scenario;
  if (!scenario_file.empty()) scenario = config::load_scenario(scenario_file);
  const plugin::PluginCatalog catalog =
      open_catalog(host_options(global), scenario ? &*scenario : nullptr);
  const plugin::PluginInfo* info = catalog.find(name);
  if (info == nullptr) {
    std::vector<std::string> names;
    for (const auto& p : catalog.plugins()) names.push_back(p.name);
    const auto guess = sdk::closest_match(name, names);
    std::string message = "plugins --describe: unknown plugin '" + name + "'";
    if (guess) message += "; did you mean '" + *guess + "'?";
    message += " (`vertisim plugins` lists them)";
    std::fprintf(stderr, "vertisim: error: %s\n", message.c_str());
    return 2;
  }
  if (markdown)
    print_markdown(*info);
  else
    print_table(*info);
  return 0;
}

}  // namespace vertisim::app
