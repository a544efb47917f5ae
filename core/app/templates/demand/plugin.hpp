#pragma once
// @NAME@: a demand model. `passengers_per_direction_per_day` passengers for every ordered pair
// of vertiports, arriving at uniformly random times over the horizon (the day's rate scaled
// to the horizon). Randomness comes from the plugin's own seed only: the same scenario and
// seed give the same passengers.
//
// Parameters:
//   passengers_per_direction_per_day: 100

#include <cstdint>
#include <vector>

#include "vertisim/sdk/demand_model.hpp"

namespace @MODEL@_plugin {

class @CLASS@ final : public vertisim::sdk::DemandModel {
 public:
  // Every key configure() reads, declared once (`vertisim plugins --describe <name>`).
  static vertisim::sdk::ParamSpecList parameters();
  void configure(const vertisim::sdk::PluginContext& context) override;
  std::vector<vertisim::sdk::PassengerRequest> generate(const vertisim::sdk::NetworkInfo& network,
                                                        double horizon_s) override;

 private:
  std::int64_t per_day_ = 0;
  std::uint64_t seed_ = 0;
};

}  // namespace @MODEL@_plugin
