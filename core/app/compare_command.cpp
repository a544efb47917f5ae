// `vertisim compare`: the same scenario under several variants (plugin choices or parameters),
// side by side. The first use is the paper's comparison of the on-demand heuristic with the
// optimizer-driven dispatch.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "app/commands.hpp"
#include "app/scenario_run.hpp"
#include "vertisim/sdk/atomic_file.hpp"

namespace vertisim::app {
namespace {

namespace fs = std::filesystem;

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<Variant> default_variants(const config::Scenario& base) {
  Variant heuristic{"on_demand", {}};
  if (base.dispatch.name != "dispatch.on_demand") {
    heuristic.overrides = {"plugins.dispatch.plugin=dispatch.on_demand"};
  }
  Variant optimized{"optimized", {}};
  if (base.dispatch.name != "dispatch.optimized") {
    optimized.overrides = {"plugins.dispatch.plugin=dispatch.optimized"};
  }
  return {heuristic, optimized};
}

// The rows of the table: summary metrics by name, in this order, when any variant has them.
struct Row {
  const char* metric;
  const char* label;
};
constexpr Row kRows[] = {
    {"fleet.size", "fleet"},
    {"flights.flown", "flights"},
    {"flights.empty", "empty (repositioning) flights"},
    {"flights.mean_passengers", "passengers per flight"},
    {"energy.flight_kwh", "flight energy"},
    {"energy.charged_kwh", "energy charged"},
    {"charging.sessions", "charge sessions"},
    {"passengers.arrived", "passengers"},
    {"passengers.delivered", "delivered"},
    {"passengers.unserved", "spill (unserved)"},
    {"passengers.wait_s.mean", "wait mean"},
    {"passengers.wait_s.p95", "wait p95"},
    {"passengers.wait_s.max", "wait max"},
    {"aircraft.utilization", "aircraft utilization"},
    {"holding.count", "holds at the fix"},
    {"plan.flights.planned", "planned flights"},
    {"plan.flights.pending_at_end", "planned flights not flown"},
    {"plan.flight_delay_s.mean", "delay vs plan mean"},
    {"plan.flight_delay_s.p95", "delay vs plan p95"},
    {"plan.flight_delay_s.max", "delay vs plan max"},
    {"plan.solve_s", "plan solve time"},
    {"simulation.wall_s", "simulation time"},
};

std::string cell(double v, const std::string& unit) {
  char buf[64];
  const char* sep = unit == "1" ? "" : " ";
  const char* u = unit == "1" ? "" : unit.c_str();
  if ((unit == "1" && v == std::floor(v) && std::abs(v) < 1e15) || std::abs(v) >= 100.0)
    std::snprintf(buf, sizeof buf, "%.0f%s%s", v, sep, u);
  else
    std::snprintf(buf, sizeof buf, "%.4g%s%s", v, sep, u);
  return buf;
}

// The label of a variant's override in marks and errors: the variant and the assignment.
std::string override_label(const Variant& v, const std::string& assignment) {
  return "variant '" + v.name + "', override '" + assignment + "'";
}

// A bad-input error met while loading a variant: kept when it points into one of the variant's
// overrides (its label names the variant), else the variant is named in the hint.
sdk::ParamError name_variant(const sdk::ParamError& e, const Variant& v) {
  for (const std::string& a : v.overrides)
    if (e.mark().file == override_label(v, a)) return e;
  const std::string where = "in variant '" + v.name + "'";
  return sdk::ParamError(e.mark(), e.key_path(), e.problem(),
                         e.hint().empty() ? where : e.hint() + "; " + where);
}

// Every plugin slot of a scenario.
std::vector<const config::PluginChoice*> plugin_slots(const config::Scenario& s) {
  std::vector<const config::PluginChoice*> slots{&s.wind, &s.aircraft, &s.charger, &s.demand,
                                                 &s.dispatch};
  if (s.planner) slots.push_back(&*s.planner);
  for (const auto& o : s.outputs) slots.push_back(&o);
  return slots;
}

// The scenario of a variant: the base file, --set, the variant's overrides, --seed. A slot whose
// plugin the variant swaps (plugins.dispatch.plugin=dispatch.optimized) gets the new plugin's
// default params: the base's params, written for the old plugin, are reset to {} before the
// variant's overrides, so params the variant sets itself still apply.
config::Scenario load_variant(const ScenarioOptions& options, const config::Scenario& base,
                              const Variant& v) {
  auto overrides = [&](const std::vector<std::string>& resets) {
    std::vector<config::LabelledOverride> all;
    for (const std::string& a : options.overrides) all.push_back({a});
    for (const std::string& r : resets) all.push_back({r, "variant '" + v.name + "', reset"});
    for (const std::string& a : v.overrides) all.push_back({a, override_label(v, a)});
    if (options.seed) all.push_back({"seed=" + std::to_string(*options.seed), "--seed"});
    return all;
  };
  config::Scenario s = config::load_scenario_labelled(options.file, overrides({}));
  std::vector<std::string> resets;
  for (const config::PluginChoice* slot : plugin_slots(s))
    for (const config::PluginChoice* was : plugin_slots(base))
      if (slot->instance == was->instance && slot->name != was->name) {
        spdlog::info("variant {}: {} is {} instead of {}; {} start from its defaults", v.name,
                     slot->instance, slot->name, was->name, was->params_path);
        resets.push_back(was->params_path + "={}");
      }
  if (resets.empty()) return s;
  return config::load_scenario_labelled(options.file, overrides(resets));
}

// An error message on one line (an audit failure lists its findings on lines of their own).
std::string one_line(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n') {
      out += text[i];
      continue;
    }
    while (i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '\t')) ++i;
    if (i + 1 < text.size()) out += out.empty() || out.back() == ':' ? " " : "; ";
  }
  return out;
}

// A CSV field, quoted when it must be.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

}  // namespace

Variant parse_variant(const std::string& text) {
  auto fail = [&](const std::string& why) -> Variant {
    throw sdk::ParamError({"--variant", 0, 0}, "", "'" + text + "': " + why,
                          "write NAME: key.path=value; key.path=value");
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) return fail("no ':' after the variant's name");
  Variant v;
  v.name = trim(text.substr(0, colon));
  if (v.name.empty() || v.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTU"
                                                 "VWXYZ0123456789_.-") != std::string::npos)
    return fail("the name must be letters, digits, '_', '.' or '-'");
  std::string rest = text.substr(colon + 1);
  std::size_t p = 0;
  while (p <= rest.size()) {
    auto q = rest.find(';', p);
    if (q == std::string::npos) q = rest.size();
    const std::string a = trim(rest.substr(p, q - p));
    if (!a.empty()) {
      if (a.find('=') == std::string::npos) return fail("'" + a + "' is not key.path=value");
      v.overrides.push_back(a);
    }
    p = q + 1;
  }
  if (v.overrides.empty()) return fail("no key.path=value assignment");
  return v;
}

int compare_command(const GlobalOptions& global, const ScenarioOptions& scenario_options,
                    const CompareOptions& options) {
  const config::Scenario base = load(scenario_options);
  const std::vector<Variant> variants =
      options.variants.empty() ? default_variants(base) : options.variants;
  for (std::size_t i = 0; i < variants.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (variants[i].name == variants[j].name)
        throw sdk::ParamError({"--variant", 0, 0}, "",
                              "two variants are named '" + variants[i].name + "'");

  // Every variant is loaded (and its plugins configured) before the first runs, so a typo in
  // the last one does not cost the runs of the others: bad input stops here (exit 2). Any other
  // failure, here or in its run, marks the variant failed and the others go on.
  const plugin::PluginCatalog catalog = open_catalog(HostOptions{global.plugin_paths, true}, &base);
  std::vector<config::Scenario> scenarios;
  std::vector<std::optional<std::string>> failed(variants.size());
  for (std::size_t i = 0; i < variants.size(); ++i) {
    try {
      scenarios.push_back(load_variant(scenario_options, base, variants[i]));
      try {
        load_plugins(catalog, scenarios.back());
      } catch (const sdk::ParamError&) {
        throw;
      } catch (const std::exception& e) {
        failed[i] = one_line(e.what());
        spdlog::error("variant {} failed: {}", variants[i].name, *failed[i]);
      }
    } catch (const sdk::ParamError& e) {
      throw name_variant(e, variants[i]);
    }
  }

  std::vector<std::map<std::string, sdk::Metric>> results(variants.size());
  std::vector<std::string> plugin_metrics;  // names, in order of first appearance
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (failed[i]) continue;
    spdlog::info("variant {}: {}", variants[i].name, scenarios[i].dispatch.name);
    try {
      ScenarioPlugins plugins = load_plugins(catalog, scenarios[i]);
      RunOptions run;
      run.write_outputs = options.variant_outputs;
      run.output_dir = scenarios[i].output_dir / "compare" / variants[i].name;
      const RunReport report = run_scenario(scenarios[i], plugins, run);
      std::map<std::string, sdk::Metric> m;
      for (const sdk::Metric& metric : report.summary.metrics) m[metric.name] = metric;
      if (report.plan) m["plan.solve_s"] = {"plan.solve_s", report.plan->plan.solve_s, "s"};
      // The policy's metrics() are in the summary too; asked again for their names alone.
      for (const sdk::Metric& metric : plugins.dispatch.call(
               "metrics", [](const sdk::DispatchPolicy& d) { return d.metrics(); }))
        if (std::find(plugin_metrics.begin(), plugin_metrics.end(), metric.name) ==
            plugin_metrics.end())
          plugin_metrics.push_back(metric.name);
      results[i] = std::move(m);
    } catch (const std::exception& e) {
      failed[i] = one_line(e.what());
      spdlog::error("variant {} failed: {}", variants[i].name, *failed[i]);
    }
  }

  // The rows: the metrics of kRows, then the plugins' own metrics, each when any variant has it.
  struct TableRow {
    std::string metric, label;
  };
  std::vector<TableRow> rows;
  auto reported = [&](const std::string& metric) {
    for (const auto& m : results)
      if (m.count(metric)) return true;
    return false;
  };
  for (const Row& r : kRows)
    if (reported(r.metric)) rows.push_back({r.metric, r.label});
  for (const std::string& name : plugin_metrics) {
    const bool listed = std::any_of(std::begin(kRows), std::end(kRows),
                                    [&](const Row& r) { return name == r.metric; });
    if (!listed && reported(name)) rows.push_back({name, name});
  }
  const bool any_failed =
      std::any_of(failed.begin(), failed.end(), [](const auto& f) { return f.has_value(); });

  // The table: one row per metric, one column per variant.
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> header{""};
  for (const Variant& v : variants) header.push_back(v.name);
  table.push_back(header);
  if (any_failed) {
    std::vector<std::string> line{"status"};
    for (const auto& f : failed) line.push_back(f ? "failed" : "ok");
    table.push_back(line);
  }
  for (const TableRow& r : rows) {
    std::vector<std::string> line{r.label};
    for (const auto& m : results) {
      const auto it = m.find(r.metric);
      line.push_back(it == m.end() ? "-" : cell(it->second.value, it->second.unit));
    }
    table.push_back(line);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& line : table)
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  std::printf("%s: %zu variants, seed %llu\n", base.name.c_str(), variants.size(),
              static_cast<unsigned long long>(base.seed));
  for (const auto& line : table) {
    std::printf("  %-*s", static_cast<int>(width[0]), line[0].c_str());
    for (std::size_t c = 1; c < line.size(); ++c)
      std::printf("  %*s", static_cast<int>(width[c]), line[c].c_str());
    std::printf("\n");
  }
  for (std::size_t i = 0; i < variants.size(); ++i)
    if (failed[i]) std::printf("  %s failed: %s\n", variants[i].name.c_str(), failed[i]->c_str());

  const fs::path csv = options.output.empty() ? base.output_dir / "compare.csv" : options.output;
  std::error_code ec;
  if (csv.has_parent_path()) fs::create_directories(csv.parent_path(), ec);
  sdk::AtomicFile out(csv);
  out.stream().precision(17);
  out.stream() << "metric,unit";
  for (const Variant& v : variants) out.stream() << ',' << v.name;
  out.stream() << "\nstatus,";
  for (const auto& f : failed) out.stream() << ',' << (f ? csv_field("failed: " + *f) : "ok");
  out.stream() << '\n';
  for (const TableRow& r : rows) {
    std::string unit;
    for (const auto& m : results)
      if (auto it = m.find(r.metric); it != m.end()) unit = it->second.unit;
    out.stream() << r.metric << ',' << unit;
    for (const auto& m : results) {
      out.stream() << ',';
      if (auto it = m.find(r.metric); it != m.end()) out.stream() << it->second.value;
    }
    out.stream() << '\n';
  }
  out.commit();
  std::printf("table in %s\n", csv.string().c_str());
  if (!any_failed) return 0;
  std::string names;
  std::size_t count = 0;
  for (std::size_t i = 0; i < variants.size(); ++i)
    if (failed[i]) {
      names += (count++ ? ", " : "") + variants[i].name;
    }
  std::fflush(stdout);
  std::fprintf(stderr, "vertisim: error: %zu of %zu variants failed: %s\n", count, variants.size(),
               names.c_str());
  return 1;
}

}  // namespace vertisim::app
