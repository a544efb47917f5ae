#include "constant_rate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

using test::configure;
using test::params_map;

constexpr double kCapacity = 160.0 * 3.6e6;  // 160 kWh

TEST(ConstantRateCharger, DefaultIs315KilowattsIntoTheBattery) {
  ConstantRateCharger charger;
  configure(charger, params_map());
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.0, kCapacity), 315e3);
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.99, kCapacity), 315e3);
  EXPECT_DOUBLE_EQ(charger.battery_power_w(1.0, kCapacity), 0.0);
  EXPECT_NEAR(charger.time_to_charge_s(0.0, 1.0, kCapacity), 1828.5714285714287, 1e-9);
  EXPECT_NEAR(charger.time_to_charge_s(0.2, 0.8, kCapacity), 0.6 * 1828.5714285714287, 1e-9);
}

TEST(ConstantRateCharger, PowerAndEfficiencyFromParams) {
  ConstantRateCharger charger;
  configure(charger, params_map({{"power", "150"}, {"efficiency", "80 %"}}));  // plain: kW
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.5, kCapacity), 120e3);
  configure(charger, params_map({{"power", "0.5 MW"}, {"efficiency", "1"}}));
  EXPECT_DOUBLE_EQ(charger.battery_power_w(0.5, kCapacity), 500e3);
}

TEST(ConstantRateCharger, TimeAndSocAreInverse) {
  ConstantRateCharger charger;
  configure(charger, params_map());
  for (double a : {0.0, 0.1, 0.2, 0.55, 0.9}) {
    for (double b : {0.2, 0.6, 0.8, 0.95, 1.0}) {
      if (b < a) continue;
      const double t = charger.time_to_charge_s(a, b, kCapacity);
      EXPECT_NEAR(charger.soc_after(a, t, kCapacity), b, 1e-12) << a << " -> " << b;
      // Energy balance: battery power x time = energy added.
      EXPECT_NEAR(charger.battery_power_w(a, kCapacity) * t, (b - a) * kCapacity, 1e-3);
    }
  }
}

TEST(ConstantRateCharger, ClampsToTheUnitInterval) {
  ConstantRateCharger charger;
  configure(charger, params_map());
  EXPECT_DOUBLE_EQ(charger.soc_after(0.5, 1e6, kCapacity), 1.0);
  EXPECT_DOUBLE_EQ(charger.soc_after(0.5, INFINITY, kCapacity), 1.0);
  EXPECT_DOUBLE_EQ(charger.soc_after(-0.2, 0.0, kCapacity), 0.0);
  EXPECT_DOUBLE_EQ(charger.soc_after(1.3, 10.0, kCapacity), 1.0);
  EXPECT_DOUBLE_EQ(charger.soc_after(0.4, -10.0, kCapacity), 0.4);
  EXPECT_DOUBLE_EQ(charger.time_to_charge_s(-1.0, 2.0, kCapacity),
                   charger.time_to_charge_s(0.0, 1.0, kCapacity));
  EXPECT_DOUBLE_EQ(charger.battery_power_w(1.5, kCapacity), 0.0);
}

TEST(ConstantRateCharger, ChargingBackwardsTakesNoTime) {
  ConstantRateCharger charger;
  configure(charger, params_map());
  EXPECT_EQ(charger.time_to_charge_s(0.8, 0.3, kCapacity), 0.0);
  EXPECT_EQ(charger.time_to_charge_s(0.5, 0.5, kCapacity), 0.0);
}

TEST(ConstantRateCharger, RejectsBadInput) {
  ConstantRateCharger charger;
  EXPECT_THROW(configure(charger, params_map({{"power", "0 kW"}})), sdk::ParamError);
  EXPECT_THROW(configure(charger, params_map({{"power", "350 kWh"}})), sdk::ParamError);
  EXPECT_THROW(configure(charger, params_map({{"efficiency", "0"}})), sdk::ParamError);
  EXPECT_THROW(configure(charger, params_map({{"efficiency", "1.2"}})), sdk::ParamError);
  configure(charger, params_map());
  EXPECT_THROW(charger.time_to_charge_s(0.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(charger.soc_after(NAN, 10.0, kCapacity), std::invalid_argument);
}

}  // namespace
}  // namespace vertisim::plugins
