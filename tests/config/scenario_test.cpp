#include "config/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "config/yaml_tree.hpp"
#include "geo/great_circle.hpp"
#include "test_util.hpp"

namespace vertisim::config {
namespace {

namespace fs = std::filesystem;
using sdk::ParamNode;
using sdk::PluginKind;
using testing::error_of;
using testing::replace;

constexpr double kMile = 1609.344;
constexpr double kDeg = std::numbers::pi / 180.0;

// Line numbers matter: the error tests below assert them.
const std::string kValid =
    "name: monterey-80mi\n"                                                              // 1
    "description: \"Two vertiports, 80 miles apart\"\n"                                  // 2
    "seed: 42\n"                                                                         // 3
    "start: 2019-07-01T06:30:00Z\n"                                                      // 4
    "horizon: 24 h\n"                                                                    // 5
    "network:\n"                                                                         // 6
    "  vertiports:\n"                                                                    // 7
    "    - id: A\n"                                                                      // 8
    "      name: Monterey\n"                                                             // 9
    "      position: {lat: 36.587, lon: -121.843}\n"                                     // 10
    "      fato_pads: 1\n"                                                               // 11
    "      parking_pads: 8\n"                                                            // 12
    "      chargers: 6\n"                                                                // 13
    "    - id: B\n"                                                                      // 14
    "      from: {vertiport: A, course: 13 deg, distance: 80 mi}\n"                      // 15
    "fleet:\n"                                                                           // 16
    "  size: 8\n"                                                                        // 17
    "  initial_soc: 100 %\n"                                                             // 18
    "  placement: {A: 5, B: 3}\n"                                                        // 19
    "plugins:\n"                                                                         // 20
    "  path: [../build/plugins, /opt/vertisim/plugins]\n"                                // 21
    "  wind: {plugin: wind.constant, params: {speed: 25.5 mph, extra: {any: thing}}}\n"  // 22
    "  aircraft: {plugin: aircraft.constant_power, params: {power: 200 kW}}\n"           // 23
    "  charger: {plugin: charger.constant_rate}\n"                                       // 24
    "  demand:\n"                                                                        // 25
    "    plugin: demand.poisson\n"                                                       // 26
    "    params:\n"                                                                      // 27
    "      add: 500\n"                                                                   // 28
    "  dispatch: {plugin: dispatch.first_available, params: {}}\n"                       // 29
    "outputs:\n"                                                                         // 30
    "  dir: out/monterey\n"                                                              // 31
    "  sinks:\n"                                                                         // 32
    "    - {plugin: output.csv, params: {folder: csv}}\n"                                // 33
    "    - plugin: output.summary\n";                                                    // 34

// Only what is required.
const std::string kMinimal =
    "name: mini\n"
    "network:\n"
    "  vertiports:\n"
    "    - {id: A, position: {lat: 0, lon: 0}}\n"
    "    - {id: B, position: {lat: 0, lon: 1}}\n"
    "    - {id: C, position: {lat: 1, lon: 0}}\n"
    "fleet: {size: 8}\n"
    "plugins:\n"
    "  aircraft: {plugin: aircraft.a}\n"
    "  charger: {plugin: charger.c}\n"
    "  demand: {plugin: demand.d}\n"
    "  dispatch: {plugin: dispatch.e}\n";

Scenario parse(const std::string& text) {
  return parse_scenario(parse_yaml(text, "s.yaml"), "s.yaml");
}

std::string error_in(const std::string& text) {
  return error_of([&] { parse(text); });
}

// ---------------------------------------------------------------- a valid scenario

TEST(Scenario, FullScenarioInSiUnits) {
  const Scenario s = parse(kValid);
  EXPECT_EQ(s.name, "monterey-80mi");
  EXPECT_EQ(s.description, "Two vertiports, 80 miles apart");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.start_unix_s, 1561962600);
  EXPECT_DOUBLE_EQ(s.horizon_s, 86400.0);

  ASSERT_EQ(s.network.vertiports.size(), 2u);
  const auto& a = s.network.vertiports[0];
  const auto& b = s.network.vertiports[1];
  EXPECT_EQ(a.id, "A");
  EXPECT_EQ(a.name, "Monterey");
  EXPECT_DOUBLE_EQ(a.position.lat_deg, 36.587);
  EXPECT_DOUBLE_EQ(a.position.lon_deg, -121.843);
  EXPECT_EQ(a.fato_pads, 1);
  EXPECT_EQ(a.parking_pads, 8);
  EXPECT_EQ(a.chargers, 6);
  EXPECT_EQ(b.id, "B");
  EXPECT_EQ(b.name, "B");  // defaults to the id
  EXPECT_EQ(b.fato_pads, 1);
  EXPECT_EQ(b.parking_pads, 8);
  EXPECT_EQ(b.chargers, 8);  // defaults to parking_pads
  // 80 mi = 128747.52 m on the 13° course from A.
  EXPECT_NEAR(geo::distance_m(a.position, b.position), 128747.52, 1e-3);
  EXPECT_NEAR(geo::initial_course_rad(a.position, b.position), 13.0 * kDeg, 1e-9);
  EXPECT_GT(b.position.lat_deg, a.position.lat_deg);

  EXPECT_EQ(s.fleet.size, 8);
  EXPECT_DOUBLE_EQ(s.fleet.initial_soc, 1.0);
  EXPECT_EQ(s.fleet.placement, (std::vector<int>{5, 3}));

  // parse_scenario resolves relative plugin folders against the working directory.
  ASSERT_EQ(s.plugin_paths.size(), 2u);
  EXPECT_EQ(s.plugin_paths[0], (fs::current_path() / "../build/plugins").lexically_normal());
  EXPECT_EQ(s.plugin_paths[1], fs::path("/opt/vertisim/plugins"));

  EXPECT_EQ(s.wind.kind, PluginKind::wind);
  EXPECT_EQ(s.wind.name, "wind.constant");
  EXPECT_EQ(s.wind.instance, "plugins.wind");
  EXPECT_EQ(s.wind.params_path, "plugins.wind.params");
  EXPECT_EQ(s.wind.mark.line, 22);
  EXPECT_EQ(s.wind.mark.column, 18);
  EXPECT_EQ(s.wind.mark.file, "s.yaml");
  // The plugin's params are copied as written, unchecked.
  ASSERT_EQ(s.wind.params.type, ParamNode::Type::map);
  EXPECT_EQ(s.wind.params.find("speed")->scalar, "25.5 mph");
  EXPECT_EQ(s.wind.params.find("extra")->find("any")->scalar, "thing");
  EXPECT_EQ(s.aircraft.kind, PluginKind::aircraft);
  EXPECT_EQ(s.aircraft.name, "aircraft.constant_power");
  EXPECT_EQ(s.aircraft.params.find("power")->scalar, "200 kW");
  EXPECT_EQ(s.charger.name, "charger.constant_rate");
  EXPECT_EQ(s.charger.params.type, ParamNode::Type::map);  // absent: an empty map
  EXPECT_TRUE(s.charger.params.entries.empty());
  EXPECT_EQ(s.demand.name, "demand.poisson");
  EXPECT_EQ(s.demand.mark.line, 26);
  EXPECT_EQ(s.demand.params.find("add")->scalar, "500");
  EXPECT_EQ(s.dispatch.name, "dispatch.first_available");
  EXPECT_EQ(s.dispatch.instance, "plugins.dispatch");
  EXPECT_EQ(s.dispatch.params.type, ParamNode::Type::map);

  ASSERT_EQ(s.outputs.size(), 2u);
  EXPECT_EQ(s.outputs[0].kind, PluginKind::output);
  EXPECT_EQ(s.outputs[0].name, "output.csv");
  EXPECT_EQ(s.outputs[0].instance, "outputs.sinks.0");
  EXPECT_EQ(s.outputs[0].params_path, "outputs.sinks.0.params");
  EXPECT_EQ(s.outputs[0].params.find("folder")->scalar, "csv");
  EXPECT_EQ(s.outputs[1].name, "output.summary");
  EXPECT_EQ(s.outputs[1].instance, "outputs.sinks.1");
  EXPECT_EQ(s.output_dir, fs::path("out/monterey"));
  EXPECT_EQ(s.source_file, fs::path());

  const sdk::ScenarioInfo info = s.info();
  EXPECT_EQ(info.name, "monterey-80mi");
  EXPECT_EQ(info.source_file, "");
  EXPECT_EQ(info.seed, 42u);
  EXPECT_EQ(info.start_unix_s, 1561962600);
  EXPECT_DOUBLE_EQ(info.horizon_s, 86400.0);
}

TEST(Scenario, AsYamlRoundTrips) {
  const Scenario s = parse(kValid);
  const std::string text = s.as_yaml();
  const Scenario again = parse(text);
  EXPECT_TRUE(testing::same_tree(s.document, again.document)) << text;
  EXPECT_EQ(again.name, s.name);
  EXPECT_EQ(again.start_unix_s, s.start_unix_s);
  EXPECT_DOUBLE_EQ(again.network.vertiports[1].position.lat_deg,
                   s.network.vertiports[1].position.lat_deg);
  EXPECT_EQ(again.fleet.placement, s.fleet.placement);
  EXPECT_EQ(again.wind.params.find("speed")->scalar, "25.5 mph");
}

TEST(Scenario, Defaults) {
  const Scenario s = parse(kMinimal);
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.start_unix_s, 1546300800);  // 2019-01-01
  EXPECT_DOUBLE_EQ(s.horizon_s, 86400.0);
  EXPECT_DOUBLE_EQ(s.fleet.initial_soc, 1.0);
  // Even spread, the remainder to the first vertiports.
  EXPECT_EQ(s.fleet.placement, (std::vector<int>{3, 3, 2}));
  EXPECT_TRUE(s.plugin_paths.empty());
  EXPECT_EQ(s.wind.name, "wind.calm");
  EXPECT_EQ(s.wind.kind, PluginKind::wind);
  EXPECT_EQ(s.wind.instance, "plugins.wind");
  EXPECT_EQ(s.wind.params_path, "plugins.wind.params");
  EXPECT_EQ(s.wind.params.type, ParamNode::Type::map);
  EXPECT_EQ(s.wind.mark.line, 0);
  EXPECT_TRUE(s.outputs.empty());
  EXPECT_EQ(s.output_dir, fs::path("out/mini"));
  for (const auto& v : s.network.vertiports) {
    EXPECT_EQ(v.fato_pads, 1);
    EXPECT_EQ(v.parking_pads, 8);
    EXPECT_EQ(v.chargers, 8);
  }
}

TEST(Scenario, PlanningSection) {
  const Scenario d = parse(kMinimal);
  EXPECT_DOUBLE_EQ(d.planning.step_s, 300.0);
  EXPECT_EQ(d.planning.soc_levels, 32);
  EXPECT_DOUBLE_EQ(d.planning.max_wait_s, 300.0);
  EXPECT_TRUE(d.planning.limit_parking);
  EXPECT_TRUE(d.planning.plan_dir.empty());
  const Scenario s = parse(kMinimal +
                           "planning: {step: 10 min, soc_levels: 8, max_wait: 2 min, "
                           "limit_parking: false}\n");
  EXPECT_DOUBLE_EQ(s.planning.step_s, 600.0);
  EXPECT_EQ(s.planning.soc_levels, 8);
  EXPECT_DOUBLE_EQ(s.planning.max_wait_s, 120.0);
  EXPECT_FALSE(s.planning.limit_parking);
}

// The safety rules of the day (network/arrival_safety.cpp) and the replay switch: defaults, the
// values given, a margin outside its range and a diversion margin above the minimum-energy one
// refused where they are written.
TEST(Scenario, OperationsSafetyRulesAndReplay) {
  const Scenario d = parse(kMinimal);
  EXPECT_TRUE(d.operations.ground_delay);
  EXPECT_TRUE(std::isinf(d.operations.max_ground_delay_s));
  EXPECT_DOUBLE_EQ(d.operations.min_energy_margin, 0.05);
  EXPECT_DOUBLE_EQ(d.operations.diversion_margin, 0.0);
  EXPECT_FALSE(d.planning.replay);
  const Scenario s = parse(kMinimal +
                           "operations: {ground_delay: false, max_ground_delay: 20 min, "
                           "min_energy_margin: 0.1, diversion_margin: 0.02}\n"
                           "planning: {replay: true}\n");
  EXPECT_FALSE(s.operations.ground_delay);
  EXPECT_DOUBLE_EQ(s.operations.max_ground_delay_s, 1200.0);
  EXPECT_DOUBLE_EQ(s.operations.min_energy_margin, 0.1);
  EXPECT_DOUBLE_EQ(s.operations.diversion_margin, 0.02);
  EXPECT_TRUE(s.planning.replay);
  const std::string bad = error_in(kMinimal + "operations: {diversion_margin: 2}\n");
  EXPECT_NE(bad.find("operations.diversion_margin: value 2 is out of range"), std::string::npos)
      << bad;
  const std::string above =
      error_in(kMinimal + "operations: {min_energy_margin: 0.05, diversion_margin: 0.1}\n");
  EXPECT_NE(above.find("operations.diversion_margin: the diversion margin"), std::string::npos)
      << above;
}

TEST(Scenario, ValueForms) {
  std::string text = replace(kMinimal, "fleet: {size: 8}", "fleet: {size: 7, initial_soc: 0.8}");
  text += "horizon: 2\nseed: 0\nstart: 2019-07-01 06:30\noutputs: {sinks: []}\n";
  const Scenario s = parse(text);
  EXPECT_DOUBLE_EQ(s.horizon_s, 7200.0);  // plain number: hours
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.start_unix_s, 1561962600);
  EXPECT_DOUBLE_EQ(s.fleet.initial_soc, 0.8);
  EXPECT_EQ(s.fleet.placement, (std::vector<int>{3, 2, 2}));
  EXPECT_EQ(s.output_dir, fs::path("out/mini"));
  EXPECT_DOUBLE_EQ(parse(replace(kValid, "horizon: 24 h", "horizon: 90 min")).horizon_s, 5400.0);
  EXPECT_DOUBLE_EQ(
      parse(replace(kValid, "initial_soc: 100 %", "initial_soc: 80%")).fleet.initial_soc, 0.8);
  // Plain numbers: course in degrees, distance in metres.
  const Scenario plain =
      parse(replace(kValid, "course: 13 deg, distance: 80 mi", "course: 13, distance: 128747.52"));
  EXPECT_NEAR(
      geo::distance_m(plain.network.vertiports[0].position, plain.network.vertiports[1].position),
      80 * kMile, 1e-3);
  // A placement may leave vertiports out (0 there).
  const Scenario one_side = parse(replace(kValid, "placement: {A: 5, B: 3}", "placement: {B: 8}"));
  EXPECT_EQ(one_side.fleet.placement, (std::vector<int>{0, 8}));
}

TEST(Scenario, FromMayChainThroughEarlierVertiports) {
  const std::string text =
      replace(kValid, "      from: {vertiport: A, course: 13 deg, distance: 80 mi}\n",
              "      from: {vertiport: A, course: 90 deg, distance: 10 km}\n"
              "    - id: C\n"
              "      from: {vertiport: B, course: 180 deg, distance: 10 km}\n");
  const Scenario s = parse(replace(text, "placement: {A: 5, B: 3}", "placement: {A: 5, C: 3}"));
  ASSERT_EQ(s.network.vertiports.size(), 3u);
  const auto& a = s.network.vertiports[0].position;
  const auto& b = s.network.vertiports[1].position;
  const auto& c = s.network.vertiports[2].position;
  EXPECT_NEAR(geo::distance_m(a, b), 10000.0, 1e-6);
  EXPECT_NEAR(geo::distance_m(b, c), 10000.0, 1e-6);
  EXPECT_LT(c.lat_deg, b.lat_deg);
  EXPECT_EQ(s.fleet.placement, (std::vector<int>{5, 0, 3}));
}

// ---------------------------------------------------------------- errors, one per class

TEST(ScenarioErrors, MalformedYaml) {
  EXPECT_EQ(error_of([] { parse_yaml(replace(kValid, "size: 8", "size: [8"), "s.yaml"); }),
            "s.yaml:18:14: fleet.size: invalid YAML: end of sequence flow not found");
}

TEST(ScenarioErrors, WrongType) {
  EXPECT_EQ(error_in(replace(kValid,
                             "fleet:\n  size: 8\n  initial_soc: 100 %\n  placement: {A: "
                             "5, B: 3}\n",
                             "fleet: eight\n")),
            "s.yaml:16:8: fleet: expected a map of parameters, found 'eight'");
  EXPECT_EQ(
      error_in(replace(kValid, "position: {lat: 36.587, lon: -121.843}", "position: 36.587N")),
      "s.yaml:10:17: network.vertiports.0.position: expected a map of parameters, found "
      "'36.587N'");
  EXPECT_EQ(error_in(replace(kValid, "  vertiports:\n", "  vertiports: {A: 1}\n  x:\n")),
            "s.yaml:8:3: network.x: unknown key 'x'; (known keys: vertiports)");
  EXPECT_EQ(error_in(replace(kValid, "size: 8", "size: eight")),
            "s.yaml:17:9: fleet.size: expected an integer, found 'eight'");
  EXPECT_EQ(error_in(replace(kValid, "name: monterey-80mi", "name: {first: x}")),
            "s.yaml:1:7: name: expected a string, found a map");
  EXPECT_EQ(error_in(replace(kValid, "plugins:\n  path: [../build/plugins, /opt/vertisim/plugins]",
                             "plugins:\n  path: ../build/plugins")),
            "s.yaml:21:9: plugins.path: expected a list of strings, found '../build/plugins'");
  EXPECT_EQ(error_in(replace(kValid, "params: {power: 200 kW}", "params: [200 kW]")),
            "s.yaml:23:55: plugins.aircraft.params: expected a map of plugin parameters, found a "
            "list");
  EXPECT_EQ(error_in(replace(kValid, "  charger: {plugin: charger.constant_rate}",
                             "  charger: charger.constant_rate")),
            "s.yaml:24:12: plugins.charger: expected a map of parameters, found "
            "'charger.constant_rate'");
}

TEST(ScenarioErrors, UnknownTopLevelKey) {
  EXPECT_EQ(error_in(replace(kValid, "name: monterey-80mi", "nmae: monterey-80mi")),
            "s.yaml:1:1: nmae: unknown key 'nmae'; did you mean 'name'? (known keys: airspace, "
            "description, fleet, flight_profile, horizon, name, network, operations, outputs, "
            "planning, plugins, seed, start)");
  EXPECT_EQ(error_in(kValid + "sead: 3\n"),
            "s.yaml:35:1: sead: unknown key 'sead'; did you mean 'seed'? (known keys: "
            "airspace, description, fleet, flight_profile, horizon, name, network, operations, "
            "outputs, planning, plugins, seed, start)");
}

TEST(Scenario, VertiportGroundTimesAndLayoutAreKeptPerVertiport) {
  const Scenario s = parse(replace(kValid, "fato_pads: 1",
                                   "fato_pads: 1\n      layout: two_fato\n      taxi_in: 1 min"));
  ASSERT_EQ(s.vertiport_operations.size(), 2u);
  EXPECT_EQ(s.vertiport_operations[0].layout, "two_fato");
  EXPECT_TRUE(s.vertiport_operations[0].fato_pads_given);
  ASSERT_TRUE(s.vertiport_operations[0].taxi_in_s.has_value());
  EXPECT_DOUBLE_EQ(*s.vertiport_operations[0].taxi_in_s, 60.0);
  EXPECT_FALSE(s.vertiport_operations[0].taxi_out_s.has_value());
  EXPECT_TRUE(s.vertiport_operations[1].layout.empty());
}

TEST(ScenarioErrors, UnknownNestedKey) {
  EXPECT_EQ(
      error_in(replace(kValid, "fato_pads: 1", "fato_pad: 1")),
      "s.yaml:11:7: network.vertiports.0.fato_pad: unknown key 'fato_pad'; did you mean "
      "'fato_pads'? (known keys: chargers, fato_pads, fato_separation, from, id, layout, name, "
      "parking_pads, position, taxi_in, taxi_out)");
  EXPECT_EQ(error_in(replace(kValid, "course: 13 deg", "cours: 13 deg")),
            "s.yaml:15:28: network.vertiports.1.from.cours: unknown key 'cours'; did you mean "
            "'course'? (known keys: course, distance, vertiport)");
  EXPECT_EQ(error_in(replace(kValid, "initial_soc: 100 %", "inital_soc: 100 %")),
            "s.yaml:18:3: fleet.inital_soc: unknown key 'inital_soc'; did you mean "
            "'initial_soc'? (known keys: initial_soc, placement, size)");
  EXPECT_EQ(error_in(replace(kValid, "{plugin: wind.constant, params:",
                             "{plugin: wind.constant, "
                             "param:")),
            "s.yaml:22:33: plugins.wind.param: unknown key 'param'; did you mean 'params'? "
            "(known keys: params, plugin)");
  EXPECT_EQ(error_in(replace(kValid, "  dir: out/monterey", "  folder: out/monterey")),
            "s.yaml:31:3: outputs.folder: unknown key 'folder'; (known keys: dir, sinks)");
  EXPECT_EQ(error_in(replace(kValid, "  wind: {", "  wnd: {")),
            "s.yaml:22:3: plugins.wnd: unknown key 'wnd'; did you mean 'wind'? (known keys: "
            "aircraft, charger, demand, dispatch, path, planner, wind)");
  EXPECT_EQ(error_in(replace(kValid, "{lat: 36.587, lon", "{lat: 36.587, long")),
            "s.yaml:10:31: network.vertiports.0.position.long: unknown key 'long'; did you mean "
            "'lon'? (known keys: lat, lon)");
}

TEST(ScenarioErrors, PluginParamsAreNotChecked) {
  // Unknown keys inside params are the plugin's business.
  EXPECT_NO_THROW(parse(replace(kValid, "params: {power: 200 kW}",
                                "params: {powr: 200 kW, nested: {x: [1, {y: 2}]}}")));
  EXPECT_NO_THROW(parse(replace(kValid, "params: {folder: csv}", "params: {fldr: csv}")));
}

TEST(ScenarioErrors, BadUnit) {
  EXPECT_EQ(error_in(replace(kValid, "distance: 80 mi", "distance: 80 furlongs")),
            "s.yaml:15:54: network.vertiports.1.from.distance: expected a length such as '1 m', "
            "found '80 furlongs'; unknown unit 'furlongs' for a length (known: m, km, ft, mi, nmi, "
            "NM)");
  EXPECT_EQ(error_in(replace(kValid, "horizon: 24 h", "horizon: 24 hours")),
            "s.yaml:5:10: horizon: expected a time such as '1 h', found '24 hours'; unknown unit "
            "'hours' for a time (known: ms, s, min, h, d, day, days)");
}

TEST(ScenarioErrors, WrongDimension) {
  EXPECT_EQ(error_in(replace(kValid, "distance: 80 mi", "distance: 80 mph")),
            "s.yaml:15:54: network.vertiports.1.from.distance: expected a length such as '1 m', "
            "found '80 mph'; 'mph' is a unit of speed, expected a length (m, km, ft, mi, nmi, NM)");
  EXPECT_EQ(error_in(replace(kValid, "course: 13 deg", "course: 13 mi")),
            "s.yaml:15:36: network.vertiports.1.from.course: expected an angle such as '1 deg', "
            "found '13 mi'; 'mi' is a unit of length, expected an angle (rad, deg, °)");
  EXPECT_EQ(error_in(replace(kValid, "initial_soc: 100 %", "initial_soc: 100 kWh")),
            "s.yaml:18:16: fleet.initial_soc: expected a fraction such as 0.2 or '20 %', found "
            "'100 kWh'; 'kWh' is a unit of energy, expected a fraction (%)");
}

TEST(ScenarioErrors, OutOfRange) {
  EXPECT_EQ(error_in(replace(kValid, "lat: 36.587", "lat: 95")),
            "s.yaml:10:23: network.vertiports.0.position.lat: value 95 is out of range; expected "
            "between -90 and 90");
  EXPECT_EQ(error_in(replace(kValid, "lon: -121.843", "lon: -181")),
            "s.yaml:10:36: network.vertiports.0.position.lon: value -181 is out of range; "
            "expected between -180 and 180");
  EXPECT_EQ(error_in(replace(kValid, "size: 8", "size: 0")),
            "s.yaml:17:9: fleet.size: value 0 is out of range; expected between 1 and 2147483647");
  EXPECT_EQ(error_in(replace(kValid, "horizon: 24 h", "horizon: 0 h")),
            "s.yaml:5:10: horizon: value 0 h is out of range; expected between 2.77778e-07 and "
            "8784 h (0.001 and 31622400 s)");
  // Issue 14: 1e300 s reached integer casts in the kernel and the demand models.
  EXPECT_EQ(error_in(replace(kValid, "horizon: 24 h", "horizon: 1e300 s")),
            "s.yaml:5:10: horizon: value 1e300 s is out of range; expected between 0.001 and "
            "31622400 s");
  EXPECT_EQ(error_in(replace(kValid, "fato_pads: 1", "fato_pads: 0")),
            "s.yaml:11:18: network.vertiports.0.fato_pads: value 0 is out of range; expected "
            "between 1 and 2147483647");
  EXPECT_EQ(error_in(replace(kValid, "initial_soc: 100 %", "initial_soc: 120 %")),
            "s.yaml:18:16: fleet.initial_soc: value 120 % is out of range; expected between 0 and "
            "100 % (0 and 1)");
  EXPECT_EQ(error_in(replace(kValid, "seed: 42", "seed: -1")),
            "s.yaml:3:7: seed: value -1 is out of range; expected at least 0");
  EXPECT_EQ(
      error_in(replace(kValid, "distance: 80 mi", "distance: 0 mi")),
      "s.yaml:15:54: network.vertiports.1.from.distance: value 0 mi is out of range; expected "
      "between 0.000621371 and 12427.4 mi (1 and 2e+07 m)");
  EXPECT_EQ(error_in(replace(kValid, "chargers: 6", "chargers: 9")),
            "s.yaml:13:17: network.vertiports.0.chargers: 9 chargers but only 8 parking pads; "
            "each charger serves one parking pad: chargers must be at most parking_pads");
}

TEST(ScenarioErrors, MissingRequiredKey) {
  EXPECT_EQ(error_in(replace(kValid, "  size: 8\n", "")),
            "s.yaml:17:3: fleet.size: missing required key 'size'; expected an integer");
  EXPECT_EQ(error_in(replace(kValid, "name: monterey-80mi\n", "")),
            "s.yaml:1:1: name: missing required key 'name'; expected a string");
  EXPECT_EQ(error_in(replace(kValid, "    - id: B\n", "    - name: B\n")),
            "s.yaml:14:7: network.vertiports.1.id: missing required key 'id'; expected a string");
  EXPECT_EQ(error_in(replace(kValid, "      position: {lat: 36.587, lon: -121.843}\n", "")),
            "s.yaml:8:7: network.vertiports.0: missing required key 'position' (or 'from'); "
            "expected position: {lat: <deg>, lon: <deg>} or from: {vertiport: <earlier id>, "
            "course: <angle>, distance: <length>}");
  EXPECT_EQ(error_in(replace(kValid, "{lat: 36.587, lon: -121.843}", "{lat: 36.587}")),
            "s.yaml:10:17: network.vertiports.0.position.lon: missing required key 'lon'; "
            "expected a number");
  EXPECT_EQ(error_in(replace(kValid, ", distance: 80 mi", "")),
            "s.yaml:15:13: network.vertiports.1.from.distance: missing required key 'distance'; "
            "expected a length");
  EXPECT_EQ(
      error_in(replace(kValid, "  dispatch: {plugin: dispatch.first_available, params: {}}\n", "")),
      "s.yaml:21:3: plugins.dispatch: missing required key 'dispatch'; expected {plugin: "
      "dispatch.<model>, params: {...}}");
  EXPECT_EQ(error_in(replace(kValid, "{plugin: charger.constant_rate}", "{params: {}}")),
            "s.yaml:24:12: plugins.charger.plugin: missing required key 'plugin'; expected a "
            "string");
  EXPECT_EQ(error_in(replace(kMinimal, "fleet: {size: 8}\n", "")),
            "s.yaml:1:1: fleet: missing required key 'fleet'; expected a map");
  EXPECT_EQ(error_in("name: x\nnetwork: {}\n"),
            "s.yaml:2:10: network.vertiports: missing required key 'vertiports'; expected a list "
            "of at least 2 vertiports");
}

TEST(ScenarioErrors, DocumentShape) {
  EXPECT_EQ(error_in(""),
            "s.yaml: the scenario is empty; expected a map with name, network, "
            "fleet and plugins");
  EXPECT_EQ(error_in("- a\n- b\n"),
            "s.yaml:1:1: expected a scenario map (name, network, fleet, plugins, ...), found a "
            "list");
  EXPECT_EQ(error_in(replace(kValid,
                             "    - id: B\n      from: {vertiport: A, course: 13 deg, "
                             "distance: 80 mi}\n",
                             "")),
            "s.yaml:8:5: network.vertiports: expected a list of at least 2 vertiports, found 1");
}

TEST(ScenarioErrors, InvalidNames) {
  EXPECT_EQ(error_in(replace(kValid, "name: monterey-80mi", "name: monterey 80mi")),
            "s.yaml:1:7: name: 'monterey 80mi' is not a valid scenario name; use letters, digits, "
            "'_', '.' and '-' (the name is part of output folder names)");
  EXPECT_EQ(error_in(replace(kValid, "name: monterey-80mi", "name: ../x")),
            "s.yaml:1:7: name: '../x' is not a valid scenario name; use letters, digits, '_', "
            "'.' and '-' (the name is part of output folder names)");
  EXPECT_EQ(error_in(replace(kValid, "    - id: B", "    - id: B.2")),
            "s.yaml:14:11: network.vertiports.1.id: 'B.2' is not a valid vertiport id; use "
            "letters, digits, '_' and '-'");
}

TEST(ScenarioErrors, DuplicateVertiportId) {
  EXPECT_EQ(error_in(replace(kValid, "    - id: B", "    - id: A")),
            "s.yaml:14:11: network.vertiports.1.id: duplicate vertiport id 'A'; already used by "
            "network.vertiports.0 (line 8)");
}

TEST(ScenarioErrors, PositionAndFromTogether) {
  EXPECT_EQ(error_in(replace(kValid, "    - id: B\n",
                             "    - id: B\n      position: {lat: 1, lon: "
                             "2}\n")),
            "s.yaml:16:13: network.vertiports.1.from: give either 'position' or 'from', not both");
}

TEST(ScenarioErrors, PlacementSumMismatch) {
  EXPECT_EQ(error_in(replace(kValid, "placement: {A: 5, B: 3}", "placement: {A: 5, B: 2}")),
            "s.yaml:19:14: fleet.placement: placement puts 7 aircraft but fleet.size is 8; the "
            "counts must add up to the fleet size");
  EXPECT_EQ(error_in(replace(kValid, "placement: {A: 5, B: 3}", "placement: {A: 5, B: -3}")),
            "s.yaml:19:24: fleet.placement.B: value -3 is out of range; expected between 0 and "
            "2147483647");
}

TEST(ScenarioErrors, PlacementUnknownId) {
  EXPECT_EQ(error_in(replace(kValid, "placement: {A: 5, B: 3}", "placement: {A: 5, b: 3}")),
            "s.yaml:19:21: fleet.placement.b: unknown vertiport 'b'; did you mean 'A'? "
            "(vertiports: A, B)");
  const std::string three =
      replace(kValid, "    - id: B\n",
              "    - id: SNS\n      position: {lat: 36.66, lon: -121.6}\n    - id: B\n");
  EXPECT_EQ(error_in(replace(three, "placement: {A: 5, B: 3}", "placement: {A: 5, SNZ: 3}")),
            "s.yaml:21:21: fleet.placement.SNZ: unknown vertiport 'SNZ'; did you mean 'SNS'? "
            "(vertiports: A, SNS, B)");
}

TEST(ScenarioErrors, PluginInTheWrongSlot) {
  EXPECT_EQ(error_in(replace(kValid, "plugin: wind.constant", "plugin: charger.x")),
            "s.yaml:22:18: plugins.wind.plugin: expected a wind plugin (wind.*), found "
            "'charger.x'; 'charger.x' is a charger plugin; it belongs under plugins.charger");
  EXPECT_EQ(error_in(replace(kValid, "plugin: aircraft.constant_power", "plugin: output.csv")),
            "s.yaml:23:22: plugins.aircraft.plugin: expected an aircraft plugin (aircraft.*), "
            "found 'output.csv'; 'output.csv' is an output plugin; it belongs under outputs.sinks");
  EXPECT_EQ(error_in(replace(kValid, "{plugin: output.csv,", "{plugin: dispatch.x,")),
            "s.yaml:33:16: outputs.sinks.0.plugin: expected an output plugin (output.*), found "
            "'dispatch.x'; 'dispatch.x' is a dispatch plugin; it belongs under plugins.dispatch");
  EXPECT_EQ(error_in(replace(kValid, "plugin: demand.poisson", "plugin: poisson")),
            "s.yaml:26:13: plugins.demand.plugin: expected a demand plugin (demand.*), found "
            "'poisson'; plugin names are '<kind>.<model>' (letters, digits, '_', '.', '-'), e.g. "
            "'demand.<model>'");
  EXPECT_EQ(error_in(replace(kValid, "plugin: demand.poisson", "plugin: demand.")),
            "s.yaml:26:13: plugins.demand.plugin: expected a demand plugin (demand.*), found "
            "'demand.'; plugin names are '<kind>.<model>' (letters, digits, '_', '.', '-'), e.g. "
            "'demand.<model>'");
  EXPECT_EQ(error_in(replace(kValid, "plugin: demand.poisson", "plugin: demnd.poisson")),
            "s.yaml:26:13: plugins.demand.plugin: expected a demand plugin (demand.*), found "
            "'demnd.poisson'; plugin names start with their kind (wind, aircraft, charger, "
            "demand, dispatch, output, planner)");
}

TEST(ScenarioErrors, FromUnknownOrLaterVertiport) {
  EXPECT_EQ(error_in(replace(kValid, "vertiport: A,", "vertiport: X,")),
            "s.yaml:15:25: network.vertiports.1.from.vertiport: unknown vertiport 'X'; did you "
            "mean 'A'? (earlier vertiports: A)");
  EXPECT_EQ(error_in(replace(kValid, "vertiport: A,", "vertiport: B,")),
            "s.yaml:15:25: network.vertiports.1.from.vertiport: a vertiport cannot be placed "
            "relative to itself; did you mean 'A'? (earlier vertiports: A)");
  // A's position given relative to B, which comes later.
  const std::string swapped =
      replace(replace(kValid, "      position: {lat: 36.587, lon: -121.843}\n",
                      "      from: {vertiport: B, course: 193 deg, distance: 80 mi}\n"),
              "      from: {vertiport: A, course: 13 deg, distance: 80 mi}\n",
              "      position: {lat: 36.587, lon: -121.843}\n");
  EXPECT_EQ(error_in(swapped),
            "s.yaml:10:25: network.vertiports.0.from.vertiport: vertiport 'B' is defined later, "
            "at network.vertiports.1 (line 14); 'from' must name an earlier vertiport of the "
            "list; move 'B' up or swap the two");
}

TEST(ScenarioErrors, BadStartDate) {
  EXPECT_EQ(error_in(replace(kValid, "start: 2019-07-01T06:30:00Z", "start: 2019-02-29")),
            "s.yaml:4:8: start: day 29 in '2019-02-29' does not exist in 2019-02");
  EXPECT_EQ(error_in(replace(kValid, "start: 2019-07-01T06:30:00Z", "start: July 1st")),
            "s.yaml:4:8: start: expected a UTC date or date-time such as 2019-07-01 or "
            "2019-07-01T06:30:00Z, found 'July 1st'");
}

TEST(ScenarioErrors, StartIsAWholeSecond) {
  EXPECT_EQ(
      error_in(replace(kValid, "start: 2019-07-01T06:30:00Z", "start: 2019-07-01T06:30:00.5Z")),
      "s.yaml:4:8: start: fractional seconds are not supported in '2019-07-01T06:30:00.5Z'");
  const Scenario zero_fraction =
      parse(replace(kValid, "start: 2019-07-01T06:30:00Z", "start: 2019-07-01T06:30:00.000Z"));
  EXPECT_EQ(zero_fraction.start_unix_s, 1561962600);
  const Scenario offset =
      parse(replace(kValid, "start: 2019-07-01T06:30:00Z", "start: 2019-07-01T08:30+02:00"));
  EXPECT_EQ(offset.start_unix_s, 1561962600);
}

// ---------------------------------------------------------------- files and overrides

TEST(ScenarioFile, LoadResolvesPluginPathsAgainstTheScenarioFolder) {
  const testing::TempDir dir;
  const fs::path file = dir.write("scenarios/route.yaml", kValid);
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.source_file, fs::absolute(file).lexically_normal());
  EXPECT_EQ(s.info().source_file, s.source_file.string());
  ASSERT_EQ(s.plugin_paths.size(), 2u);
  EXPECT_EQ(s.plugin_paths[0], (dir.path() / "build/plugins").lexically_normal());
  EXPECT_TRUE(s.plugin_paths[0].is_absolute());
  EXPECT_EQ(s.plugin_paths[1], fs::path("/opt/vertisim/plugins"));
  // Errors name the file as given.
  const fs::path bad = dir.write("bad.yaml", replace(kValid, "lat: 36.587", "lat: 95"));
  EXPECT_EQ(error_of([&] { load_scenario(bad); }),
            bad.string() +
                ":10:23: network.vertiports.0.position.lat: value 95 is out of range; expected "
                "between -90 and 90");
}

TEST(ScenarioFile, NotFound) {
  EXPECT_EQ(error_of([] { load_scenario("/nonexistent/vertisim/route.yaml"); }),
            "/nonexistent/vertisim/route.yaml: cannot read file: No such file or directory");
}

TEST(ScenarioFile, OverridesApplyBeforeValidation) {
  const testing::TempDir dir;
  const fs::path file = dir.write("route.yaml", kValid);
  const Scenario s = load_scenario(file, {"fleet.size=10", "fleet.placement={A: 4, B: 6}",
                                          "network.vertiports.1.from.distance=100 mi",
                                          "plugins.wind.params.speed=30 mph", "horizon=12 h"});
  EXPECT_EQ(s.fleet.size, 10);
  EXPECT_EQ(s.fleet.placement, (std::vector<int>{4, 6}));
  EXPECT_NEAR(geo::distance_m(s.network.vertiports[0].position, s.network.vertiports[1].position),
              100 * kMile, 1e-3);
  EXPECT_EQ(s.wind.params.find("speed")->scalar, "30 mph");
  EXPECT_DOUBLE_EQ(s.horizon_s, 43200.0);
  // The document is the tree as run, overrides included.
  const Scenario again = parse(s.as_yaml());
  EXPECT_EQ(again.fleet.size, 10);
  EXPECT_EQ(again.wind.params.find("speed")->scalar, "30 mph");
}

TEST(ScenarioFile, OverrideErrorsPointAtTheAssignment) {
  const testing::TempDir dir;
  const fs::path file = dir.write("route.yaml", kValid);
  // A misspelt key is created, then reported as unknown.
  EXPECT_EQ(error_of([&] { load_scenario(file, {"fleet.sizee=3"}); }),
            "--set:1:7: fleet.sizee: unknown key 'sizee'; did you mean 'size'? (known keys: "
            "initial_soc, placement, size)");
  // A bad value is located in the assignment.
  EXPECT_EQ(error_of([&] { load_scenario(file, {"fleet.size=many"}); }),
            "--set:1:12: fleet.size: expected an integer, found 'many'");
  EXPECT_EQ(error_of([&] { load_scenario(file, {"fleet.size=10"}); }),
            file.string() +
                ":19:14: fleet.placement: placement puts 8 aircraft but fleet.size is 10; the "
                "counts must add up to the fleet size");
  EXPECT_EQ(error_of([&] { load_scenario(file, {"network.vertiports.3.id=C"}); }),
            "--set:1:20: network.vertiports.3: index 3 is out of range: the list has 2 items; in "
            "--set 'network.vertiports.3.id=C'");
}

}  // namespace
}  // namespace vertisim::config
