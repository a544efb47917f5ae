#include "constant_power.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vertisim::plugins {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Reads a quantity that must be strictly positive.
double positive(const sdk::Params& params, std::string_view key, std::string_view fallback) {
  const double value = params.quantity(key, fallback, {0.0, kInfinity});
  if (value <= 0.0) params.fail(key, "must be greater than zero");
  return value;
}

}  // namespace

sdk::ParamSpecList ConstantPowerAircraft::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"hover_power", K::quantity, "kW", "500 kW", ">= 0",
       "power in hover, climb from and descent to the pad"},
      {"climb_power", K::quantity, "kW", "350 kW", ">= 0", "power in climb and descent"},
      {"cruise_power", K::quantity, "kW", "150 kW", ">= 0", "power in cruise"},
      {"empty_mass", K::quantity, "kg", "1782 kg", "> 0", "airframe and battery"},
      {"passenger_mass", K::quantity, "kg", "100 kg", ">= 0", "mass of one passenger"},
      {"seats", K::integer, "", "4", "[1, 1000]", "passenger seats"},
      {"battery_capacity", K::quantity, "kWh", "160 kWh", "> 0", "usable battery energy"},
      {"reserve_soc", K::fraction, "", "0.2", "[0, 1)", "SoC kept in reserve at landing"},
      {"cruise_airspeed", K::quantity, "mph", "150 mph", "> 0", "true airspeed in cruise"},
  };
  return sdk::param_list(specs);
}

void ConstantPowerAircraft::configure(const sdk::PluginContext& context) {
  const sdk::Params& params = context.params;
  hover_power_w_ = params.quantity("hover_power", "500 kW", {0.0, kInfinity});
  climb_power_w_ = params.quantity("climb_power", "350 kW", {0.0, kInfinity});
  cruise_power_w_ = params.quantity("cruise_power", "150 kW", {0.0, kInfinity});

  spec_.empty_mass_kg = positive(params, "empty_mass", "1782 kg");
  spec_.passenger_mass_kg = params.quantity("passenger_mass", "100 kg", {0.0, kInfinity});
  spec_.seats = static_cast<int>(params.integer("seats", 4, {1, 1000}));
  spec_.battery_capacity_j = positive(params, "battery_capacity", "160 kWh");
  spec_.reserve_soc = params.fraction("reserve_soc", 0.2);
  if (spec_.reserve_soc >= 1.0)
    params.fail("reserve_soc", "must be below 100 %", "a reserve of 100 % leaves nothing to fly");
  spec_.cruise_airspeed_mps = positive(params, "cruise_airspeed", "150 mph");
}

double ConstantPowerAircraft::power_w(const sdk::PowerQuery& query) const {
  switch (query.phase) {
    case sdk::FlightPhase::hover_climb:
    case sdk::FlightPhase::hover_descent:
    case sdk::FlightPhase::hold: return hover_power_w_;
    case sdk::FlightPhase::climb_transition:
    case sdk::FlightPhase::climb:
    case sdk::FlightPhase::descent:
    case sdk::FlightPhase::descent_transition: return climb_power_w_;
    case sdk::FlightPhase::cruise: return cruise_power_w_;
  }
  throw std::invalid_argument("aircraft.constant_power: unknown flight phase " +
                              std::to_string(static_cast<int>(query.phase)));
}

}  // namespace vertisim::plugins
