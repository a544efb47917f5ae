#pragma once
// DemandModel: the passengers who arrive (after check-in) during the simulated period.

#include <vector>

#include "vertisim/sdk/network.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::sdk {

struct PassengerRequest {
  double arrival_time_s = 0.0;  // since the scenario start
  int origin = 0;               // vertiport index
  int destination = 0;          // vertiport index, != origin
};

class VERTISIM_SDK_EXPORT DemandModel : public Plugin {
 public:
  static constexpr PluginKind kind = PluginKind::demand;
  // All arrivals in [0, horizon_s), sorted by time. Randomness comes from PluginContext::seed
  // only, so the same scenario and seed give the same passengers.
  virtual std::vector<PassengerRequest> generate(const NetworkInfo& network, double horizon_s) = 0;
};

}  // namespace vertisim::sdk
