// Unit test of @NAME@: configured as the host configures it
// (vertisim/sdk/testing.hpp), then
// asked for its spec and power.
#include <gtest/gtest.h>

#include "@MODEL@.hpp"
#include "vertisim/sdk/testing.hpp"

namespace {

namespace sdk = vertisim::sdk;
namespace kit = vertisim::sdk::testing;
using @MODEL@_plugin::@CLASS@;

TEST(@CLASS@, ReadsItsSpecInSiUnits) {
  @CLASS@ model;
  kit::configure(model, kit::params({{"battery", "100 kWh"}, {"seats", "6"}}));
  EXPECT_DOUBLE_EQ(model.spec().battery_capacity_j, 100 * 3.6e6);
  EXPECT_EQ(model.spec().seats, 6);
  EXPECT_DOUBLE_EQ(model.spec().reserve_soc, 0.2);
}

TEST(@CLASS@, DrawsThePowerOfThePhase) {
  @CLASS@ model;
  kit::configure(model);
  sdk::PowerQuery q;
  q.phase = sdk::FlightPhase::hover_climb;
  EXPECT_DOUBLE_EQ(model.power_w(q), 500e3);
  q.phase = sdk::FlightPhase::cruise;
  EXPECT_DOUBLE_EQ(model.power_w(q), 150e3);
}

TEST(@CLASS@, RejectsBadParams) {
  @CLASS@ model;
  EXPECT_THROW(kit::configure(model, kit::params({{"battery", "0 kWh"}})), sdk::ParamError);
  EXPECT_THROW(kit::configure(model, kit::params({{"reserve_soc", "100 %"}})), sdk::ParamError);
}

}  // namespace
