// `vertisim compare`: the same scenario under several variants (plugin choices or parameters),
// side by side. The first use is the paper's comparison of the on-demand heuristic with the
// optimizer-driven dispatch.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <optional>

#include "app/commands.hpp"
#include "app/scenario_run.hpp"
#include "app/variant_scenario.hpp"
#include "sweep/replication_statistics.hpp"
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

config::Scenario load_variant(const ScenarioOptions& options, const config::Scenario& base,
                              const Variant& v) {
  std::vector<config::LabelledOverride> before, swapping, after;
  for (const std::string& a : options.overrides) before.push_back({a});
  for (const std::string& a : v.overrides) swapping.push_back({a, override_label(v, a)});
  if (options.seed) after.push_back({"seed=" + std::to_string(*options.seed), "--seed"});
  VariantScenario loaded = load_variant_scenario(options.file, base, before, swapping, after,
                                                 "variant '" + v.name + "', reset");
  for (const std::string& note : loaded.resets) spdlog::info("variant {}: {}", v.name, note);
  return std::move(loaded.scenario);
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

namespace {

// One run of a variant's scenario: its metrics by name, with the wall times the outputs leave
// out (simulation.wall_s, and plan.solve_s when it had a plan),
// the names of the policy's own metrics() appended to `plugin_metrics` in order of first
// appearance. Throws what the run throws.
std::map<std::string, sdk::Metric> run_variant(const plugin::PluginCatalog& catalog,
                                               const config::Scenario& scenario,
                                               const RunOptions& run,
                                               std::vector<std::string>& plugin_metrics) {
  ScenarioPlugins plugins = load_plugins(catalog, scenario);
  const RunReport report = run_scenario(scenario, plugins, run);
  std::map<std::string, sdk::Metric> m;
  for (const sdk::Metric& metric : report.summary.metrics) m[metric.name] = metric;
  m["simulation.wall_s"] = {"simulation.wall_s", report.simulate_wall_s, "s"};
  if (report.plan) m["plan.solve_s"] = {"plan.solve_s", report.plan->plan.solve_s, "s"};
  // The policy's metrics() are in the summary too; asked again for their names alone.
  for (const sdk::Metric& metric :
       plugins.dispatch.call("metrics", [](const sdk::DispatchPolicy& d) { return d.metrics(); }))
    if (std::find(plugin_metrics.begin(), plugin_metrics.end(), metric.name) ==
        plugin_metrics.end())
      plugin_metrics.push_back(metric.name);
  return m;
}

// The rows of the table: the metrics of kRows, then the plugins' own metrics, each when any
// run has it.
struct TableRow {
  std::string metric, label;
};

std::vector<TableRow> table_rows(const std::vector<const std::map<std::string, sdk::Metric>*>& runs,
                                 const std::vector<std::string>& plugin_metrics) {
  std::vector<TableRow> rows;
  auto reported = [&](const std::string& metric) {
    for (const auto* m : runs)
      if (m->count(metric)) return true;
    return false;
  };
  for (const Row& r : kRows)
    if (reported(r.metric)) rows.push_back({r.metric, r.label});
  for (const std::string& name : plugin_metrics) {
    const bool listed = std::any_of(std::begin(kRows), std::end(kRows),
                                    [&](const Row& r) { return name == r.metric; });
    if (!listed && reported(name)) rows.push_back({name, name});
  }
  return rows;
}

// Prints the lines of a table, the first column left-aligned, the others right-aligned.
void print_table(const std::vector<std::vector<std::string>>& table) {
  std::vector<std::size_t> width(table.front().size(), 0);
  auto columns = [](const std::string& s) {  // UTF-8 code points, for '±'
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  for (const auto& line : table)
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], columns(line[c]));
  for (const auto& line : table) {
    std::printf("  %s%*s", line[0].c_str(), static_cast<int>(width[0] - columns(line[0])), "");
    for (std::size_t c = 1; c < line.size(); ++c)
      std::printf("  %*s%s", static_cast<int>(width[c] - columns(line[c])), "", line[c].c_str());
    std::printf("\n");
  }
}

// `compare --replications R` with R > 1: every variant on the seeds first .. first + R − 1.
// `scenarios[i][k]` is variant i's scenario with seed first + k, loaded before any run;
// `failed[i]` a failure of variant i before its runs (its plugins could not be created).
int compare_replicated(const plugin::PluginCatalog& catalog, const config::Scenario& base,
                       const CompareOptions& options, const std::vector<Variant>& variants,
                       std::size_t baseline, std::uint64_t first_seed,
                       const std::vector<std::vector<config::Scenario>>& scenarios,
                       const std::vector<std::optional<std::string>>& failed) {
  const std::size_t replications = options.replications;
  // [variant][seed index]: the metrics of an ok run, or the reason it failed.
  std::vector<std::vector<std::map<std::string, sdk::Metric>>> results(
      variants.size(), std::vector<std::map<std::string, sdk::Metric>>(replications));
  std::vector<std::vector<std::optional<std::string>>> errors(
      variants.size(), std::vector<std::optional<std::string>>(replications));
  std::vector<std::string> plugin_metrics;
  for (std::size_t i = 0; i < variants.size(); ++i)
    for (std::size_t k = 0; k < replications; ++k) {
      const std::uint64_t seed = first_seed + k;
      if (failed[i]) {
        errors[i][k] = failed[i];
        continue;
      }
      const config::Scenario& s = scenarios[i][k];
      spdlog::info("variant {}, seed {}: {}", variants[i].name, seed, s.dispatch.name);
      try {
        RunOptions run;
        run.write_outputs = options.variant_outputs;
        run.output_dir =
            s.output_dir / "compare" / variants[i].name / ("seed-" + std::to_string(seed));
        results[i][k] = run_variant(catalog, s, run, plugin_metrics);
      } catch (const std::exception& e) {
        errors[i][k] = one_line(e.what());
        spdlog::error("variant {}, seed {} failed: {}", variants[i].name, seed, *errors[i][k]);
      }
    }

  std::vector<const std::map<std::string, sdk::Metric>*> all;
  for (std::size_t i = 0; i < variants.size(); ++i)
    for (std::size_t k = 0; k < replications; ++k)
      if (!errors[i][k]) all.push_back(&results[i][k]);
  const std::vector<TableRow> rows = table_rows(all, plugin_metrics);
  auto value = [&](std::size_t i, std::size_t k,
                   const std::string& metric) -> std::optional<double> {
    if (errors[i][k]) return std::nullopt;
    const auto it = results[i][k].find(metric);
    return it == results[i][k].end() ? std::nullopt : std::optional(it->second.value);
  };
  auto unit_of = [&](const std::string& metric) {
    std::string unit;
    for (const auto* m : all)
      if (auto it = m->find(metric); it != m->end()) unit = it->second.unit;
    return unit;
  };
  // Per row and variant: the summary over its ok runs and the paired difference to the baseline.
  struct Cell {
    sweep::Summary summary;
    sweep::PairedDifference difference;
  };
  std::vector<std::vector<Cell>> cells(rows.size(), std::vector<Cell>(variants.size()));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t i = 0; i < variants.size(); ++i) {
      std::vector<double> values, a, b;
      for (std::size_t k = 0; k < replications; ++k) {
        const auto x = value(i, k, rows[r].metric);
        if (x) values.push_back(*x);
        const auto y = value(baseline, k, rows[r].metric);
        if (x && y) a.push_back(*x), b.push_back(*y);
      }
      cells[r][i] = {sweep::summarise(values), sweep::paired_difference(a, b)};
    }
  std::vector<std::size_t> failures(variants.size(), 0);
  std::size_t failed_runs = 0;
  for (std::size_t i = 0; i < variants.size(); ++i)
    for (std::size_t k = 0; k < replications; ++k)
      if (errors[i][k]) ++failures[i], ++failed_runs;

  // The table: one row per metric, one column per variant; then the differences.
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> header{""};
  for (const Variant& v : variants) header.push_back(v.name);
  table.push_back(header);
  if (failed_runs > 0) {
    std::vector<std::string> line{"status"};
    for (std::size_t f : failures)
      line.push_back(
          f == 0 ? "ok" : std::to_string(f) + " of " + std::to_string(replications) + " failed");
    table.push_back(line);
  }
  std::vector<std::string> n_line{"n (ok runs)"};
  for (std::size_t f : failures) n_line.push_back(std::to_string(replications - f));
  table.push_back(n_line);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<std::string> line{rows[r].label};
    const std::string unit = unit_of(rows[r].metric);
    for (std::size_t i = 0; i < variants.size(); ++i)
      line.push_back(sweep::format_interval(cells[r][i].summary, unit));
    table.push_back(line);
  }
  std::printf(
      "%s: %zu variants, seeds %llu..%llu (%zu replications, the same for every "
      "variant), mean ± 95 %% CI\n",
      base.name.c_str(), variants.size(), static_cast<unsigned long long>(first_seed),
      static_cast<unsigned long long>(first_seed + replications - 1), replications);
  print_table(table);
  if (variants.size() > 1) {
    std::vector<std::vector<std::string>> diff;
    std::vector<std::string> head{"difference vs " + variants[baseline].name};
    for (std::size_t i = 0; i < variants.size(); ++i)
      if (i != baseline) head.push_back(variants[i].name);
    diff.push_back(head);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      std::vector<std::string> line{rows[r].label};
      const std::string unit = unit_of(rows[r].metric);
      for (std::size_t i = 0; i < variants.size(); ++i) {
        if (i == baseline) continue;
        const sweep::PairedDifference& d = cells[r][i].difference;
        line.push_back(sweep::format_interval(d.difference, unit) +
                       (d.excludes_zero ? " *" : "  "));
      }
      diff.push_back(line);
    }
    std::printf(
        "paired differences (variant - %s over the seeds both ran; * the 95 %% interval "
        "excludes zero):\n",
        variants[baseline].name.c_str());
    print_table(diff);
  }
  for (std::size_t i = 0; i < variants.size(); ++i)
    for (std::size_t k = 0; k < replications; ++k)
      if (errors[i][k])
        std::printf("  %s seed %llu failed: %s\n", variants[i].name.c_str(),
                    static_cast<unsigned long long>(first_seed + k), errors[i][k]->c_str());

  // The CSV, tidy: one row per metric and variant.
  const fs::path csv = options.output.empty() ? base.output_dir / "compare.csv" : options.output;
  std::error_code ec;
  if (csv.has_parent_path()) fs::create_directories(csv.parent_path(), ec);
  sdk::AtomicFile out(csv);
  std::ostream& o = out.stream();
  o.precision(17);
  o << "metric,unit,variant,n,mean,sd,ci_low,ci_high,diff_mean,diff_low,diff_high,"
       "diff_excludes_zero\n";
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const sweep::Summary& s = cells[r][i].summary;
      o << rows[r].metric << ',' << unit_of(rows[r].metric) << ',' << variants[i].name << ',' << s.n
        << ',';
      if (s.n > 0) o << s.mean;
      o << ',';
      if (s.n > 1) o << s.sd;
      o << ',';
      if (s.has_interval) o << s.low;
      o << ',';
      if (s.has_interval) o << s.high;
      const sweep::Summary& d = cells[r][i].difference.difference;
      o << ',';
      if (i != baseline && d.n > 0) o << d.mean;
      o << ',';
      if (i != baseline && d.has_interval) o << d.low;
      o << ',';
      if (i != baseline && d.has_interval) o << d.high;
      o << ',';
      if (i != baseline) o << (cells[r][i].difference.excludes_zero ? 1 : 0);
      o << '\n';
    }
  out.commit();
  std::printf("table in %s\n", csv.string().c_str());
  if (failed_runs == 0) return 0;
  std::string names;
  for (std::size_t i = 0; i < variants.size(); ++i)
    if (failures[i] > 0)
      names +=
          (names.empty() ? "" : ", ") + variants[i].name + " (" + std::to_string(failures[i]) + ")";
  std::fflush(stdout);
  std::fprintf(stderr, "vertisim: error: %zu of %zu runs failed: %s\n", failed_runs,
               variants.size() * replications, names.c_str());
  return 1;
}

}  // namespace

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
  if (options.replications < 1)
    throw sdk::ParamError({"--replications", 0, 0}, "", "at least 1 replication");
  std::size_t baseline = 0;
  if (!options.baseline.empty()) {
    const auto it = std::find_if(variants.begin(), variants.end(),
                                 [&](const Variant& v) { return v.name == options.baseline; });
    if (it == variants.end()) {
      std::string names;
      for (const Variant& v : variants) names += (names.empty() ? "" : ", ") + v.name;
      throw sdk::ParamError({"--baseline", 0, 0}, "",
                            "no variant is named '" + options.baseline + "'",
                            "the variants are " + names);
    }
    baseline = static_cast<std::size_t>(it - variants.begin());
  }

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

  if (options.replications > 1) {
    // Each variant's scenario for every seed, loaded before the first run too; the seed of
    // a run is the last override (it wins over a variant's own seed=...).
    const std::uint64_t first_seed = scenario_options.seed.value_or(base.seed);
    std::vector<std::vector<config::Scenario>> by_seed(variants.size());
    for (std::size_t i = 0; i < variants.size(); ++i)
      for (std::size_t k = 0; k < options.replications; ++k) {
        ScenarioOptions seeded = scenario_options;
        seeded.seed = first_seed + k;
        try {
          by_seed[i].push_back(load_variant(seeded, base, variants[i]));
        } catch (const sdk::ParamError& e) {
          throw name_variant(e, variants[i]);
        }
      }
    return compare_replicated(catalog, base, options, variants, baseline, first_seed, by_seed,
                              failed);
  }

  std::vector<std::map<std::string, sdk::Metric>> results(variants.size());
  std::vector<std::string> plugin_metrics;  // names, in order of first appearance
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (failed[i]) continue;
    spdlog::info("variant {}: {}", variants[i].name, scenarios[i].dispatch.name);
    try {
      RunOptions run;
      run.write_outputs = options.variant_outputs;
      run.output_dir = scenarios[i].output_dir / "compare" / variants[i].name;
      results[i] = run_variant(catalog, scenarios[i], run, plugin_metrics);
    } catch (const std::exception& e) {
      failed[i] = one_line(e.what());
      spdlog::error("variant {} failed: {}", variants[i].name, *failed[i]);
    }
  }

  std::vector<const std::map<std::string, sdk::Metric>*> ran;
  for (const auto& m : results) ran.push_back(&m);
  const std::vector<TableRow> rows = table_rows(ran, plugin_metrics);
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
