// Unit test of @NAME@ on the SDK test kit (vertisim/sdk/testing.hpp): FakeNetwork
// is the NetworkView and the CommandSink, and records every command the policy gives.
#include <gtest/gtest.h>

#include "@MODEL@.hpp"
#include "vertisim/sdk/testing.hpp"

namespace {

namespace sdk = vertisim::sdk;
namespace kit = vertisim::sdk::testing;
using @MODEL@_plugin::@CLASS@;

constexpr int A = 0;
constexpr int B = 1;

TEST(@CLASS@, FliesWaitingPassengers) {
  kit::FakeNetwork net;  // vertiports A and B, one charger each; every flight uses 30 % SoC
  net.add_aircraft(A, 0.9);
  net.set_waiting(A, B, 6);
  @CLASS@ policy;
  kit::configure(policy);
  policy.on_event(kit::passenger_arrived(A, B), net, net);
  ASSERT_EQ(net.flights.size(), 1u);
  EXPECT_EQ(net.flights[0].aircraft, 0);
  EXPECT_EQ(net.flights[0].destination, B);
  EXPECT_EQ(net.flights[0].max_passengers, 4);  // the seats
  EXPECT_TRUE(net.charges.empty());
}

TEST(@CLASS@, WaitsForMorePassengersUntilMaxWait) {
  kit::FakeNetwork net;  // now_s() is 600 s
  net.add_aircraft(A, 0.9);
  net.set_waiting(A, B, 1);
  net.waiting_since_s = 500.0;  // the passenger has waited 100 s of the 5 min
  @CLASS@ policy;
  kit::configure(policy);
  policy.on_event(kit::passenger_arrived(A, B), net, net);
  EXPECT_TRUE(net.flights.empty());
  ASSERT_EQ(net.wakeups.size(), 1u);
  EXPECT_DOUBLE_EQ(net.wakeups[0], 800.0);

  net.now_s_ = 800.0;  // the wakeup: the trip leaves with one passenger
  policy.on_event(kit::wakeup(800.0), net, net);
  ASSERT_EQ(net.flights.size(), 1u);
  EXPECT_EQ(net.flights[0].max_passengers, 1);
}

TEST(@CLASS@, ChargesAnAircraftThatLacksTheEnergy) {
  kit::FakeNetwork net;
  net.add_aircraft(A, 0.45);  // 0.45 - 0.3 is below the 20 % reserve
  net.set_waiting(A, B, 1);
  @CLASS@ policy;
  kit::configure(policy, kit::params({{"charge_to", "90 %"}}));
  policy.on_event(kit::passenger_arrived(A, B), net, net);
  EXPECT_TRUE(net.flights.empty());
  ASSERT_EQ(net.charges.size(), 1u);
  EXPECT_DOUBLE_EQ(net.charges[0].target_soc, 0.9);
}

TEST(@CLASS@, NeverFliesWhereNoPadIsLeft) {
  kit::FakeNetwork net;  // 4 parking pads per vertiport
  net.add_aircraft(A, 0.9);
  for (int i = 0; i < 4; ++i) net.add_aircraft(B, 0.9, sdk::AircraftState::charging);
  net.set_waiting(A, B, 4);
  @CLASS@ policy;
  kit::configure(policy);
  policy.on_event(kit::passenger_arrived(A, B), net, net);
  EXPECT_TRUE(net.flights.empty());
}

TEST(@CLASS@, RejectsUnknownParams) {
  @CLASS@ policy;
  EXPECT_THROW(kit::configure(policy, kit::params({{"charge_too", "90 %"}})), sdk::ParamError);
}

}  // namespace
