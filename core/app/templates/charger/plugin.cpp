#include "@MODEL@.hpp"

#include <algorithm>
#include <limits>

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

vertisim::sdk::ParamSpecList @CLASS@::parameters() {
  using K = vertisim::sdk::ParamKind;
  // name, kind, unit of a plain number, default, range, doc
  static constexpr vertisim::sdk::ParamSpec specs[] = {
      {"power", K::quantity, "kW", "350 kW", "> 0", "what the charger draws"},
      {"efficiency", K::fraction, "", "0.9", "(0, 1]", "share that reaches the battery"},
  };
  return vertisim::sdk::param_list(specs);
}

void @CLASS@::configure(const sdk::PluginContext& context) {
  const sdk::Params& p = context.params;
  const double power = p.quantity("power", "350 kW", {0.0, std::numeric_limits<double>::infinity()});
  if (power <= 0.0) p.fail("power", "must be greater than zero");
  const double efficiency = p.fraction("efficiency", 0.9);
  if (efficiency <= 0.0) p.fail("efficiency", "must be greater than zero");
  battery_w_ = power * efficiency;
}

double @CLASS@::battery_power_w(double soc, double) const { return soc < 1.0 ? battery_w_ : 0.0; }

double @CLASS@::time_to_charge_s(double soc_from, double soc_to, double capacity_j) const {
  if (soc_to > 1.0) return std::numeric_limits<double>::infinity();
  return std::max(0.0, soc_to - soc_from) * capacity_j / battery_w_;
}

double @CLASS@::soc_after(double soc_from, double duration_s, double capacity_j) const {
  return std::min(1.0, soc_from + duration_s * battery_w_ / capacity_j);
}

}  // namespace @MODEL@_plugin
