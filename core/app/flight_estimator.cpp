#include "app/flight_estimator.hpp"

#include <cmath>
#include <stdexcept>

namespace vertisim::app {

flight::ProfileSpec read_profile(const sdk::ParamNode& node) {
  const sdk::Params params(node, "flight_profile");
  flight::ProfileSpec spec = flight::ProfileSpec::from_params(params);
  params.check_no_unknown_keys();
  return spec;
}

FlightEstimator::FlightEstimator(const sdk::NetworkInfo& network,
                                 const flight::ProfileSpec& profile,
                                 const plugin::PluginInstance<sdk::WindModel>& wind,
                                 const plugin::PluginInstance<sdk::AircraftModel>& aircraft)
    : pairs_(network.vertiports.size()), wind_(wind), aircraft_(aircraft) {
  spec_ = aircraft_.call("spec", [](const sdk::AircraftModel& a) { return a.spec(); });
  plans_.resize(pairs_ * pairs_);
  for (std::size_t i = 0; i < pairs_; ++i) {
    for (std::size_t j = 0; j < pairs_; ++j) {
      if (i == j) continue;
      const auto& a = network.vertiports[i];
      const auto& b = network.vertiports[j];
      try {
        plans_[i * pairs_ + j] = std::make_unique<flight::FlightPlan>(
            flight::Route(a.position, b.position, profile.waypoint_spacing_m), profile);
      } catch (const std::exception& e) {
        throw std::runtime_error("no flight profile fits the route " + a.id + " -> " + b.id + ": " +
                                 e.what());
      }
    }
  }
}

const flight::FlightPlan& FlightEstimator::plan(int origin, int destination) const {
  return *plans_[static_cast<std::size_t>(origin) * pairs_ + static_cast<std::size_t>(destination)];
}

sdk::FlightEstimate FlightEstimator::operator()(int origin, int destination, int passengers,
                                                double departure_s) {
  const auto key = std::make_tuple(origin, destination, passengers,
                                   static_cast<std::int64_t>(std::floor(departure_s / 60.0)));
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  flight::FlightConditions conditions;
  conditions.departure_time_s = std::floor(departure_s / 60.0) * 60.0;
  conditions.passengers = passengers;
  conditions.initial_soc = 1.0;
  // The engine calls both plugins per segment: an exception names them both.
  plugin::guarded_call(wind_.name() + " or " + aircraft_.name(), "", "a flight", [&] {
    flight::fly(plan(origin, destination), conditions, *wind_, *aircraft_, scratch_);
  });
  const sdk::FlightEstimate e{scratch_.duration_s, scratch_.energy_j, scratch_.soc_used};
  cache_.emplace(key, e);
  return e;
}

}  // namespace vertisim::app
