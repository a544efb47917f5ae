#include "planning/plan_file.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <utility>

#include "config/yaml_tree.hpp"
#include "planning/planning_inputs.hpp"
#include "vertisim/sdk/params.hpp"

namespace vertisim::planning {
namespace {

constexpr const char* kFormat = "vertisim-plan";
constexpr int kFormatVersion = 1;
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class T>
void write_array(std::ostream& out, const std::vector<T>& values) {
  out << '[';
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << values[i];
  out << ']';
}

// A schedule as one array per field: compact, and each field readable with Params::numbers.
template <class Row>
void write_columns(std::ostream& out, const char* name, const std::vector<Row>& rows,
                   std::initializer_list<std::pair<const char*, int Row::*>> fields) {
  out << ",\n  \"" << name << "\": {";
  bool first = true;
  for (const auto& [field, member] : fields) {
    std::vector<int> values;
    values.reserve(rows.size());
    for (const Row& r : rows) values.push_back(r.*member);
    out << (first ? "" : ", ") << '"' << field << "\": ";
    write_array(out, values);
    first = false;
  }
  out << '}';
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + '"';
}

// Integers under `key`: each a whole number in [lo, hi]; `size` entries unless size < 0.
std::vector<int> ints(const sdk::Params& p, std::string_view key, long long size, double lo,
                      double hi) {
  const std::vector<double> values = p.numbers(key);
  if (!p.has(key)) p.fail(key, "missing", "expected a list of integers");
  if (size >= 0 && static_cast<long long>(values.size()) != size) {
    p.fail(key,
           "has " + std::to_string(values.size()) + " entries, expected " + std::to_string(size));
  }
  std::vector<int> out;
  out.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (v != std::floor(v) || v < lo || v > hi) {
      p.fail(
          key,
          "entry " + std::to_string(i) + " is " + std::to_string(v) + ", expected an integer in [" +
              std::to_string(static_cast<long long>(lo)) + ", " +
              (std::isinf(hi) ? std::string("inf") : std::to_string(static_cast<long long>(hi))) +
              "]");
    }
    out.push_back(static_cast<int>(v));
  }
  return out;
}

sdk::PlanningInputs read_inputs(const sdk::Params& p) {
  sdk::PlanningInputs in;
  p.allow({"index"});
  in.vertiports = static_cast<int>(p.require_integer("vertiports", {1.0, 1e4}));
  in.steps = static_cast<int>(p.require_integer("steps", {1.0, 1e6}));
  // A step of at most a day (as the scenario's planning.step), a day of at most 366 days.
  in.step_s = p.require_quantity("step_s", sdk::Dimension::time, "s", {1e-3, 86400.0});
  if (!(in.step_s * in.steps <= 366.0 * 86400.0))
    p.fail("steps", std::to_string(in.steps) + " steps of " + std::to_string(in.step_s) +
                        " s span more than 366 days");
  in.soc_levels = static_cast<int>(p.require_integer("soc_levels", {1.0, 1e4}));
  // The levels run from the reserve (level 0) to a full battery (level soc_levels).
  in.reserve_soc = p.require_number("reserve_soc", {0.0, 0.99});
  in.level_soc = p.require_number("level_soc", {1e-6, 1.0});
  if (const double top = in.reserve_soc + in.soc_levels * in.level_soc; std::abs(top - 1.0) > 1e-6)
    p.fail("level_soc",
           "reserve_soc + soc_levels x level_soc is " + std::to_string(top) +
               ", expected 1 (the top level is a full battery)",
           "level_soc = (1 - reserve_soc) / soc_levels = " +
               std::to_string((1.0 - in.reserve_soc) / in.soc_levels));
  const long long cells = static_cast<long long>(in.vertiports) * in.vertiports * in.steps;
  in.flight_demand = ints(p, "flight_demand", cells, 0, 1e9);
  in.flight_steps = ints(p, "flight_steps", cells, 0, 1e9);
  for (int i = 0; i < in.vertiports; ++i)
    for (int j = 0; j < in.vertiports; ++j)
      for (int t = 0; t < in.steps && i != j; ++t)
        if (in.flight_steps[in.index(i, j, t)] < 1)
          p.fail("flight_steps",
                 "entry " + std::to_string(in.index(i, j, t)) +
                     " (a flight between two vertiports) is 0",
                 "a flight takes at least one step");
  in.flight_levels = ints(p, "flight_levels", cells, 0, 1e9);
  in.charge_time_s = p.numbers("charge_time_s");
  if (static_cast<int>(in.charge_time_s.size()) != in.soc_levels) {
    p.fail("charge_time_s", "has " + std::to_string(in.charge_time_s.size()) +
                                " entries, expected soc_levels = " + std::to_string(in.soc_levels));
  }
  for (double g : in.charge_time_s)
    if (!(g >= 0.0) || !std::isfinite(g))
      p.fail("charge_time_s", "every charge time must be a finite number of seconds >= 0");
  in.chargers = ints(p, "chargers", in.vertiports, -1, 1e9);
  // Absent (plans written before the planner knew parking limits) or empty: no limit.
  if (!p.numbers("parking_pads").empty())
    in.parking_pads = ints(p, "parking_pads", in.vertiports, -1, 1e9);
  return in;
}

}  // namespace

void write_plan_json(const sdk::RunPlan& run, const std::vector<std::string>& ids,
                     std::ostream& out) {
  const sdk::Plan& plan = run.plan;
  const auto precision = out.precision(17);
  out << "{\n  \"format\": \"" << kFormat << "\",\n  \"version\": " << kFormatVersion
      << ",\n  \"vertiport_ids\": [";
  for (std::size_t i = 0; i < ids.size(); ++i) out << (i ? ", " : "") << quoted(ids[i]);
  out << "],\n  \"status\": \"" << sdk::to_string(plan.status)
      << "\",\n  \"message\": " << quoted(plan.message)
      << ",\n  \"fleet_size\": " << plan.fleet_size << ",\n  \"objective\": " << plan.objective
      << ",\n  \"best_bound\": " << plan.best_bound
      << ",\n  \"relative_gap\": " << plan.relative_gap << ",\n  \"rows\": " << plan.rows
      << ",\n  \"columns\": " << plan.columns
      << ",\n  \"integer_columns\": " << plan.integer_columns << ",\n  \"initial_idle\": ";
  write_array(out, plan.initial_idle);
  write_columns(out, "flights", plan.flights,
                {{"origin", &sdk::PlannedFlight::origin},
                 {"destination", &sdk::PlannedFlight::destination},
                 {"departure_step", &sdk::PlannedFlight::departure_step},
                 {"soc_level", &sdk::PlannedFlight::soc_level},
                 {"count", &sdk::PlannedFlight::count}});
  write_columns(out, "charges", plan.charges,
                {{"vertiport", &sdk::PlannedCharge::vertiport},
                 {"start_step", &sdk::PlannedCharge::start_step},
                 {"from_level", &sdk::PlannedCharge::from_level},
                 {"to_level", &sdk::PlannedCharge::to_level},
                 {"count", &sdk::PlannedCharge::count}});
  out << ",\n  \"inputs\": ";
  write_planning_inputs_json(run.inputs, out);
  out << "}\n";
  out.precision(precision);
}

sdk::RunPlan read_plan_json(const std::filesystem::path& file,
                            const std::vector<std::string>& ids) {
  const sdk::ParamNode doc = config::load_yaml_file(file);
  if (doc.type != sdk::ParamNode::Type::map) {
    throw sdk::ParamError(doc.mark, "", "expected a plan (a JSON object), found something else",
                          "write one with `vertisim plan`");
  }
  const sdk::Params p(doc, "");
  if (p.require_string("format") != kFormat)
    p.fail("format", "not a VertiSim++ plan file", std::string("expected \"") + kFormat + "\"");
  if (p.require_integer("version") != kFormatVersion) {
    p.fail("version", "unsupported plan file version",
           "this VertiSim++ reads version " + std::to_string(kFormatVersion));
  }
  if (p.strings("vertiport_ids") != ids) {
    std::string want;
    for (const auto& id : ids) want += (want.empty() ? "" : ", ") + id;
    p.fail("vertiport_ids", "the plan is for other vertiports", "the scenario has " + want);
  }
  p.allow({"message", "objective", "best_bound", "relative_gap", "solve_s", "rows", "columns",
           "integer_columns"});
  sdk::RunPlan run;
  run.inputs = read_inputs(p.child("inputs"));
  const sdk::PlanningInputs& in = run.inputs;
  sdk::Plan& plan = run.plan;
  const std::string status = p.choice("status", {"optimal", "feasible"}, "optimal");
  plan.status = status == "optimal" ? sdk::PlanStatus::optimal : sdk::PlanStatus::feasible;
  plan.message = p.string("message", "");
  plan.fleet_size = static_cast<int>(p.require_integer("fleet_size", {0.0, 1e7}));
  plan.objective = p.number("objective", 0.0);
  plan.best_bound = p.number("best_bound", 0.0);
  plan.relative_gap = p.number("relative_gap", 0.0);
  plan.solve_s = p.number("solve_s", 0.0);  // files of VertiSim++ 0.x; now in plan-info.json
  plan.rows = p.integer("rows", 0);
  plan.columns = p.integer("columns", 0);
  plan.integer_columns = p.integer("integer_columns", 0);
  const double V = in.vertiports - 1, S = in.steps - 1, K = in.soc_levels;
  plan.initial_idle = ints(p, "initial_idle", in.vertiports * (in.soc_levels + 1LL), 0, 1e7);
  {
    const sdk::Params f = p.child("flights");
    const auto o = ints(f, "origin", -1, 0, V);
    const long long n = static_cast<long long>(o.size());
    const auto d = ints(f, "destination", n, 0, V);
    const auto t = ints(f, "departure_step", n, 0, S);
    const auto k = ints(f, "soc_level", n, 1, K);
    const auto c = ints(f, "count", n, 1, 1e7);
    for (long long q = 0; q < n; ++q) {
      const auto u = static_cast<std::size_t>(q);
      if (o[u] == d[u]) f.fail("destination", "flight " + std::to_string(q) + " goes nowhere");
      plan.flights.push_back({o[u], d[u], t[u], k[u], c[u]});
    }
  }
  {
    const sdk::Params ch = p.child("charges");
    const auto v = ints(ch, "vertiport", -1, 0, V);
    const long long n = static_cast<long long>(v.size());
    const auto t = ints(ch, "start_step", n, 0, S);
    const auto x = ints(ch, "from_level", n, 0, K - 1);
    const auto y = ints(ch, "to_level", n, 1, K);
    const auto c = ints(ch, "count", n, 1, 1e7);
    for (long long q = 0; q < n; ++q) {
      const auto u = static_cast<std::size_t>(q);
      if (y[u] <= x[u])
        ch.fail("to_level", "charge " + std::to_string(q) + " does not raise the level");
      plan.charges.push_back({v[u], t[u], x[u], y[u], c[u]});
    }
  }
  p.check_no_unknown_keys();
  // The aircraft at step 0, counted before sdk::fleet_at_start() lists them one by one.
  long long at_start = 0;
  for (int n : plan.initial_idle) at_start += n;
  for (const auto& f : plan.flights)
    if (sdk::arc_end(run.inputs, f).crosses_day_end) at_start += f.count;
  for (const auto& c : plan.charges) {
    if (run.inputs.charge_steps(c.from_level, c.to_level) < 0) {
      p.child("charges").fail("to_level", "a charge session from level " +
                                              std::to_string(c.from_level) + " to " +
                                              std::to_string(c.to_level) + " never ends");
    }
    if (sdk::arc_end(run.inputs, c).crosses_day_end) at_start += c.count;
  }
  if (at_start != plan.fleet_size) {
    p.fail("fleet_size", "is " + std::to_string(plan.fleet_size) +
                             ", but the plan's state at step 0 holds " + std::to_string(at_start) +
                             " aircraft");
  }
  return run;
}

sdk::PlanningInputs read_planning_inputs_json(const std::filesystem::path& file) {
  const sdk::ParamNode doc = config::load_yaml_file(file);
  if (doc.type != sdk::ParamNode::Type::map) {
    throw sdk::ParamError(doc.mark, "", "expected planning inputs (a JSON object)",
                          "write them with `vertisim plan-inputs`");
  }
  const sdk::Params p(doc, "");
  sdk::PlanningInputs in = read_inputs(p);
  p.check_no_unknown_keys();
  return in;
}

std::vector<std::string> plan_mismatch(const sdk::PlanningInputs& plan,
                                       const sdk::PlanningInputs& scenario,
                                       const std::vector<std::string>& ids) {
  std::vector<std::string> why;
  auto differs = [&](const char* what, double a, double b) {
    if (std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b)))
      why.push_back(std::string(what) + ": plan " + std::to_string(a) + ", scenario " +
                    std::to_string(b));
  };
  differs("vertiports", plan.vertiports, scenario.vertiports);
  differs("steps", plan.steps, scenario.steps);
  differs("step_s", plan.step_s, scenario.step_s);
  differs("soc_levels", plan.soc_levels, scenario.soc_levels);
  differs("reserve_soc", plan.reserve_soc, scenario.reserve_soc);
  differs("level_soc", plan.level_soc, scenario.level_soc);
  if (!why.empty()) return why;
  auto limit = [](const std::vector<int>& v, int i) {
    const int n = static_cast<std::size_t>(i) < v.size() ? v[static_cast<std::size_t>(i)] : -1;
    return n < 0 ? std::string("no limit") : std::to_string(n);
  };
  for (int i = 0; i < plan.vertiports; ++i) {
    const std::string& id = ids[static_cast<std::size_t>(i)];
    if (limit(plan.chargers, i) != limit(scenario.chargers, i))
      why.push_back("chargers at " + id + ": plan " + limit(plan.chargers, i) + ", scenario " +
                    limit(scenario.chargers, i));
    if (limit(plan.parking_pads, i) != limit(scenario.parking_pads, i))
      why.push_back("parking pads at " + id + ": plan " + limit(plan.parking_pads, i) +
                    ", scenario " + limit(scenario.parking_pads, i));
  }
  if (!why.empty()) return why;
  for (int i = 0; i < plan.vertiports; ++i)
    for (int j = 0; j < plan.vertiports; ++j)
      for (int t = 0; t < plan.steps; ++t) {
        const std::size_t q = plan.index(i, j, t);
        if (plan.flight_demand[q] != scenario.flight_demand[q]) {
          why.push_back("flight demand " + ids[static_cast<std::size_t>(i)] + " -> " +
                        ids[static_cast<std::size_t>(j)] + " in step " + std::to_string(t) +
                        ": plan " + std::to_string(plan.flight_demand[q]) + ", scenario " +
                        std::to_string(scenario.flight_demand[q]));
          return why;
        }
      }
  return why;
}

}  // namespace vertisim::planning
