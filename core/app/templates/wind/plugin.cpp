#include "@MODEL@.hpp"

#include <limits>

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

vertisim::sdk::ParamSpecList @CLASS@::parameters() {
  using K = vertisim::sdk::ParamKind;
  // name, kind, unit of a plain number, default, range, doc
  static constexpr vertisim::sdk::ParamSpec specs[] = {
      {"speed", K::quantity, "mph", "20 mph", ">= 0", "wind speed"},
      {"from", K::quantity, "deg", "226 deg", "", "where the wind blows from, clockwise from true north"},
  };
  return vertisim::sdk::param_list(specs);
}

void @CLASS@::configure(const sdk::PluginContext& context) {
  speed_mps_ =
      context.params.quantity("speed", "20 mph", {0.0, std::numeric_limits<double>::infinity()});
  from_rad_ = context.params.quantity("from", "226 deg");
}

sdk::WindVector @CLASS@::wind(const sdk::WindQuery&) const {
  return sdk::wind_from(speed_mps_, from_rad_);
}

}  // namespace @MODEL@_plugin
