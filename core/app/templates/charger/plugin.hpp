#pragma once
// @NAME@: a charger model. Constant power into the battery, `power` × `efficiency`, from any
// SoC up to 100 %. The three views (power, time to charge, SoC after a time) agree.
//
// Parameters:
//   power:      350 kW   the charger's output
//   efficiency: 0.9      fraction of it that reaches the battery

#include "vertisim/sdk/charger_model.hpp"

namespace @MODEL@_plugin {

class @CLASS@ final : public vertisim::sdk::ChargerModel {
 public:
  // Every key configure() reads, declared once (`vertisim plugins --describe <name>`).
  static vertisim::sdk::ParamSpecList parameters();
  void configure(const vertisim::sdk::PluginContext& context) override;
  double battery_power_w(double soc, double capacity_j) const override;
  double time_to_charge_s(double soc_from, double soc_to, double capacity_j) const override;
  double soc_after(double soc_from, double duration_s, double capacity_j) const override;

 private:
  double battery_w_ = 0.0;  // power into the battery
};

}  // namespace @MODEL@_plugin
