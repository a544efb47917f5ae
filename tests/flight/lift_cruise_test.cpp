#include "lift_cruise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace vertisim::plugins {
namespace {

using sdk::FlightPhase;
using test::map;
using test::scalar;

constexpr double kFpm = 0.3048 / 60.0;

sdk::PowerQuery query(FlightPhase phase, double tas, double vv) {
  sdk::PowerQuery q;
  q.phase = phase;
  q.mass_kg = 2182.0;  // MTOM: 1782 kg + 4 × 100 kg
  q.true_airspeed_mps = tas;
  q.vertical_speed_mps = vv;
  q.air_density_kgpm3 = 1.225;
  return q;
}

// Hand-computed at sea level (ρ = 1.225), m = 2182 kg, W = m · 9.80665 = 21398.1103 N,
// A = 2182 / 45.9 = 47.53813 m², K = 1/(4 · 0.015 · 15.6²) = 0.0684856.
//   hover P_i = f W / FoM · sqrt(f W / A / (2ρ)) = 378987.5 W
TEST(LiftCruise, HoverClimbAndDescent) {
  const LiftCruiseAircraft a;
  // [P_i + W · 1.524 / 2] / 0.85 = (378987.5 + 16305.4) / 0.85
  EXPECT_NEAR(a.power_w(query(FlightPhase::hover_climb, 1.524, 300 * kFpm)), 465050.45, 0.5);
  // [P_i − W · 1.524 / 2] / 0.85
  EXPECT_NEAR(a.power_w(query(FlightPhase::hover_descent, 1.524, -300 * kFpm)), 426684.90, 0.5);
  // hold = hover with V_v = 0: P_i / 0.85
  EXPECT_NEAR(a.power_w(query(FlightPhase::hold, 0.0, 0.0)), 445867.67, 0.5);
}

TEST(LiftCruise, ClimbAndDescentWithTheInducedFactor) {
  const LiftCruiseAircraft a;
  // [W · 2.794 + ½ρ 52³ · 13 · 0.015 + 4/3 · K W² / (½ρ · 52 · 13)] / 0.85
  //   = (59784.3 + 16793.4 + 100982.2) / 0.85 = 208894.6 W
  EXPECT_NEAR(a.power_w(query(FlightPhase::climb, 52.0, 550 * kFpm)), 208894.61, 0.5);
  // [W · (−3.1496) + ½ρ 58³ S C_D0 + 4/3 K W² / (½ρ · 58 · S)] / 0.85 = 54637.9 W
  EXPECT_NEAR(a.power_w(query(FlightPhase::descent, 58.0, -620 * kFpm)), 54637.88, 0.5);
}

TEST(LiftCruise, TransitionsAverageHoverAndWingBorneStates) {
  const LiftCruiseAircraft a;
  // ½ [P_i / 0.85 + (W · 1.524 + ½ρ 25³ S C_D0 + K W² / (½ρ · 25 · S)) / 0.85]
  EXPECT_NEAR(a.power_w(query(FlightPhase::climb_transition, 25.0, 300 * kFpm)), 335878.59, 0.5);
  EXPECT_NEAR(a.power_w(query(FlightPhase::descent_transition, 25.0, -300 * kFpm)), 297513.04, 0.5);
}

TEST(LiftCruise, CruiseUsesTheEffectiveLiftToDrag) {
  const LiftCruiseAircraft a;
  // W V / (0.85 · 18) / 0.90 at V = 150 mph = 67.056 m/s
  EXPECT_NEAR(a.power_w(query(FlightPhase::cruise, 150 * test::kMph, 0.0)), 104202.74, 0.05);
  // Linear in V and in W.
  EXPECT_NEAR(a.power_w(query(FlightPhase::cruise, 75 * test::kMph, 0.0)), 104202.74 / 2, 0.05);
  sdk::PowerQuery light = query(FlightPhase::cruise, 150 * test::kMph, 0.0);
  light.mass_kg = 1782.0;
  EXPECT_NEAR(a.power_w(light), 104202.74 * 1782.0 / 2182.0, 0.05);
}

TEST(LiftCruise, LowAirspeedCapAndNonNegativePower) {
  const LiftCruiseAircraft a;
  // At 3 m/s the wing-borne induced term would be ~1.3 MW: capped at hover power.
  const double hover = a.hover_power_w(2182.0, 300 * kFpm, 1.225);
  EXPECT_NEAR(a.power_w(query(FlightPhase::climb, 3.0, 300 * kFpm)), hover, 1e-6);
  EXPECT_TRUE(std::isfinite(a.power_w(query(FlightPhase::climb_transition, 0.0, 300 * kFpm))));
  // A steep fast descent would need negative power: clamped at 0.
  EXPECT_EQ(a.power_w(query(FlightPhase::descent, 60.0, -30.0)), 0.0);

  LiftCruiseAircraft raw;
  test::configure(raw, map({{"cap_wing_power_at_hover", scalar("false")}}));
  EXPECT_GT(raw.power_w(query(FlightPhase::climb, 3.0, 300 * kFpm)), 1.0e6);
}

TEST(LiftCruise, SpecAndStallSpeed) {
  const LiftCruiseAircraft a;
  const sdk::AircraftSpec s = a.spec();
  EXPECT_EQ(s.empty_mass_kg, 1782.0);
  EXPECT_EQ(s.passenger_mass_kg, 100.0);
  EXPECT_EQ(s.seats, 4);
  EXPECT_NEAR(s.battery_capacity_j, 160 * 3.6e6, 1e-6);
  EXPECT_NEAR(s.reserve_soc, 0.2, 1e-12);
  EXPECT_NEAR(s.cruise_airspeed_mps, 67.056, 1e-9);
  EXPECT_NEAR(a.disk_area_m2(), 47.53813, 1e-5);
  EXPECT_NEAR(a.induced_drag_factor(), 0.0684856, 1e-7);
  EXPECT_NEAR(a.stall_speed_mps(2182.0, 1.225), 42.327, 1e-3);
}

TEST(LiftCruise, EveryParameterIsOverridableWithUnits) {
  LiftCruiseAircraft a;
  test::configure(a, map({{"mtom", scalar("5000 lb")},
                          {"empty_mass", scalar("1800 kg")},
                          {"passenger_mass", scalar("90 kg")},
                          {"seats", scalar("5")},
                          {"disk_loading", scalar("10 lb/ft2")},
                          {"f", scalar("1.05")},
                          {"figure_of_merit", scalar("0.75")},
                          {"cd0", scalar("0.02")},
                          {"wing_area", scalar("150 ft2")},
                          {"cl_max", scalar("1.4")},
                          {"ld_cruise", scalar("17")},
                          {"cruise_ld_factor", scalar("0.9")},
                          {"ld_climb", scalar("15")},
                          {"induced_factor_climb", scalar("1.2")},
                          {"induced_factor_transition", scalar("1.1")},
                          {"eta_hover", scalar("80 %")},
                          {"eta_climb", scalar("0.8")},
                          {"eta_descent", scalar("0.8")},
                          {"eta_cruise", scalar("0.92")},
                          {"battery_capacity", scalar("200 kWh")},
                          {"reserve_soc", scalar("15 %")},
                          {"cruise_airspeed", scalar("120 kt")}}));
  const LiftCruiseParams& p = a.params();
  EXPECT_NEAR(p.mtom_kg, 5000 * 0.45359237, 1e-9);
  EXPECT_EQ(p.seats, 5);
  EXPECT_NEAR(p.disk_loading_kgpm2, 10 * 0.45359237 / (0.3048 * 0.3048), 1e-9);
  EXPECT_NEAR(p.wing_area_m2, 150 * 0.3048 * 0.3048, 1e-9);
  EXPECT_NEAR(p.eta_hover, 0.8, 1e-12);
  EXPECT_NEAR(p.battery_capacity_j, 200 * 3.6e6, 1e-6);
  EXPECT_NEAR(p.reserve_soc, 0.15, 1e-12);
  EXPECT_NEAR(p.cruise_airspeed_mps, 120 * 1852.0 / 3600.0, 1e-9);
  EXPECT_NEAR(p.induced_factor_transition, 1.1, 1e-12);
  const sdk::PowerQuery q = query(FlightPhase::cruise, 60.0, 0.0);
  EXPECT_NEAR(a.power_w(q), 2182.0 * 9.80665 * 60.0 / (0.9 * 17) / 0.92, 1e-6);
}

TEST(LiftCruise, BadParametersAreRejected) {
  LiftCruiseAircraft a;
  EXPECT_THROW(test::configure(a, map({{"eta_cruise", scalar("1.5")}})), sdk::ParamError);
  EXPECT_THROW(test::configure(a, map({{"empty_mass", scalar("2000 kg")}})), sdk::ParamError);
  EXPECT_THROW(test::configure(a, map({{"battery_capacity", scalar("160 mph")}})), sdk::ParamError);
  EXPECT_THROW(test::configure(a, map({{"batery_capacity", scalar("160 kWh")}})), sdk::ParamError);
}

}  // namespace
}  // namespace vertisim::plugins
