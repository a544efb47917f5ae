#include "@MODEL@.hpp"

#include <limits>

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

void @CLASS@::configure(const sdk::PluginContext& context) {
  speed_mps_ =
      context.params.quantity("speed", "20 mph", {0.0, std::numeric_limits<double>::infinity()});
  from_rad_ = context.params.quantity("from", "226 deg");
}

sdk::WindVector @CLASS@::wind(const sdk::WindQuery&) const {
  return sdk::wind_from(speed_mps_, from_rad_);
}

}  // namespace @MODEL@_plugin
