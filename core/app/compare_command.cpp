// `vertisim compare`: the same scenario under several variants (plugin choices or parameters),
// side by side. The first use is the paper's comparison of the on-demand heuristic with the
// optimizer-driven dispatch.
#include <spdlog/spdlog.h>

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
    heuristic.overrides = {"plugins.dispatch.plugin=dispatch.on_demand",
                           "plugins.dispatch.params={}"};
  }
  Variant optimized{"optimized", {}};
  if (base.dispatch.name != "dispatch.optimized") {
    optimized.overrides = {"plugins.dispatch.plugin=dispatch.optimized",
                           "plugins.dispatch.params={}"};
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
  // the last one does not cost the runs of the others.
  std::vector<config::Scenario> scenarios;
  for (const Variant& v : variants) {
    ScenarioOptions so = scenario_options;
    so.overrides.insert(so.overrides.end(), v.overrides.begin(), v.overrides.end());
    scenarios.push_back(load(so));
  }
  const plugin::PluginCatalog catalog = open_catalog(HostOptions{global.plugin_paths, true}, &base);
  for (const config::Scenario& s : scenarios) load_plugins(catalog, s);

  std::vector<std::map<std::string, sdk::Metric>> results;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    spdlog::info("variant {}: {}", variants[i].name, scenarios[i].dispatch.name);
    ScenarioPlugins plugins = load_plugins(catalog, scenarios[i]);
    RunOptions run;
    run.write_outputs = options.variant_outputs;
    run.output_dir = scenarios[i].output_dir / "compare" / variants[i].name;
    const RunReport report = run_scenario(scenarios[i], plugins, run);
    std::map<std::string, sdk::Metric> m;
    for (const sdk::Metric& metric : report.summary.metrics) m[metric.name] = metric;
    if (report.plan) m["plan.solve_s"] = {"plan.solve_s", report.plan->plan.solve_s, "s"};
    results.push_back(std::move(m));
  }

  // The table: one row per metric any variant reports, one column per variant.
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> header{
      "",
  };
  for (const Variant& v : variants) header.push_back(v.name);
  table.push_back(header);
  std::vector<const Row*> rows;
  for (const Row& r : kRows) {
    bool any = false;
    for (const auto& m : results) any = any || m.count(r.metric);
    if (!any) continue;
    rows.push_back(&r);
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

  const fs::path csv = options.output.empty() ? base.output_dir / "compare.csv" : options.output;
  std::error_code ec;
  if (csv.has_parent_path()) fs::create_directories(csv.parent_path(), ec);
  sdk::AtomicFile out(csv);
  out.stream().precision(17);
  out.stream() << "metric,unit";
  for (const Variant& v : variants) out.stream() << ',' << v.name;
  out.stream() << '\n';
  for (const Row* r : rows) {
    std::string unit;
    for (const auto& m : results)
      if (auto it = m.find(r->metric); it != m.end()) unit = it->second.unit;
    out.stream() << r->metric << ',' << unit;
    for (const auto& m : results) {
      out.stream() << ',';
      if (auto it = m.find(r->metric); it != m.end()) out.stream() << it->second.value;
    }
    out.stream() << '\n';
  }
  out.commit();
  std::printf("table in %s\n", csv.string().c_str());
  return 0;
}

}  // namespace vertisim::app
