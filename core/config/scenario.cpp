#include "config/scenario.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <climits>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "config/overrides.hpp"
#include "config/yaml_tree.hpp"
#include "geo/great_circle.hpp"
#include "vertisim/sdk/utc_time.hpp"

namespace vertisim::config {
namespace {

namespace fs = std::filesystem;
using sdk::Dimension;
using sdk::GeoPoint;
using sdk::NetworkInfo;
using sdk::ParamError;
using sdk::ParamNode;
using sdk::Params;
using sdk::PluginKind;
using sdk::Range;
using sdk::SourceMark;
using sdk::VertiportInfo;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Range kCount{0.0, static_cast<double>(INT_MAX)};
constexpr Range kPositiveCount{1.0, static_cast<double>(INT_MAX)};

constexpr std::string_view kDefaultStart = "2019-01-01";
constexpr std::string_view kDefaultHorizon = "24 h";
// Upper bounds of the scenario's quantities: a horizon (and any duration in it) of at most 366
// days, a route of at most 20 000 km (half the Earth's circumference), a planning step of at
// most a day.
constexpr double kMaxDuration = 366.0 * 86400.0;
constexpr double kMaxDistance = 2.0e7;
constexpr double kMaxPlanningStep = 86400.0;
constexpr std::string_view kDefaultWind = "wind.calm";

std::string in_quotes(std::string_view s) {
  return "'" + std::string(s) + "'";
}

std::string describe(const ParamNode& node) {
  return node.type == ParamNode::Type::scalar ? in_quotes(node.scalar) : sdk::to_string(node.type);
}

std::string at_line(const SourceMark& m) {
  return m.line > 0 ? " (line " + std::to_string(m.line) + ")" : std::string();
}

// Non-empty, letters and digits plus the characters of `extra`.
bool is_word(std::string_view s, std::string_view extra) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || extra.find(c) != std::string_view::npos;
  });
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

// "did you mean 'A'? (<what>: A, B)"
std::string suggestion(const std::string& word, const std::vector<std::string>& candidates,
                       const std::string& what) {
  std::string hint;
  if (const auto guess = sdk::closest_match(word, candidates))
    hint = "did you mean '" + *guess + "'? ";
  if (candidates.empty()) return hint + "(there are no " + what + ")";
  return hint + "(" + what + ": " + join(candidates) + ")";
}

// Declares the keys a map accepts and rejects any other key right away, so that a typo is
// reported as such ("nmae": did you mean 'name'?) rather than as the missing key it hides.
void accept_keys(const Params& view, std::initializer_list<std::string_view> keys) {
  view.allow(keys);
  view.check_no_unknown_keys();
}

constexpr std::array kSlots = {PluginKind::wind,   PluginKind::aircraft, PluginKind::charger,
                               PluginKind::demand, PluginKind::dispatch, PluginKind::output,
                               PluginKind::planner};

// "an aircraft plugin"
std::string kind_phrase(PluginKind kind) {
  const std::string k = sdk::to_string(kind);
  const bool vowel = k.front() == 'a' || k.front() == 'o';
  return std::string(vowel ? "an " : "a ") + k + " plugin";
}

// "an aircraft plugin (aircraft.*)"
std::string plugin_description(PluginKind kind) {
  return kind_phrase(kind) + " (" + sdk::to_string(kind) + ".*)";
}

std::string slot_of(PluginKind kind) {
  return kind == PluginKind::output ? std::string("outputs.sinks")
                                    : "plugins." + std::string(sdk::to_string(kind));
}

// {plugin: <kind>.<model>, params: {...}} at `instance`.
PluginChoice read_plugin(const Params& slot, PluginKind kind, const std::string& instance) {
  accept_keys(slot, {"plugin", "params"});
  const std::string name = slot.require_string("plugin");
  const std::string kind_name = sdk::to_string(kind);
  const std::string expected =
      "expected " + plugin_description(kind) + ", found " + in_quotes(name);
  const std::size_t dot = name.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == name.size() || !is_word(name, "_.-")) {
    slot.fail("plugin", expected,
              "plugin names are '<kind>.<model>' (letters, digits, '_', '.', '-'), e.g. '" +
                  kind_name + ".<model>'");
  }
  const std::string prefix = name.substr(0, dot);
  if (prefix != kind_name) {
    std::string hint =
        "plugin names start with their kind (wind, aircraft, charger, demand, "
        "dispatch, output, planner)";
    for (PluginKind other : kSlots) {
      if (prefix == sdk::to_string(other)) {
        hint =
            in_quotes(name) + " is " + kind_phrase(other) + "; it belongs under " + slot_of(other);
      }
    }
    slot.fail("plugin", expected, hint);
  }

  PluginChoice choice;
  choice.kind = kind;
  choice.name = name;
  choice.instance = instance;
  choice.params_path = instance + ".params";
  choice.mark = slot.node().find("plugin")->mark;
  // The plugin checks its own parameters: copy the subtree without opening a view on it, so
  // that the scenario's unknown-key check does not descend into it.
  const ParamNode* params = slot.node().find("params");
  if (params == nullptr || params->type == ParamNode::Type::null) {
    choice.params = ParamNode::make_map(params != nullptr ? params->mark : slot.mark());
  } else if (params->type != ParamNode::Type::map) {
    throw ParamError(params->mark, choice.params_path,
                     "expected a map of plugin parameters, found " + describe(*params));
  } else {
    choice.params = *params;
  }
  return choice;
}

PluginChoice default_plugin(PluginKind kind, std::string_view name, const std::string& file_label) {
  PluginChoice choice;
  choice.kind = kind;
  choice.name = std::string(name);
  choice.instance = "plugins." + std::string(sdk::to_string(kind));
  choice.params_path = choice.instance + ".params";
  choice.mark = SourceMark{file_label, 0, 0};
  choice.params = ParamNode::make_map(choice.mark);
  return choice;
}

GeoPoint read_position(const Params& vp) {
  const Params position = vp.child("position");
  accept_keys(position, {"lat", "lon"});
  GeoPoint p;
  p.lat_deg = position.require_number("lat", {-90.0, 90.0});
  p.lon_deg = position.require_number("lon", {-180.0, 180.0});
  return p;
}

// `from: {vertiport, course, distance}`: relative to an earlier vertiport.
GeoPoint read_relative_position(const Params& vp, const std::vector<Params>& all,
                                const NetworkInfo& earlier, std::size_t self) {
  const Params from = vp.child("from");
  accept_keys(from, {"vertiport", "course", "distance"});
  const std::string ref = from.require_string("vertiport");
  std::optional<std::size_t> index;
  std::vector<std::string> earlier_ids;
  for (std::size_t j = 0; j < earlier.vertiports.size(); ++j) {
    earlier_ids.push_back(earlier.vertiports[j].id);
    if (earlier.vertiports[j].id == ref) index = j;
  }
  if (!index) {
    const ParamNode* own_id = all[self].node().find("id");
    if (own_id != nullptr && own_id->type == ParamNode::Type::scalar && own_id->scalar == ref) {
      from.fail("vertiport", "a vertiport cannot be placed relative to itself",
                suggestion(ref, earlier_ids, "earlier vertiports"));
    }
    for (std::size_t k = self + 1; k < all.size(); ++k) {
      const ParamNode* id = all[k].node().find("id");
      if (id != nullptr && id->type == ParamNode::Type::scalar && id->scalar == ref) {
        from.fail("vertiport",
                  "vertiport " + in_quotes(ref) + " is defined later, at " + all[k].path() +
                      at_line(id->mark),
                  "'from' must name an earlier vertiport of the list; move " + in_quotes(ref) +
                      " up or swap the two");
      }
    }
    from.fail("vertiport", "unknown vertiport " + in_quotes(ref),
              suggestion(ref, earlier_ids, "earlier vertiports"));
  }
  const double course = from.require_quantity("course", Dimension::angle, "deg");
  const double distance =
      from.require_quantity("distance", Dimension::length, "m", {1.0, kMaxDistance});
  return geo::destination(earlier.vertiports[*index].position, course, distance);
}

void read_network(const Params& net, NetworkInfo& out, std::vector<VertiportOperations>& ops) {
  accept_keys(net, {"vertiports"});
  if (!net.has("vertiports")) {
    throw ParamError(net.mark(), net.path_of("vertiports"), "missing required key 'vertiports'",
                     "expected a list of at least 2 vertiports");
  }
  const std::vector<Params> list = net.list("vertiports");
  if (list.size() < 2) {
    net.fail("vertiports",
             "expected a list of at least 2 vertiports, found " + std::to_string(list.size()));
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Params& vp = list[i];
    accept_keys(vp, {"id", "name", "position", "from", "fato_pads", "parking_pads", "chargers",
                     "layout", "taxi_out", "taxi_in", "fato_separation"});
    VertiportInfo v;
    v.id = vp.require_string("id");
    if (!is_word(v.id, "_-")) {
      vp.fail("id", in_quotes(v.id) + " is not a valid vertiport id",
              "use letters, digits, '_' and '-'");
    }
    for (std::size_t j = 0; j < out.vertiports.size(); ++j) {
      if (out.vertiports[j].id == v.id) {
        vp.fail("id", "duplicate vertiport id " + in_quotes(v.id),
                "already used by " + list[j].path() + at_line(list[j].node().find("id")->mark));
      }
    }
    v.name = vp.string("name", v.id);
    const bool has_position = vp.has("position");
    const bool has_from = vp.has("from");
    if (has_position && has_from) {
      vp.fail("from", "give either 'position' or 'from', not both");
    }
    if (!has_position && !has_from) {
      throw ParamError(vp.mark(), vp.path(), "missing required key 'position' (or 'from')",
                       "expected position: {lat: <deg>, lon: <deg>} or from: {vertiport: <earlier "
                       "id>, course: <angle>, distance: <length>}");
    }
    v.position = has_position ? read_position(vp) : read_relative_position(vp, list, out, i);
    v.fato_pads = static_cast<int>(vp.integer("fato_pads", 1, kPositiveCount));
    v.parking_pads = static_cast<int>(vp.integer("parking_pads", 8, kCount));
    v.chargers = static_cast<int>(vp.integer("chargers", v.parking_pads, kCount));
    if (v.chargers > v.parking_pads) {
      vp.fail("chargers",
              std::to_string(v.chargers) + " chargers but only " + std::to_string(v.parking_pads) +
                  " parking pads",
              "each charger serves one parking pad: chargers must be at most parking_pads");
    }
    VertiportOperations o;
    o.layout = vp.string("layout", "");
    if (const ParamNode* l = vp.node().find("layout")) o.layout_mark = l->mark;
    o.fato_pads_given = vp.has("fato_pads");
    if (vp.has("taxi_out")) o.taxi_out_s = vp.quantity("taxi_out", "30 s", {0.0, kMaxDuration});
    if (vp.has("taxi_in")) o.taxi_in_s = vp.quantity("taxi_in", "30 s", {0.0, kMaxDuration});
    if (vp.has("fato_separation"))
      o.fato_separation_s = vp.quantity("fato_separation", "30 s", {0.0, kMaxDuration});
    ops.push_back(std::move(o));
    out.vertiports.push_back(std::move(v));
  }
}

void read_fleet(const Params& fleet, const NetworkInfo& network, FleetSpec& out) {
  accept_keys(fleet, {"size", "initial_soc", "placement"});
  out.size = static_cast<int>(fleet.require_integer("size", kPositiveCount));
  out.initial_soc = fleet.fraction("initial_soc", 1.0);
  const std::size_t n = network.vertiports.size();
  out.placement.assign(n, 0);
  const auto placement = fleet.optional_child("placement");
  if (!placement) {
    // Even spread in list order; the remainder one each to the first vertiports.
    for (std::size_t i = 0; i < n; ++i) {
      out.placement[i] = out.size / static_cast<int>(n) + (i < out.size % n ? 1 : 0);
    }
    return;
  }
  std::int64_t sum = 0;
  for (const auto& e : placement->node().entries) {
    const int index = sdk::require_vertiport(
        network, e.key, e.key_mark.line > 0 ? e.key_mark : e.value.mark, placement->path_of(e.key));
    const auto count = placement->integer(e.key, 0, kCount);
    out.placement[static_cast<std::size_t>(index)] = static_cast<int>(count);
    sum += count;
  }
  if (sum != out.size) {
    placement->fail("",
                    "placement puts " + std::to_string(sum) + " aircraft but " +
                        fleet.path_of("size") + " is " + std::to_string(out.size),
                    "the counts must add up to the fleet size");
  }
}

void read_plugins(const Params& plugins, const fs::path& base_dir, const std::string& file_label,
                  Scenario& s) {
  accept_keys(plugins, {"path", "wind", "aircraft", "charger", "demand", "dispatch", "planner"});
  const std::vector<std::string> folders = plugins.strings("path");
  for (std::size_t i = 0; i < folders.size(); ++i) {
    if (folders[i].empty()) {
      throw ParamError(plugins.node().find("path")->items[i].mark,
                       plugins.path_of("path") + "." + std::to_string(i), "empty plugin folder");
    }
    fs::path folder(folders[i]);
    if (folder.is_relative()) folder = base_dir / folder;
    s.plugin_paths.push_back(folder.lexically_normal());
  }

  s.wind = plugins.has("wind")
               ? read_plugin(plugins.child("wind"), PluginKind::wind, "plugins.wind")
               : default_plugin(PluginKind::wind, kDefaultWind, file_label);
  const std::pair<PluginKind, PluginChoice*> required[] = {{PluginKind::aircraft, &s.aircraft},
                                                           {PluginKind::charger, &s.charger},
                                                           {PluginKind::demand, &s.demand},
                                                           {PluginKind::dispatch, &s.dispatch}};
  for (const auto& [kind, target] : required) {
    const std::string key = sdk::to_string(kind);
    if (!plugins.has(key)) {
      throw ParamError(plugins.mark(), plugins.path_of(key),
                       "missing required key " + in_quotes(key),
                       "expected {plugin: " + key + ".<model>, params: {...}}");
    }
    *target = read_plugin(plugins.child(key), kind, plugins.path_of(key));
  }
  if (plugins.has("planner")) {
    s.planner =
        read_plugin(plugins.child("planner"), PluginKind::planner, plugins.path_of("planner"));
  }
}

void read_operations(const Params& root, Scenario& s) {
  const auto ops = root.optional_child("operations");
  if (!ops) return;
  accept_keys(*ops, {"boarding", "deboarding", "drain", "taxi_out", "taxi_in", "fato_separation",
                     "arrivals_first", "ground_delay", "max_ground_delay", "min_energy_margin",
                     "diversion_margin"});
  s.operations.boarding_s = ops->quantity("boarding", "120 s", {0.0, kMaxDuration});
  s.operations.deboarding_s = ops->quantity("deboarding", "120 s", {0.0, kMaxDuration});
  s.operations.drain_s = ops->quantity("drain", "3600 s", {0.0, kMaxDuration});
  s.operations.taxi_out_s = ops->quantity("taxi_out", "30 s", {0.0, kMaxDuration});
  s.operations.taxi_in_s = ops->quantity("taxi_in", "30 s", {0.0, kMaxDuration});
  s.operations.fato_separation_s = ops->quantity("fato_separation", "30 s", {0.0, kMaxDuration});
  s.operations.arrivals_first = ops->boolean("arrivals_first", true);
  s.operations.ground_delay = ops->boolean("ground_delay", true);
  s.operations.max_ground_delay_s =
      ops->quantity("max_ground_delay", "30 min", {0.0, kMaxDuration});
  s.operations.min_energy_margin = ops->number("min_energy_margin", 0.05, {0.0, 1.0});
  s.operations.diversion_margin = ops->number("diversion_margin", 0.0, {-1.0, 1.0});
  if (s.operations.diversion_margin > s.operations.min_energy_margin) {
    ops->fail("diversion_margin",
              "the diversion margin (" + std::to_string(s.operations.diversion_margin) +
                  ") lies above the minimum-energy margin (" +
                  std::to_string(s.operations.min_energy_margin) + ")",
              "an aircraft declares minimum energy before it diverts: lower diversion_margin");
  }
}

void read_airspace(const Params& root, Scenario& s) {
  const auto airspace = root.optional_child("airspace");
  if (!airspace) return;
  accept_keys(*airspace, {"separation", "waypoint_capacity"});
  s.airspace.separation = airspace->boolean("separation", true);
  s.airspace.waypoint_capacity =
      static_cast<int>(airspace->integer("waypoint_capacity", 1, {1.0, 1e6}));
}

void read_planning(const Params& root, const fs::path& base_dir, Scenario& s) {
  const auto planning = root.optional_child("planning");
  if (!planning) return;
  accept_keys(*planning, {"step", "soc_levels", "max_wait", "limit_parking", "plan", "replay"});
  s.planning.step_s = planning->quantity("step", "5 min", {1.0, kMaxPlanningStep});
  const double steps = s.horizon_s / s.planning.step_s;
  if (std::abs(steps - std::round(steps)) > 1e-9 || std::round(steps) < 1) {
    planning->fail("step",
                   "the horizon (" + std::to_string(s.horizon_s) +
                       " s) is not a whole number of steps of " +
                       std::to_string(s.planning.step_s) + " s",
                   "choose a step that divides the horizon, e.g. 5 min for 24 h");
  }
  s.planning.soc_levels = static_cast<int>(planning->integer("soc_levels", 32, {1.0, 1000.0}));
  s.planning.max_wait_s = planning->quantity("max_wait", "5 min", {0.0, kMaxDuration});
  s.planning.limit_parking = planning->boolean("limit_parking", true);
  s.planning.replay = planning->boolean("replay", false);
  if (const ParamNode* node = planning->node().find("replay")) s.planning.replay_mark = node->mark;
  const std::string plan = planning->string("plan", "");
  if (!plan.empty()) {
    const fs::path p(plan);
    s.planning.plan_dir = (p.is_absolute() ? p : base_dir / p).lexically_normal();
    if (const ParamNode* node = planning->node().find("plan")) s.planning.plan_mark = node->mark;
  }
}

void read_outputs(const Params& root, Scenario& s) {
  const std::string default_dir = "out/" + s.name;
  const auto outputs = root.optional_child("outputs");
  if (!outputs) {
    s.output_dir = default_dir;
    return;
  }
  accept_keys(*outputs, {"dir", "sinks"});
  const std::string dir = outputs->string("dir", default_dir);
  if (dir.empty()) outputs->fail("dir", "empty output folder");
  s.output_dir = dir;
  const std::vector<Params> sinks = outputs->list("sinks");
  for (const Params& sink : sinks) {
    s.outputs.push_back(read_plugin(sink, PluginKind::output, sink.path()));
  }
}

Scenario parse(ParamNode document, const std::string& file_label, const fs::path& base_dir) {
  Scenario s;
  s.document = std::move(document);
  const ParamNode& doc = s.document;
  if (doc.type == ParamNode::Type::null) {
    throw ParamError(doc.mark.file.empty() ? SourceMark{file_label, 0, 0} : doc.mark, "",
                     "the scenario is empty",
                     "expected a map with name, network, fleet and plugins");
  }
  if (doc.type != ParamNode::Type::map) {
    throw ParamError(
        doc.mark, "",
        "expected a scenario map (name, network, fleet, plugins, ...), found " + describe(doc));
  }
  const Params root(doc, "");
  accept_keys(root, {"name", "description", "seed", "start", "horizon", "network", "fleet",
                     "operations", "airspace", "planning", "flight_profile", "plugins", "outputs"});

  s.name = root.require_string("name");
  if (!is_word(s.name, "_.-") || s.name == "." || s.name == "..") {
    root.fail("name", in_quotes(s.name) + " is not a valid scenario name",
              "use letters, digits, '_', '.' and '-' (the name is part of output folder names)");
  }
  s.description = root.string("description", "");
  s.seed = static_cast<std::uint64_t>(root.integer("seed", 1, {0.0, kInf}));
  {
    const std::string start = root.string("start", kDefaultStart);
    std::string why;
    const auto t = sdk::parse_utc_time(start, &why);
    if (!t) root.fail("start", why);
    // Simulation time 0 is a whole unix second.
    if (*t != std::floor(*t))
      root.fail("start", "fractional seconds are not supported in " + in_quotes(start));
    s.start_unix_s = static_cast<std::int64_t>(*t);
  }
  s.horizon_s = root.quantity("horizon", kDefaultHorizon, {1e-3, kMaxDuration});

  read_network(root.child("network"), s.network, s.vertiport_operations);
  read_fleet(root.child("fleet"), s.network, s.fleet);
  read_plugins(root.child("plugins"), base_dir, file_label, s);
  read_operations(root, s);
  read_airspace(root, s);
  read_planning(root, base_dir, s);
  read_outputs(root, s);
  // The flight engine reads (and checks) this subtree itself, like a plugin's params.
  if (const ParamNode* profile = doc.find("flight_profile");
      profile && profile->type != ParamNode::Type::null) {
    if (profile->type != ParamNode::Type::map) {
      throw ParamError(profile->mark, "flight_profile",
                       "expected a map, found " + describe(*profile));
    }
    s.flight_profile = *profile;
  } else {
    s.flight_profile = ParamNode::make_map();
  }

  root.check_no_unknown_keys();
  return s;
}

}  // namespace

sdk::ScenarioInfo Scenario::info() const {
  sdk::ScenarioInfo i;
  i.name = name;
  i.source_file = given_file.string();
  i.seed = seed;
  i.start_unix_s = start_unix_s;
  i.horizon_s = horizon_s;
  return i;
}

std::string Scenario::as_yaml() const {
  return to_yaml(document);
}

Scenario load_scenario(const fs::path& file, const std::vector<std::string>& overrides) {
  std::vector<LabelledOverride> labelled;
  for (const auto& assignment : overrides) labelled.push_back({assignment});
  return load_scenario_labelled(file, labelled);
}

Scenario load_scenario_labelled(const fs::path& file,
                                const std::vector<LabelledOverride>& overrides) {
  ParamNode document = load_yaml_file(file);
  for (const auto& o : overrides) apply_override(document, o.assignment, o.label);
  const fs::path absolute = fs::absolute(file).lexically_normal();
  Scenario s = parse(std::move(document), file.string(), absolute.parent_path());
  s.source_file = absolute;
  s.given_file = file;
  return s;
}

Scenario parse_scenario(sdk::ParamNode document, const std::string& file_label,
                        const std::filesystem::path& base_folder) {
  return parse(std::move(document), file_label,
               base_folder.empty() ? fs::current_path() : base_folder);
}

}  // namespace vertisim::config
