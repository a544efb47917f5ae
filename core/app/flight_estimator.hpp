#pragma once
// FlightEstimator: flight time and energy for the day's simulation, from the flight engine
// (seven-phase profile, wind triangle, the aircraft plugin's power model) under the wind plugin.
//
// One FlightPlan is built per directed vertiport pair; results are cached per (pair, passengers,
// departure minute), which is where the wind of the hour is sampled: within one minute the
// wind an aircraft meets along its route is treated as the same.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "flight/flight_engine.hpp"
#include "plugin/catalog.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"

namespace vertisim::app {

class FlightEstimator {
 public:
  FlightEstimator(const sdk::NetworkInfo& network, const flight::ProfileSpec& profile,
                  const plugin::PluginInstance<sdk::WindModel>& wind,
                  const plugin::PluginInstance<sdk::AircraftModel>& aircraft);

  sdk::FlightEstimate operator()(int origin, int destination, int passengers, double departure_s);

  const flight::FlightPlan& plan(int origin, int destination) const;

 private:
  std::size_t pairs_ = 0;
  std::vector<std::unique_ptr<flight::FlightPlan>> plans_;  // [origin * n + destination]
  const plugin::PluginInstance<sdk::WindModel>& wind_;
  const plugin::PluginInstance<sdk::AircraftModel>& aircraft_;
  sdk::AircraftSpec spec_;
  flight::FlightResult scratch_;
  std::map<std::tuple<int, int, int, std::int64_t>, sdk::FlightEstimate> cache_;
};

// The profile of a scenario's `flight_profile:` subtree (unknown keys rejected).
flight::ProfileSpec read_profile(const sdk::ParamNode& node);

}  // namespace vertisim::app
