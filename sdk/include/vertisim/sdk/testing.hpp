#pragma once
// The SDK's test kit: what a plugin's unit tests need to call the plugin the way the host does,
// without the host. Header-only and standard library only (it uses the SDK library for Params,
// like every plugin); it does not depend on a test framework, so it works with GoogleTest,
// Catch2 or plain asserts.
//
//   vertisim::sdk::testing::FakeNetwork net;          // vertiports A and B, one charger each
//   net.add_aircraft(0, 0.9);                          // aircraft 0 idle at A with 90 % SoC
//   net.set_waiting(0, 1, 3);                          // 3 passengers at A for B
//   MyPolicy policy;
//   vertisim::sdk::testing::configure(policy, vertisim::sdk::testing::params({{"charge_to", "90
//   %"}})); policy.on_event(vertisim::sdk::testing::passenger_arrived(0, 1), net, net);
//   // net.flights, net.charges, net.wakeups: every command the policy gave, in order
//
// Units are the SDK's: seconds, joules, SoC as a fraction of capacity in [0, 1], vertiports and
// aircraft by index. The project's own dispatch tests use this kit.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "vertisim/sdk/dispatch_policy.hpp"
#include "vertisim/sdk/log.hpp"
#include "vertisim/sdk/network.hpp"
#include "vertisim/sdk/params.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::sdk::testing {

// ---------------------------------------------------------------------------------------------
// Parameters and configure()

// A map node {key: scalar, ...}; values are written as in YAML ("20 mph", "90 %", "true").
inline ParamNode params(std::initializer_list<std::pair<std::string, std::string>> scalars = {}) {
  ParamNode node = ParamNode::make_map();
  for (const auto& [key, value] : scalars) node.set(key, ParamNode::make_scalar(value));
  return node;
}

// A sequence node of scalars.
inline ParamNode params_list(std::initializer_list<std::string> items) {
  ParamNode node = ParamNode::make_sequence();
  for (const auto& item : items) node.items.push_back(ParamNode::make_scalar(item));
  return node;
}

// A sequence node of maps.
inline ParamNode maps_list(std::initializer_list<ParamNode> maps) {
  ParamNode node = ParamNode::make_sequence();
  for (const auto& m : maps) node.items.push_back(m);
  return node;
}

// The scenario facts the kit uses unless told otherwise: seed 7, start 0, a 24-hour horizon.
inline ScenarioInfo scenario() {
  return ScenarioInfo{"test", "", 7, 0, 86400.0};
}

// Configures `plugin` with `node` as its params (instance "plugins.test", its random stream's
// seed `seed`), then rejects keys it did not read, as the host does: a misspelt key throws
// ParamError. When PluginT declares its parameters, they are checked as the host checks them: a
// getter for an undeclared key throws std::logic_error.
template <class PluginT>
void configure(PluginT& plugin, const ParamNode& node, std::uint64_t seed, const ScenarioInfo& info,
               Log log = {}) {
  const Params p(node, "plugins.test.params");
  if constexpr (DeclaresParameters<PluginT>) p.declare("plugin under test", PluginT::parameters());
  const PluginContext context{p, log, info, "plugins.test", seed};
  plugin.configure(context);
  p.check_no_unknown_keys();
}

template <class PluginT>
void configure(PluginT& plugin, const ParamNode& node = params(), std::uint64_t seed = 1,
               Log log = {}) {
  configure(plugin, node, seed, scenario(), log);
}

// A network of vertiports with these ids (1 FATO, 4 parking pads, 2 chargers each).
inline NetworkInfo network(std::initializer_list<const char*> ids) {
  NetworkInfo n;
  for (const char* id : ids) n.vertiports.push_back({id, id, {}, 1, 4, 2});
  return n;
}

// A Log that keeps every line at or above `level` in `lines` (which must outlive the Log).
inline Log capture_log(std::vector<std::string>& lines, LogLevel level = LogLevel::debug) {
  return Log(
      [](void* context, LogLevel, std::string_view message) {
        static_cast<std::vector<std::string>*>(context)->emplace_back(message);
      },
      &lines, level);
}

// ---------------------------------------------------------------------------------------------
// Network events

inline NetworkEvent start() {
  return {NetworkEventType::start, 0.0, -1, -1, -1};
}
inline NetworkEvent passenger_arrived(int origin, int destination, double time_s = 600.0) {
  return {NetworkEventType::passenger_arrived, time_s, -1, origin, destination};
}
inline NetworkEvent aircraft_idle(int aircraft, int vertiport, double time_s = 600.0) {
  return {NetworkEventType::aircraft_idle, time_s, aircraft, vertiport, -1};
}
inline NetworkEvent charge_finished(int aircraft, int vertiport, double time_s = 600.0) {
  return {NetworkEventType::charge_finished, time_s, aircraft, vertiport, -1};
}
inline NetworkEvent wakeup(double time_s) {
  return {NetworkEventType::wakeup, time_s, -1, -1, -1};
}

// ---------------------------------------------------------------------------------------------
// FakeNetwork: a NetworkView and a CommandSink in one object, for dispatch policy tests.
//
// What it shows (every field public, set it as the test needs):
//   network()          `info`: by default vertiports "A" (Alpha) and "B" (Beta), 1 FATO,
//                      4 parking pads and 1 charger each
//   aircraft_spec()    `spec`: 1782 kg empty, 100 kg per passenger, 4 seats, 160 kWh
//                      (576 MJ), 20 % reserve, 67 m/s cruise
//   now_s()            `now_s_`: 600 s
//   aircraft(id)       `fleet`: what add_aircraft() placed, changed by accepted commands
//   waiting_passengers `waiting[origin][destination]`; longest_waiting_since_s() is
//                      `waiting_since_s` (0 s) when anyone waits, NaN otherwise
//   estimate_flight    `flight`: 1500 s and 30 % of the capacity for every flight, or
//                      `estimate` when set (a function of origin, destination, passengers,
//                      departure time)
//   free_chargers(v)   `chargers[v]`: 1 per vertiport, decremented by an accepted charge
//   charge_time_s      (to - from) * `charge_s_per_soc` (1800 s for 0 to 100 %)
//   demand()           `requests`: empty
//   plan()             `run_plan`: null
//
// What it records, in call order: `flights` (every FlyCommand), `charges` (every ChargeCommand),
// `wakeups` (every wake_at time, s), accepted or not.
//
// How it answers commands: when `reject_reason` is non-empty every command is rejected with it
// and nothing changes. Otherwise a fly command is accepted (no energy or state check: test the
// policy's own checks with the fleet you set up) and the aircraft becomes flying, vertiport -1,
// destination set, its passengers min(max_passengers, waiting) taken off `waiting`; a charge
// command is accepted, the aircraft becomes charging and its vertiport has one free charger
// less (never below 0). wake_at returns the time rounded to the tick, never before now_s_.
class FakeNetwork : public NetworkView, public CommandSink {
 public:
  FakeNetwork() : FakeNetwork(two_vertiports()) {}
  explicit FakeNetwork(NetworkInfo network_info) : info(std::move(network_info)) {
    const std::size_t n = info.vertiports.size();
    waiting.assign(n, std::vector<int>(n, 0));
    chargers.clear();
    for (const auto& v : info.vertiports) chargers.push_back(v.chargers);
  }

  // Places aircraft number fleet.size() at `vertiport` with `soc`; returns its id.
  int add_aircraft(int vertiport, double soc, AircraftState state = AircraftState::idle) {
    AircraftStatus a;
    a.id = static_cast<int>(fleet.size());
    a.state = state;
    a.vertiport = vertiport;
    a.soc = soc;
    fleet.push_back(a);
    return a.id;
  }
  void set_waiting(int origin, int destination, int passengers) {
    waiting.at(origin).at(destination) = passengers;
  }
  // Forgets the commands recorded so far.
  void clear_commands() {
    flights.clear();
    charges.clear();
    wakeups.clear();
  }

  // NetworkView
  double now_s() const override { return now_s_; }
  const NetworkInfo& network() const override { return info; }
  const AircraftSpec& aircraft_spec() const override { return spec; }
  int aircraft_count() const override { return static_cast<int>(fleet.size()); }
  AircraftStatus aircraft(int id) const override { return fleet.at(id); }
  int waiting_passengers(int origin, int destination) const override {
    return waiting.at(origin).at(destination);
  }
  double longest_waiting_since_s(int origin, int destination) const override {
    return waiting.at(origin).at(destination) > 0 ? waiting_since_s
                                                  : std::numeric_limits<double>::quiet_NaN();
  }
  FlightEstimate estimate_flight(int origin, int destination, int passengers,
                                 double departure_s) const override {
    if (estimate) return estimate(origin, destination, passengers, departure_s);
    return flight;
  }
  int free_chargers(int vertiport) const override { return chargers.at(vertiport); }
  double charge_time_s(double soc_from, double soc_to) const override {
    return (soc_to - soc_from) * charge_s_per_soc;
  }
  const std::vector<PassengerRequest>& demand() const override { return requests; }
  const RunPlan* plan() const override { return run_plan; }

  // CommandSink
  CommandResult fly(const FlyCommand& command) override {
    flights.push_back(command);
    if (!reject_reason.empty()) return {false, reject_reason};
    AircraftStatus& a = fleet.at(command.aircraft);
    if (a.vertiport >= 0 && command.destination >= 0) {
      int& queue = waiting.at(a.vertiport).at(command.destination);
      a.passengers = std::min(command.max_passengers, queue);
      queue -= a.passengers;
    }
    a.state = AircraftState::flying;
    a.vertiport = -1;
    a.destination = command.destination;
    return {true, ""};
  }
  CommandResult charge(const ChargeCommand& command) override {
    charges.push_back(command);
    if (!reject_reason.empty()) return {false, reject_reason};
    AircraftStatus& a = fleet.at(command.aircraft);
    if (a.vertiport >= 0 && chargers.at(a.vertiport) > 0) --chargers.at(a.vertiport);
    a.state = AircraftState::charging;
    return {true, ""};
  }
  // As the host: rounded to the nearest tick, no earlier than now (the fake does not know whether
  // it is inside a wakeup); a non-finite time is refused.
  WakeupResult wake_at(double time_s) override {
    wakeups.push_back(time_s);
    if (!std::isfinite(time_s))
      return {false, std::numeric_limits<double>::quiet_NaN(), "wake_at: time is not finite"};
    const double per_s = 1.0 / kTickS;
    return {true, std::round(std::max(time_s, now_s_) * per_s) / per_s, ""};
  }

  // What the view shows.
  NetworkInfo info;
  AircraftSpec spec{1782.0, 100.0, 4, 160 * 3.6e6, 0.2, 67.0};
  double now_s_ = 600.0;
  std::vector<AircraftStatus> fleet;
  std::vector<std::vector<int>> waiting;  // [origin][destination], passengers
  double waiting_since_s = 0.0;           // arrival time of the longest waiting passenger, s
  FlightEstimate flight{1500.0, 0.3 * 160 * 3.6e6, 0.3};
  std::function<FlightEstimate(int, int, int, double)> estimate;  // overrides `flight` when set
  std::vector<int> chargers;                                      // free chargers per vertiport
  double charge_s_per_soc = 1800.0;  // seconds to charge the whole battery
  std::vector<PassengerRequest> requests;
  const RunPlan* run_plan = nullptr;

  // How it answers: non-empty rejects every command with this reason.
  std::string reject_reason;

  // What it records.
  std::vector<FlyCommand> flights;
  std::vector<ChargeCommand> charges;
  std::vector<double> wakeups;  // s

 private:
  static NetworkInfo two_vertiports() {
    NetworkInfo n;
    n.vertiports = {{"A", "Alpha", {}, 1, 4, 1}, {"B", "Beta", {}, 1, 4, 1}};
    return n;
  }
};

}  // namespace vertisim::sdk::testing
