#include "study/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "config/overrides.hpp"
#include "config/yaml_tree.hpp"
#include "geo/great_circle.hpp"
#include "vertisim/sdk/units.hpp"
#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::study {
namespace {

namespace fs = std::filesystem;
using sdk::Dimension;
using sdk::ParamError;
using sdk::ParamNode;
using sdk::Params;

constexpr double kDay = 86400.0;
constexpr double kMile = 1609.344;

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// A UTC midnight: "2015-01-01" (a date-time at 00:00:00 is accepted too).
std::int64_t read_midnight(const Params& view, std::string_view key, std::string_view fallback) {
  const std::string text = view.string(key, fallback);
  std::string why;
  const auto t = sdk::parse_utc_time(text, &why);
  if (!t) view.fail(key, why);
  if (std::fmod(*t, kDay) != 0.0)
    view.fail(key, "expected a UTC midnight (a date such as 2015-01-01), found '" + text + "'");
  return static_cast<std::int64_t>(*t);
}

std::vector<double> read_distances(const Params& routes) {
  const ParamNode* node = routes.node().find("distances");
  std::vector<double> out;
  if (node == nullptr || node->type == ParamNode::Type::null) {
    for (int mi = 20; mi <= 150; mi += 10) out.push_back(mi * kMile);
  } else if (node->type == ParamNode::Type::sequence) {
    out = routes.quantities("distances", Dimension::length, "mi");
  } else if (node->type == ParamNode::Type::map) {
    const Params d = routes.child("distances");
    const double from = d.require_quantity("from", Dimension::length, "mi", {1.0, 1e7});
    const double to = d.require_quantity("to", Dimension::length, "mi", {1.0, 1e7});
    const double step = d.quantity("step", "10 mi", {1.0, 1e7});
    if (to < from) d.fail("to", "the last distance is shorter than the first");
    const int n = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
    if (n > 1000) d.fail("step", "more than 1000 distances");
    for (int i = 0; i < n; ++i) out.push_back(from + i * step);
  } else {
    routes.fail("distances", "expected a list of distances or {from, to, step}");
  }
  if (out.empty()) routes.fail("distances", "no distance given");
  for (double d : out)
    if (!(d > 0)) routes.fail("distances", "distances must be positive");
  std::sort(out.begin(), out.end());
  if (std::adjacent_find(out.begin(), out.end()) != out.end())
    routes.fail("distances", "a distance is listed twice");
  return out;
}

ParamNode scalar(std::string text) {
  return ParamNode::make_scalar(std::move(text));
}

}  // namespace

StudySpec load_study(const fs::path& file, const std::vector<std::string>& overrides) {
  ParamNode document = config::load_yaml_file(file);
  for (const auto& assignment : overrides) config::apply_override(document, assignment);
  if (document.type != ParamNode::Type::map)
    throw ParamError({file.string(), 1, 1}, "", "expected a study (a map of keys)");
  StudySpec s;
  s.source_file = fs::absolute(file).lexically_normal();
  s.given_file = file;
  const Params root(document, "");

  s.name = root.require_string("name");
  if (s.name.empty() || s.name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstu"
                                                 "vwxyz0123456789_.-") != std::string::npos)
    root.fail("name", "expected [A-Za-z0-9_.-]+, found '" + s.name + "'");
  s.description = root.string("description", "");

  // The base scenario, read as a tree: the study changes it before it is validated.
  const std::string scenario_text = root.require_string("scenario");
  s.scenario_file = (s.source_file.parent_path() / scenario_text).lexically_normal();
  if (!fs::exists(s.scenario_file))
    root.fail("scenario", "no scenario file '" + s.scenario_file.string() + "'");
  ParamNode base = config::load_yaml_file(s.scenario_file);
  if (base.type != ParamNode::Type::map)
    throw ParamError({s.scenario_file.string(), 1, 1}, "", "expected a scenario (a map of keys)");

  // routes and period are optional: every key has the paper's default.
  const ParamNode empty_map = ParamNode::make_map(root.mark());
  const auto optional_map = [&](std::string_view key) {
    auto child = root.optional_child(key);
    return child ? *child : Params(empty_map, std::string(key));
  };
  const Params routes = optional_map("routes");
  s.origin = routes.string("origin", "A");
  s.destination = routes.string("destination", "B");
  s.course_rad = routes.quantity("course", "13 deg");
  s.distances_m = read_distances(routes);

  const Params period = optional_map("period");
  s.period_start_unix_s = read_midnight(period, "start", "2015-01-01");
  s.period_end_unix_s = read_midnight(period, "end", "2020-01-01");
  if (s.period_end_unix_s <= s.period_start_unix_s)
    period.fail("end", "the period ends before it starts");

  if (const auto d = root.optional_child("departures")) {
    s.departure_step_s = d->quantity("step", "1 h", {60.0, kDay});
    const double per_day = kDay / s.departure_step_s;
    if (std::abs(per_day - std::round(per_day)) > 1e-9)
      d->fail("step", "the departure step must divide a day (e.g. 1 h, 30 min)");
    s.passengers = static_cast<int>(d->integer("passengers", 4, {0, 1000}));
  }
  if (const auto c = root.optional_child("clustering")) {
    const ParamNode* k = c->node().find("clusters");
    if (k != nullptr && k->type == ParamNode::Type::scalar && k->scalar == "auto") {
      c->allow({"clusters"});
      s.clustering.clusters = 0;
    } else {
      s.clustering.clusters = static_cast<int>(c->integer("clusters", 8, {1, 100}));
    }
    s.clustering.max_clusters = static_cast<int>(c->integer("max_clusters", 12, {1, 100}));
    s.clustering.threshold = c->fraction("threshold", 0.70);
    s.clustering.restarts = static_cast<int>(c->integer("restarts", 10, {1, 1000}));
    s.clustering.seed = static_cast<std::uint64_t>(c->integer("seed", 1, {0, 9.2e18}));
  }
  if (const auto p = root.optional_child("planning")) {
    s.planning.step_s = p->quantity("step", "5 min", {1.0, kDay});
    s.planning.soc_levels = static_cast<int>(p->integer("soc_levels", 32, {1, 1000}));
    s.planning.time_limit_s = p->quantity("time_limit", "300 s", {0.1, 1e7});
  }
  {
    const auto d = root.optional_child("demand");
    s.demand_day_unix_s = d ? read_midnight(*d, "day", "2019-01-01")
                            : static_cast<std::int64_t>(*sdk::parse_utc_time("2019-01-01"));
  }
  if (const auto v = root.optional_child("validation")) {
    s.validation.sample_days = static_cast<int>(v->integer("sample_days", 100, {0, 1e6}));
    s.validation.seed = static_cast<std::uint64_t>(v->integer("seed", 1, {0, 9.2e18}));
    s.validation.zero_spill_share = v->fraction("zero_spill_share", 0.95);
  }
  if (const auto f = root.optional_child("figures")) {
    s.focus_distance_m = f->quantity("focus_distance", "80 mi", {0.0, 1e7});
    s.draw_figures = f->boolean("draw", true);
  }
  s.jobs = static_cast<unsigned>(root.integer("jobs", 0, {0, 1024}));
  s.output_dir = fs::path("out") / s.name;
  if (const auto o = root.optional_child("outputs")) {
    s.output_dir = o->string("dir", s.output_dir.string());
    s.cache_dir = o->string("cache", "");
  }
  if (s.cache_dir.empty()) s.cache_dir = s.output_dir / "cache";

  // The wind block replaces the base scenario's; the study fixes start and horizon.
  const ParamNode* wind = document.find("wind");
  if (wind == nullptr) {
    root.fail("wind", "a study needs a wind block",
              "e.g. wind: {plugin: wind.synthetic} (the paper's statistics)");
  }
  root.allow({"wind"});
  ParamNode* plugins = base.find("plugins");
  if (plugins == nullptr || plugins->type != ParamNode::Type::map)
    throw ParamError({s.scenario_file.string(), 1, 1}, "plugins", "the scenario has no plugins");
  plugins->set("wind", *wind);
  // Plans are flown by a plan-driven policy: dispatch.optimized unless the study names one.
  if (const ParamNode* dispatch = document.find("dispatch")) {
    root.allow({"dispatch"});
    plugins->set("dispatch", *dispatch);
  } else {
    ParamNode optimized = ParamNode::make_map();
    optimized.set("plugin", scalar("dispatch.optimized"));
    plugins->set("dispatch", std::move(optimized));
  }
  base.set("start", scalar(sdk::format_utc_time(static_cast<double>(s.period_start_unix_s))));
  base.set("horizon", scalar("24 h"));
  root.check_no_unknown_keys();

  s.scenario_document = base;
  s.base = config::parse_scenario(base, s.scenario_file.string(), s.scenario_file.parent_path());
  s.base.source_file = s.scenario_file;
  s.origin_index = sdk::find_vertiport(s.base.network, s.origin);
  s.destination_index = sdk::find_vertiport(s.base.network, s.destination);
  if (s.origin_index < 0) routes.fail("origin", "no vertiport '" + s.origin + "' in the scenario");
  if (s.destination_index < 0)
    routes.fail("destination", "no vertiport '" + s.destination + "' in the scenario");
  if (s.origin_index == s.destination_index)
    routes.fail("destination", "origin and destination are the same vertiport");
  if (s.base.network.vertiports.size() != 2)
    throw ParamError(
        {s.scenario_file.string(), 1, 1}, "network.vertiports",
        "a study's base scenario has exactly two vertiports (the route family), found " +
            std::to_string(s.base.network.vertiports.size()));
  if (!s.base.dispatch.name.empty() && s.base.planning.plan_dir != fs::path())
    throw ParamError(s.base.planning.plan_mark, "planning.plan",
                     "a study plans every cell itself; remove planning.plan from the scenario");
  return s;
}

sdk::ParamNode cell_document(const StudySpec& study, double distance_m, std::int64_t start_unix_s) {
  ParamNode doc = study.scenario_document;
  const sdk::GeoPoint origin =
      study.base.network.vertiports[static_cast<std::size_t>(study.origin_index)].position;
  const sdk::GeoPoint to = geo::destination(origin, study.course_rad, distance_m);
  ParamNode& list = doc.find("network")
                        ->find("vertiports")
                        ->items.at(static_cast<std::size_t>(study.destination_index));
  std::erase_if(list.entries,
                [](const sdk::ParamEntry& e) { return e.key == "from" || e.key == "position"; });
  ParamNode position = ParamNode::make_map();
  position.set("lat", scalar(number_text(to.lat_deg)));
  position.set("lon", scalar(number_text(to.lon_deg)));
  list.set("position", std::move(position));
  doc.set("start", scalar(sdk::format_utc_time(static_cast<double>(start_unix_s))));
  doc.set("name",
          scalar(study.name + "-" + number_text(std::round(distance_m / kMile * 10) / 10) + "mi"));
  // The base scenario's description names its own distance, not this one.
  doc.set("description", scalar(cell_description(study, distance_m)));
  return doc;
}

std::string cell_description(const StudySpec& study, double distance_m, int cluster) {
  const auto& vs = study.base.network.vertiports;
  std::string text =
      study.name + ": " + vs[static_cast<std::size_t>(study.origin_index)].id + " and " +
      vs[static_cast<std::size_t>(study.destination_index)].id + " " +
      number_text(std::round(distance_m / kMile * 10) / 10) + " miles apart on the " +
      number_text(std::round(study.course_rad * 180.0 / M_PI * 100) / 100) + " deg course";
  if (cluster >= 0)
    text += ", the plan of wind cluster " + std::to_string(cluster) +
            " (tau and kappa from the cluster's centroid)";
  return text;
}

}  // namespace vertisim::study
