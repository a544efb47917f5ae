#pragma once
// aircraft.lift_cruise: the paper's lift+cruise eVTOL power model (docs/flight-model.md, values of
// the paper's Table II and the VertiSim code base it builds on).
//
// W = m g (g = 9.80665 m/s²), A = MTOM / disk loading (fixed rotor disk area),
// K = 1 / (4 C_D0 (L/D)²) with (L/D) = ld_climb, V = true airspeed, V_v = vertical speed.
//   hover climb / hover descent:
//     P_hover(V_v) = [f W / FoM · sqrt(f W / A / (2ρ)) + W V_v / 2] / η_hover
//   climb / descent (wing-borne, k = induced_factor_climb, VertiSim's 4/3):
//     P_wing(V, V_v, k, η) = [W V_v + ½ ρ V³ S C_D0 + k K W² / (½ ρ V S)] / η
//     with η = η_climb climbing, η_descent descending (V_v < 0)
//   climb transition: ½ [P_hover(0) + P_wing(V, V_v, k_t, η_climb)]
//   descent transition: ½ [P_wing(V, V_v, k_t, η_descent) + P_hover(0)]
//     (blend of the start and end states as VertiSim averages them: rotor-borne hover at the
//      hover fix and wing-borne flight at the transition's own airspeed; k_t =
//      induced_factor_transition, 1 as in VertiSim)
//   cruise: P = [W V_v + W V / (L/D)_eff] / η_cruise, (L/D)_eff = cruise_ld_factor · ld_cruise
//   hold (loiter at the approach fix): P_hover(V_v) of the query, i.e. hover with V_v = 0.
// Every term that can be negative (descent) is clamped at 0 before blending, as VertiSim does.
// Low-airspeed guard (our addition, `cap_wing_power_at_hover`, default true): the wing-borne
// term grows as 1/V and diverges as V → 0, which a strong tailwind in a transition or climb can
// cause (V_T = V_GS − V_W). The rotors can always carry the weight, so P_wing is capped at
// P_hover(V_v) of the same state; with the cap off, V is floored at 0.1 m/s instead. At zero wind
// the cap is far from active (climb: 209 kW vs 481 kW).
// C_L,max only sets the reported stall speed sqrt(2 W / (ρ S C_L,max)); the equations above are
// used as written at any airspeed.

#include "vertisim/sdk/aircraft_model.hpp"

namespace vertisim::plugins {

struct LiftCruiseParams {
  double mtom_kg = 2182.0;        // sizes the rotor disk (A = MTOM / disk loading)
  double empty_mass_kg = 1782.0;  // airframe + battery (MTOM − 4 × 100 kg)
  double passenger_mass_kg = 100.0;
  int seats = 4;
  double disk_loading_kgpm2 = 45.9;
  double f = 1.03;  // fuselage interference correction
  double figure_of_merit = 0.8;
  double cd0 = 0.015;
  double wing_area_m2 = 13.0;
  double cl_max = 1.5;
  double ld_cruise = 18.0;         // (L/D)_max in cruise
  double cruise_ld_factor = 0.85;  // VertiSim's factor: (L/D)_eff = 15.3
  double ld_climb = 15.6;          // (L/D) in climb, descent and transitions (for K)
  double induced_factor_climb = 4.0 / 3.0;
  double induced_factor_transition = 1.0;
  double eta_hover = 0.85;
  double eta_climb = 0.85;
  double eta_descent = 0.85;
  double eta_cruise = 0.90;
  double battery_capacity_j = 160.0 * 3.6e6;
  double reserve_soc = 0.20;
  double cruise_airspeed_mps = 150.0 * 1609.344 / 3600.0;
  bool cap_wing_power_at_hover = true;
};

class LiftCruiseAircraft final : public sdk::AircraftModel {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  static constexpr double kGravity = 9.80665;

  LiftCruiseAircraft() = default;
  explicit LiftCruiseAircraft(const LiftCruiseParams& params);

  // Keys (plain numbers in the unit shown): mtom: 2182 kg, empty_mass: 1782 kg,
  // passenger_mass: 100 kg, seats: 4, disk_loading: 45.9 kg/m2, f: 1.03, figure_of_merit: 0.8,
  // cd0: 0.015, wing_area: 13 m2, cl_max: 1.5, ld_cruise: 18, cruise_ld_factor: 0.85,
  // ld_climb: 15.6, induced_factor_climb: 1.3333, induced_factor_transition: 1,
  // eta_hover: 0.85, eta_climb: 0.85, eta_descent: 0.85, eta_cruise: 0.9,
  // battery_capacity: 160 kWh, reserve_soc: 20 %, cruise_airspeed: 150 mph,
  // cap_wing_power_at_hover: true.
  void configure(const sdk::PluginContext& context) override;

  sdk::AircraftSpec spec() const override;
  double power_w(const sdk::PowerQuery& query) const override;

  const LiftCruiseParams& params() const { return p_; }
  double disk_area_m2() const { return p_.mtom_kg / p_.disk_loading_kgpm2; }
  double induced_drag_factor() const;  // K
  double stall_speed_mps(double mass_kg, double air_density_kgpm3) const;

  // The building blocks, in W (clamped at 0); wing_power_w is the raw equation (V floored at
  // 0.1 m/s), wing_state_power_w applies the low-airspeed cap.
  double hover_power_w(double mass_kg, double vertical_speed_mps, double rho) const;
  double wing_power_w(double mass_kg, double tas_mps, double vertical_speed_mps, double rho,
                      double induced_factor, double eta) const;
  double wing_state_power_w(double mass_kg, double tas_mps, double vertical_speed_mps, double rho,
                            double induced_factor, double eta) const;
  double cruise_power_w(double mass_kg, double tas_mps, double vertical_speed_mps) const;

 private:
  void check() const;
  LiftCruiseParams p_;
};

}  // namespace vertisim::plugins
