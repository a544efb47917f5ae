// Unit test of @NAME@: configured as the host configures it
// (vertisim/sdk/testing.hpp), then
// asked for charging times.
#include <gtest/gtest.h>

#include <cmath>

#include "@MODEL@.hpp"
#include "vertisim/sdk/testing.hpp"

namespace {

namespace sdk = vertisim::sdk;
namespace kit = vertisim::sdk::testing;
using @MODEL@_plugin::@CLASS@;

constexpr double kCapacity = 160 * 3.6e6;  // 160 kWh in J

TEST(@CLASS@, ChargesAtConstantPower) {
  @CLASS@ model;
  kit::configure(model, kit::params({{"power", "100 kW"}, {"efficiency", "1"}}));
  EXPECT_DOUBLE_EQ(model.battery_power_w(0.5, kCapacity), 100e3);
  EXPECT_NEAR(model.time_to_charge_s(0.2, 0.7, kCapacity), 0.5 * kCapacity / 100e3, 1e-6);
  EXPECT_TRUE(std::isinf(model.time_to_charge_s(0.2, 1.1, kCapacity)));
}

TEST(@CLASS@, TheThreeViewsAgree) {
  @CLASS@ model;
  kit::configure(model);
  const double t = model.time_to_charge_s(0.3, 0.8, kCapacity);
  EXPECT_NEAR(model.soc_after(0.3, t, kCapacity), 0.8, 1e-12);
  EXPECT_DOUBLE_EQ(model.soc_after(0.9, 1e9, kCapacity), 1.0);
}

TEST(@CLASS@, RejectsBadParams) {
  @CLASS@ model;
  EXPECT_THROW(kit::configure(model, kit::params({{"power", "0 kW"}})), sdk::ParamError);
}

}  // namespace
