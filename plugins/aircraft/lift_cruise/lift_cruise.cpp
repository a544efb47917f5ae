#include "lift_cruise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vertisim::plugins {

LiftCruiseAircraft::LiftCruiseAircraft(const LiftCruiseParams& params) : p_(params) {
  check();
}

void LiftCruiseAircraft::check() const {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("aircraft.lift_cruise: ") + name +
                                  " must be positive");
  };
  positive(p_.mtom_kg, "mtom");
  positive(p_.empty_mass_kg, "empty_mass");
  positive(p_.disk_loading_kgpm2, "disk_loading");
  positive(p_.f, "f");
  positive(p_.figure_of_merit, "figure_of_merit");
  positive(p_.cd0, "cd0");
  positive(p_.wing_area_m2, "wing_area");
  positive(p_.cl_max, "cl_max");
  positive(p_.ld_cruise, "ld_cruise");
  positive(p_.cruise_ld_factor, "cruise_ld_factor");
  positive(p_.ld_climb, "ld_climb");
  positive(p_.eta_hover, "eta_hover");
  positive(p_.eta_climb, "eta_climb");
  positive(p_.eta_descent, "eta_descent");
  positive(p_.eta_cruise, "eta_cruise");
  positive(p_.battery_capacity_j, "battery_capacity");
  positive(p_.cruise_airspeed_mps, "cruise_airspeed");
  if (p_.seats < 0) throw std::invalid_argument("aircraft.lift_cruise: seats must be >= 0");
  if (!(p_.passenger_mass_kg >= 0.0))
    throw std::invalid_argument("aircraft.lift_cruise: passenger_mass must be >= 0");
}

sdk::ParamSpecList LiftCruiseAircraft::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"mtom", K::quantity, "kg", "2182 kg", "> 0", "maximum take-off mass; sizes the rotor disk"},
      {"empty_mass", K::quantity, "kg", "1782 kg", "> 0",
       "airframe and battery; + seats × passenger_mass ≤ mtom"},
      {"passenger_mass", K::quantity, "kg", "100 kg", "[0, 1e6]", "mass of one passenger"},
      {"seats", K::integer, "", "4", "[0, 1000]", "passenger seats"},
      {"disk_loading", K::quantity, "kg/m2", "45.9 kg/m2", "> 0", "MTOM per rotor disk area"},
      {"f", K::number, "", "1.03", "> 0", "fuselage interference correction"},
      {"figure_of_merit", K::number, "", "0.8", "(0, 1]", "rotor figure of merit in hover"},
      {"cd0", K::number, "", "0.015", "> 0", "parasite drag coefficient"},
      {"wing_area", K::quantity, "m2", "13 m2", "> 0", "wing area"},
      {"cl_max", K::number, "", "1.5", "> 0", "maximum lift coefficient"},
      {"ld_cruise", K::number, "", "18", "> 0", "(L/D)max in cruise"},
      {"cruise_ld_factor", K::number, "", "0.85", "> 0",
       "factor on (L/D)max: the effective cruise L/D"},
      {"ld_climb", K::number, "", "15.6", "> 0", "L/D in climb, descent and transitions"},
      {"induced_factor_climb", K::number, "", "1.3333", "> 0", "induced power factor in climb"},
      {"induced_factor_transition", K::number, "", "1", "> 0",
       "induced power factor in transitions"},
      {"eta_hover", K::fraction, "", "0.85", "(0, 1]", "powertrain efficiency in hover"},
      {"eta_climb", K::fraction, "", "0.85", "(0, 1]", "powertrain efficiency in climb"},
      {"eta_descent", K::fraction, "", "0.85", "(0, 1]", "powertrain efficiency in descent"},
      {"eta_cruise", K::fraction, "", "0.9", "(0, 1]", "powertrain efficiency in cruise"},
      {"battery_capacity", K::quantity, "kWh", "160 kWh", "> 0", "usable battery energy"},
      {"reserve_soc", K::fraction, "", "20 %", "[0, 1]", "SoC kept in reserve at landing"},
      {"cruise_airspeed", K::quantity, "mph", "150 mph", "> 0", "true airspeed in cruise"},
      {"cap_wing_power_at_hover", K::boolean, "", "true", "",
       "cap the wing-borne power at the hover power"},
  };
  return sdk::param_list(specs);
}

void LiftCruiseAircraft::configure(const sdk::PluginContext& context) {
  const sdk::Params& in = context.params;
  const LiftCruiseParams d;
  const sdk::Range positive{1e-12, 1e12};
  const sdk::Range efficiency{1e-6, 1.0};
  // Keeps the exact default when a key is absent; `unit` sets the plain-number unit.
  const auto q = [&](std::string_view key, double fallback, std::string_view unit,
                     sdk::Range range) {
    return in.has(key) ? in.quantity(key, unit, range) : fallback;
  };
  LiftCruiseParams p;
  p.mtom_kg = q("mtom", d.mtom_kg, "1 kg", positive);
  p.empty_mass_kg = q("empty_mass", d.empty_mass_kg, "1 kg", positive);
  p.passenger_mass_kg = q("passenger_mass", d.passenger_mass_kg, "1 kg", {0.0, 1e6});
  p.seats = static_cast<int>(in.integer("seats", d.seats, {0, 1000}));
  p.disk_loading_kgpm2 = q("disk_loading", d.disk_loading_kgpm2, "1 kg/m2", positive);
  p.f = in.number("f", d.f, positive);
  p.figure_of_merit = in.number("figure_of_merit", d.figure_of_merit, efficiency);
  p.cd0 = in.number("cd0", d.cd0, positive);
  p.wing_area_m2 = q("wing_area", d.wing_area_m2, "1 m2", positive);
  p.cl_max = in.number("cl_max", d.cl_max, positive);
  p.ld_cruise = in.number("ld_cruise", d.ld_cruise, positive);
  p.cruise_ld_factor = in.number("cruise_ld_factor", d.cruise_ld_factor, positive);
  p.ld_climb = in.number("ld_climb", d.ld_climb, positive);
  p.induced_factor_climb = in.number("induced_factor_climb", d.induced_factor_climb, positive);
  p.induced_factor_transition =
      in.number("induced_factor_transition", d.induced_factor_transition, positive);
  p.eta_hover = in.fraction("eta_hover", d.eta_hover, efficiency);
  p.eta_climb = in.fraction("eta_climb", d.eta_climb, efficiency);
  p.eta_descent = in.fraction("eta_descent", d.eta_descent, efficiency);
  p.eta_cruise = in.fraction("eta_cruise", d.eta_cruise, efficiency);
  p.battery_capacity_j = q("battery_capacity", d.battery_capacity_j, "1 kWh", positive);
  p.reserve_soc = in.fraction("reserve_soc", d.reserve_soc);
  p.cruise_airspeed_mps = q("cruise_airspeed", d.cruise_airspeed_mps, "1 mph", positive);
  p.cap_wing_power_at_hover = in.boolean("cap_wing_power_at_hover", d.cap_wing_power_at_hover);
  if (p.empty_mass_kg + p.seats * p.passenger_mass_kg > p.mtom_kg * (1.0 + 1e-12)) {
    in.fail("empty_mass", "empty_mass + seats × passenger_mass exceeds mtom");
  }
  p_ = p;
  check();
}

sdk::AircraftSpec LiftCruiseAircraft::spec() const {
  sdk::AircraftSpec s;
  s.empty_mass_kg = p_.empty_mass_kg;
  s.passenger_mass_kg = p_.passenger_mass_kg;
  s.seats = p_.seats;
  s.battery_capacity_j = p_.battery_capacity_j;
  s.reserve_soc = p_.reserve_soc;
  s.cruise_airspeed_mps = p_.cruise_airspeed_mps;
  return s;
}

double LiftCruiseAircraft::induced_drag_factor() const {
  return 1.0 / (4.0 * p_.cd0 * p_.ld_climb * p_.ld_climb);
}

double LiftCruiseAircraft::stall_speed_mps(double mass_kg, double rho) const {
  return std::sqrt(2.0 * mass_kg * kGravity / (rho * p_.wing_area_m2 * p_.cl_max));
}

double LiftCruiseAircraft::hover_power_w(double mass_kg, double vv, double rho) const {
  const double w = mass_kg * kGravity;
  const double fw = p_.f * w;
  const double induced = fw / p_.figure_of_merit * std::sqrt(fw / disk_area_m2() / (2.0 * rho));
  return std::max(0.0, (induced + w * vv / 2.0) / p_.eta_hover);
}

double LiftCruiseAircraft::wing_power_w(double mass_kg, double v, double vv, double rho,
                                        double induced_factor, double eta) const {
  const double w = mass_kg * kGravity;
  v = std::max(v, 0.1);
  const double q_s = 0.5 * rho * v * p_.wing_area_m2;  // ½ ρ V S
  const double parasite = q_s * v * v * p_.cd0;        // ½ ρ V³ S C_D0
  const double induced = induced_factor * induced_drag_factor() * w * w / q_s;
  return std::max(0.0, (w * vv + parasite + induced) / eta);
}

double LiftCruiseAircraft::wing_state_power_w(double mass_kg, double v, double vv, double rho,
                                              double induced_factor, double eta) const {
  const double wing = wing_power_w(mass_kg, v, vv, rho, induced_factor, eta);
  return p_.cap_wing_power_at_hover ? std::min(wing, hover_power_w(mass_kg, vv, rho)) : wing;
}

double LiftCruiseAircraft::cruise_power_w(double mass_kg, double v, double vv) const {
  const double w = mass_kg * kGravity;
  return std::max(0.0, (w * vv + w * v / (p_.cruise_ld_factor * p_.ld_cruise)) / p_.eta_cruise);
}

double LiftCruiseAircraft::power_w(const sdk::PowerQuery& q) const {
  const double m = q.mass_kg;
  const double rho = q.air_density_kgpm3;
  const double v = q.true_airspeed_mps;
  const double vv = q.vertical_speed_mps;
  switch (q.phase) {
    case sdk::FlightPhase::hover_climb:
    case sdk::FlightPhase::hover_descent:
    case sdk::FlightPhase::hold: return hover_power_w(m, vv, rho);
    case sdk::FlightPhase::climb:
      return wing_state_power_w(m, v, vv, rho, p_.induced_factor_climb, p_.eta_climb);
    case sdk::FlightPhase::descent:
      return wing_state_power_w(m, v, vv, rho, p_.induced_factor_climb, p_.eta_descent);
    case sdk::FlightPhase::climb_transition:
      return 0.5 * (hover_power_w(m, 0.0, rho) +
                    wing_state_power_w(m, v, vv, rho, p_.induced_factor_transition, p_.eta_climb));
    case sdk::FlightPhase::descent_transition:
      return 0.5 *
             (wing_state_power_w(m, v, vv, rho, p_.induced_factor_transition, p_.eta_descent) +
              hover_power_w(m, 0.0, rho));
    case sdk::FlightPhase::cruise: return cruise_power_w(m, v, vv);
  }
  return 0.0;
}

}  // namespace vertisim::plugins
