#include "vertisim/sdk/plugin.hpp"

#include "vertisim/sdk/aircraft_model.hpp"
#include "vertisim/sdk/charger_model.hpp"
#include "vertisim/sdk/demand_model.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"
#include "vertisim/sdk/fleet_planner.hpp"
#include "vertisim/sdk/output_sink.hpp"
#include "vertisim/sdk/wind_model.hpp"

namespace vertisim::sdk {

Plugin::~Plugin() = default;

void Plugin::configure(const PluginContext& context) {
  // A plugin without parameters still gets its unknown keys rejected by the host.
  (void)context;
}

}  // namespace vertisim::sdk
