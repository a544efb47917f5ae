#pragma once
// ChargerModel: how fast a battery charges as a function of its state of charge (SoC, a
// fraction of capacity in [0, 1]). Implementations give the three views consistently.

#include "vertisim/sdk/plugin.hpp"

namespace vertisim::sdk {

class VERTISIM_SDK_EXPORT ChargerModel : public Plugin {
 public:
  static constexpr PluginKind kind = PluginKind::charger;
  // Power into the battery in W at `soc` (after charger losses).
  virtual double battery_power_w(double soc, double capacity_j) const = 0;
  // Seconds to charge from soc_from to soc_to (>= soc_from); +inf if soc_to is unreachable.
  virtual double time_to_charge_s(double soc_from, double soc_to, double capacity_j) const = 0;
  // SoC after charging `duration_s` seconds from soc_from.
  virtual double soc_after(double soc_from, double duration_s, double capacity_j) const = 0;
};

}  // namespace vertisim::sdk
