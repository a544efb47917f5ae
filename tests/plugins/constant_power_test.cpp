#include "constant_power.hpp"

#include <gtest/gtest.h>

#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

using sdk::FlightPhase;
using test::configure;
using test::params_map;

double power(const ConstantPowerAircraft& model, FlightPhase phase) {
  sdk::PowerQuery query;
  query.phase = phase;
  query.mass_kg = 2182.0;
  query.true_airspeed_mps = 60.0;
  return model.power_w(query);
}

TEST(ConstantPowerAircraft, DefaultsAreAFourSeatLiftCruiseEvtol) {
  ConstantPowerAircraft model;
  configure(model, params_map());
  const sdk::AircraftSpec spec = model.spec();
  EXPECT_DOUBLE_EQ(spec.empty_mass_kg, 1782.0);
  EXPECT_DOUBLE_EQ(spec.passenger_mass_kg, 100.0);
  EXPECT_EQ(spec.seats, 4);
  EXPECT_DOUBLE_EQ(spec.battery_capacity_j, 160.0 * 3.6e6);
  EXPECT_DOUBLE_EQ(spec.reserve_soc, 0.2);
  EXPECT_NEAR(spec.cruise_airspeed_mps, 150.0 * 1609.344 / 3600.0, 1e-12);

  EXPECT_DOUBLE_EQ(power(model, FlightPhase::hover_climb), 500e3);
  EXPECT_DOUBLE_EQ(power(model, FlightPhase::climb), 350e3);
  EXPECT_DOUBLE_EQ(power(model, FlightPhase::cruise), 150e3);
}

TEST(ConstantPowerAircraft, PhaseGroupsShareTheirPower) {
  ConstantPowerAircraft model;
  configure(model, params_map({{"hover_power", "600 kW"},
                               {"climb_power", "0.4 MW"},
                               {"cruise_power", "120"}}));  // plain number: kW
  for (auto phase : {FlightPhase::hover_climb, FlightPhase::hover_descent, FlightPhase::hold})
    EXPECT_DOUBLE_EQ(power(model, phase), 600e3) << sdk::to_string(phase);
  for (auto phase : {FlightPhase::climb_transition, FlightPhase::climb, FlightPhase::descent,
                     FlightPhase::descent_transition})
    EXPECT_DOUBLE_EQ(power(model, phase), 400e3) << sdk::to_string(phase);
  EXPECT_DOUBLE_EQ(power(model, FlightPhase::cruise), 120e3);
}

TEST(ConstantPowerAircraft, PowerIgnoresMassSpeedAndDensity) {
  ConstantPowerAircraft model;
  configure(model, params_map());
  sdk::PowerQuery query;
  query.phase = FlightPhase::cruise;
  const double base = model.power_w(query);
  query.mass_kg = 5000.0;
  query.true_airspeed_mps = 90.0;
  query.vertical_speed_mps = -3.0;
  query.air_density_kgpm3 = 0.9;
  EXPECT_DOUBLE_EQ(model.power_w(query), base);
}

TEST(ConstantPowerAircraft, SpecFromParamsWithUnits) {
  ConstantPowerAircraft model;
  configure(model, params_map({{"empty_mass", "4000 lb"},
                               {"passenger_mass", "90 kg"},
                               {"seats", "6"},
                               {"battery_capacity", "200 kWh"},
                               {"reserve_soc", "15 %"},
                               {"cruise_airspeed", "120 kt"}}));
  const sdk::AircraftSpec spec = model.spec();
  EXPECT_NEAR(spec.empty_mass_kg, 4000 * 0.45359237, 1e-9);
  EXPECT_DOUBLE_EQ(spec.passenger_mass_kg, 90.0);
  EXPECT_EQ(spec.seats, 6);
  EXPECT_DOUBLE_EQ(spec.battery_capacity_j, 200 * 3.6e6);
  EXPECT_DOUBLE_EQ(spec.reserve_soc, 0.15);
  EXPECT_NEAR(spec.cruise_airspeed_mps, 120 * 1852.0 / 3600.0, 1e-12);

  configure(model, params_map({{"reserve_soc", "0.25"}, {"cruise_airspeed", "60"}}));
  EXPECT_DOUBLE_EQ(model.spec().reserve_soc, 0.25);
  EXPECT_NEAR(model.spec().cruise_airspeed_mps, 60 * 1609.344 / 3600.0, 1e-12);  // plain: mph
}

TEST(ConstantPowerAircraft, RejectsBadValuesWithTheKeyPath) {
  const auto error_of = [](sdk::ParamNode node) -> std::string {
    ConstantPowerAircraft model;
    try {
      configure(model, node);
    } catch (const sdk::ParamError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(
      error_of(params_map({{"cruise_power", "150 kWh"}})).find("plugins.test.params.cruise_power"),
      std::string::npos);
  EXPECT_NE(error_of(params_map({{"hover_power", "-5 kW"}})).find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of(params_map({{"empty_mass", "0 kg"}})).find("greater than zero"),
            std::string::npos);
  EXPECT_NE(error_of(params_map({{"battery_capacity", "0 kWh"}})).find("battery_capacity"),
            std::string::npos);
  EXPECT_NE(error_of(params_map({{"seats", "0"}})).find("seats"), std::string::npos);
  EXPECT_NE(error_of(params_map({{"reserve_soc", "100 %"}})).find("below 100 %"),
            std::string::npos);
  // A key the plugin does not read fails the host's check, with a suggestion.
  EXPECT_NE(error_of(params_map({{"cruise_pwer", "150 kW"}})).find("did you mean 'cruise_power'?"),
            std::string::npos);
}

}  // namespace
}  // namespace vertisim::plugins
