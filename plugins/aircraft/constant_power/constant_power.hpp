#pragma once
// aircraft.constant_power: an eVTOL that draws a fixed electrical power in each group of flight
// phases, whatever its mass, airspeed or the air density. The simplest AircraftModel that still
// gives sensible energy figures; the reference for writing a physics-based one.
//
// Parameters (defaults: a 4-seat lift+cruise eVTOL like the paper's; plain numbers are read in
// the unit shown):
//   hover_power:      500 kW    hover_climb, hover_descent and hold
//   climb_power:      350 kW    climb_transition, climb, descent, descent_transition
//   cruise_power:     150 kW    cruise
//   empty_mass:       1782 kg   airframe + battery, no passengers
//   passenger_mass:   100 kg    per occupied seat
//   seats:            4
//   battery_capacity: 160 kWh   usable energy from 0 % to 100 % SoC
//   reserve_soc:      20 %      SoC that must remain on landing (a fraction: 0.2 or "20 %")
//   cruise_airspeed:  150 mph   true airspeed of the cruise phase

#include "vertisim/sdk/aircraft_model.hpp"

namespace vertisim::plugins {

class ConstantPowerAircraft final : public sdk::AircraftModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  sdk::AircraftSpec spec() const override { return spec_; }
  // The power of the query's phase group; the rest of the query is ignored.
  double power_w(const sdk::PowerQuery& query) const override;

 private:
  sdk::AircraftSpec spec_;
  double hover_power_w_ = 0.0;
  double climb_power_w_ = 0.0;
  double cruise_power_w_ = 0.0;
};

}  // namespace vertisim::plugins
