#include "@MODEL@.hpp"

#include <limits>
#include <string>

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

namespace {

double positive(const sdk::Params& params, const char* key, const char* fallback) {
  const double value =
      params.quantity(key, fallback, {0.0, std::numeric_limits<double>::infinity()});
  if (value <= 0.0) params.fail(key, "must be greater than zero");
  return value;
}

}  // namespace

vertisim::sdk::ParamSpecList @CLASS@::parameters() {
  using K = vertisim::sdk::ParamKind;
  // name, kind, unit of a plain number, default, range, doc
  static constexpr vertisim::sdk::ParamSpec specs[] = {
      {"empty_mass", K::quantity, "kg", "2200 kg", "> 0", "airframe and battery"},
      {"passenger_mass", K::quantity, "kg", "100 kg", "[0, 1e6]", "mass of one passenger"},
      {"seats", K::integer, "", "4", "[1, 1000]", "passenger seats"},
      {"battery", K::quantity, "kWh", "160 kWh", "> 0", "usable battery energy"},
      {"reserve_soc", K::fraction, "", "0.2", "[0, 1)", "SoC kept in reserve at landing"},
      {"cruise_speed", K::quantity, "mph", "150 mph", "> 0", "true airspeed in cruise"},
      {"hover_power", K::quantity, "kW", "500 kW", "> 0", "power in hover"},
      {"climb_power", K::quantity, "kW", "350 kW", "> 0", "power in climb and descent"},
      {"cruise_power", K::quantity, "kW", "150 kW", "> 0", "power in cruise"},
  };
  return vertisim::sdk::param_list(specs);
}

void @CLASS@::configure(const sdk::PluginContext& context) {
  const sdk::Params& p = context.params;
  spec_.empty_mass_kg = positive(p, "empty_mass", "2200 kg");
  spec_.passenger_mass_kg = p.quantity("passenger_mass", "100 kg", {0.0, 1e6});
  spec_.seats = static_cast<int>(p.integer("seats", 4, {1, 1000}));
  spec_.battery_capacity_j = positive(p, "battery", "160 kWh");
  spec_.reserve_soc = p.fraction("reserve_soc", 0.2);
  if (spec_.reserve_soc >= 1.0) p.fail("reserve_soc", "must be below 100 %");
  spec_.cruise_airspeed_mps = positive(p, "cruise_speed", "150 mph");
  hover_w_ = positive(p, "hover_power", "500 kW");
  climb_w_ = positive(p, "climb_power", "350 kW");
  cruise_w_ = positive(p, "cruise_power", "150 kW");
}

double @CLASS@::power_w(const sdk::PowerQuery& query) const {
  switch (query.phase) {
    case sdk::FlightPhase::hover_climb:
    case sdk::FlightPhase::hover_descent: return hover_w_;
    case sdk::FlightPhase::climb_transition:
    case sdk::FlightPhase::climb:
    case sdk::FlightPhase::descent_transition: return climb_w_;
    case sdk::FlightPhase::cruise:
    case sdk::FlightPhase::descent:
    case sdk::FlightPhase::hold: return cruise_w_;
  }
  return cruise_w_;
}

}  // namespace @MODEL@_plugin
