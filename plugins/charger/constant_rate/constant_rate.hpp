#pragma once
// charger.constant_rate: the battery takes a constant power, power × efficiency, from any SoC up
// to 100 %. No taper: the simplest ChargerModel (charger.cc_taper models the real curve).
//
// Parameters:
//   power:      350 kW   what the charger draws from the grid (plain numbers in kW)
//   efficiency: 0.9      share of it that reaches the battery (0.9 or "90 %"), in (0, 1]
//
// All SoC inputs are clamped to [0, 1]; capacity_j must be positive.

#include "vertisim/sdk/charger_model.hpp"

namespace vertisim::plugins {

class ConstantRateCharger final : public sdk::ChargerModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  // power × efficiency below 100 % SoC, 0 at 100 %.
  double battery_power_w(double soc, double capacity_j) const override;
  // (soc_to − soc_from) · capacity / battery power; 0 when soc_to <= soc_from.
  double time_to_charge_s(double soc_from, double soc_to, double capacity_j) const override;
  // soc_from + battery power · duration / capacity, at most 1; soc_from for duration <= 0.
  double soc_after(double soc_from, double duration_s, double capacity_j) const override;

 private:
  double battery_power_w_ = 0.0;
};

}  // namespace vertisim::plugins
