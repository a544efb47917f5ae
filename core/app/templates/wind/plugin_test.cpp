// Unit test of @NAME@: configured as the host configures it
// (vertisim/sdk/testing.hpp), then
// asked for the wind.
#include <gtest/gtest.h>

#include <cmath>

#include "@MODEL@.hpp"
#include "vertisim/sdk/testing.hpp"

namespace {

namespace sdk = vertisim::sdk;
namespace kit = vertisim::sdk::testing;
using @MODEL@_plugin::@CLASS@;

TEST(@CLASS@, BlowsFromTheGivenDirection) {
  @CLASS@ model;
  kit::configure(model, kit::params({{"speed", "10 m/s"}, {"from", "90 deg"}}));
  const sdk::WindVector w = model.wind({});  // from the east: the air moves west
  EXPECT_NEAR(w.east, -10.0, 1e-9);
  EXPECT_NEAR(w.north, 0.0, 1e-9);
}

TEST(@CLASS@, RejectsBadParams) {
  @CLASS@ model;
  EXPECT_THROW(kit::configure(model, kit::params({{"speed", "-3 mph"}})), sdk::ParamError);
  EXPECT_THROW(kit::configure(model, kit::params({{"sped", "3 mph"}})), sdk::ParamError);
}

}  // namespace
