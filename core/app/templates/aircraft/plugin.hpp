#pragma once
// @NAME@: an aircraft power model. Constant electrical power per kind of phase: `hover_power`
// in the hover phases, `climb_power` while climbing or in a transition, `cruise_power` in
// cruise, descent and hold.
//
// Parameters (defaults in brackets):
//   empty_mass: 2200 kg, passenger_mass: 100 kg, seats: 4, battery: 160 kWh (usable energy),
//   reserve_soc: 20 %, cruise_speed: 150 mph,
//   hover_power: 500 kW, climb_power: 350 kW, cruise_power: 150 kW

#include "vertisim/sdk/aircraft_model.hpp"

namespace @MODEL@_plugin {

class @CLASS@ final : public vertisim::sdk::AircraftModel {
 public:
  // Every key configure() reads, declared once (`vertisim plugins --describe <name>`).
  static vertisim::sdk::ParamSpecList parameters();
  void configure(const vertisim::sdk::PluginContext& context) override;
  vertisim::sdk::AircraftSpec spec() const override { return spec_; }
  // Const and thread-safe after configure.
  double power_w(const vertisim::sdk::PowerQuery& query) const override;

 private:
  vertisim::sdk::AircraftSpec spec_;
  double hover_w_ = 0.0, climb_w_ = 0.0, cruise_w_ = 0.0;
};

}  // namespace @MODEL@_plugin
