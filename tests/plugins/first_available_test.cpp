#include "first_available.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "plugin_test_support.hpp"
#include "vertisim/sdk/testing.hpp"

namespace vertisim::plugins {
namespace {

using sdk::AircraftState;
using test::configure;
using test::params_map;

constexpr int A = 0;
constexpr int B = 1;

// The SDK test kit's fake: vertiports A and B with one charger each; every flight uses 30 % SoC;
// accepted commands change the aircraft's state as the host would.
using sdk::testing::FakeNetwork;

const sdk::NetworkEvent kArrival{sdk::NetworkEventType::passenger_arrived, 600.0, -1, A, B};

FirstAvailableDispatch policy(sdk::ParamNode params = params_map(), sdk::Log log = {}) {
  FirstAvailableDispatch p;
  configure(p, params, 1, log);
  return p;
}

TEST(FirstAvailableDispatch, FliesAWaitingPassenger) {
  FakeNetwork net;
  net.add_aircraft(A, 0.9);
  net.add_aircraft(B, 0.9);
  net.waiting[A][B] = 1;
  auto p = policy();
  p.on_event(kArrival, net, net);
  ASSERT_EQ(net.flights.size(), 1u);
  EXPECT_EQ(net.flights[0].aircraft, 0);
  EXPECT_EQ(net.flights[0].destination, B);
  EXPECT_EQ(net.flights[0].max_passengers, 1);
  EXPECT_TRUE(net.charges.empty());
  EXPECT_EQ(p.rejected_commands(), 0);
}

TEST(FirstAvailableDispatch, BoardsAtMostOneAircraftLoadAndPicksTheFullest) {
  FakeNetwork net;
  net.add_aircraft(A, 0.7);
  net.add_aircraft(A, 0.95);
  net.waiting[A][B] = 6;
  auto p = policy();
  p.on_event(kArrival, net, net);
  ASSERT_EQ(net.flights.size(), 1u);
  EXPECT_EQ(net.flights[0].aircraft, 1);
  EXPECT_EQ(net.flights[0].max_passengers, 4);  // the seats
}

TEST(FirstAvailableDispatch, ChargesAnAircraftThatLacksEnergy) {
  FakeNetwork net;
  net.add_aircraft(A, 0.45);  // needs 0.3 + 0.2 reserve
  net.add_aircraft(B, 0.9);
  net.waiting[A][B] = 2;
  auto p = policy();
  p.on_event(kArrival, net, net);
  EXPECT_TRUE(net.flights.empty());  // no repositioning: an aircraft is at A
  ASSERT_EQ(net.charges.size(), 1u);
  EXPECT_EQ(net.charges[0].aircraft, 0);
  EXPECT_DOUBLE_EQ(net.charges[0].target_soc, 1.0);
}

TEST(FirstAvailableDispatch, ChargesOnlyWhereAChargerIsFree) {
  FakeNetwork net;
  net.add_aircraft(A, 0.45);
  net.chargers[A] = 0;
  net.waiting[A][B] = 2;
  auto p = policy();
  p.on_event(kArrival, net, net);
  EXPECT_TRUE(net.flights.empty());
  EXPECT_TRUE(net.charges.empty());
}

TEST(FirstAvailableDispatch, RepositionsWhenTheOriginHasNoAircraft) {
  FakeNetwork net;
  net.add_aircraft(B, 0.7);
  net.add_aircraft(B, 0.9);
  net.waiting[A][B] = 1;
  auto p = policy();
  p.on_event(kArrival, net, net);
  ASSERT_EQ(net.flights.size(), 1u);
  EXPECT_EQ(net.flights[0].aircraft, 1);  // the one with the most SoC
  EXPECT_EQ(net.flights[0].destination, A);
  EXPECT_EQ(net.flights[0].max_passengers, 0);

  // The next event: an aircraft is now bound for A, so nothing more is sent.
  p.on_event(kArrival, net, net);
  EXPECT_EQ(net.flights.size(), 1u);
}

TEST(FirstAvailableDispatch, TopsUpIdleAircraftBelowTheThreshold) {
  FakeNetwork net;
  net.add_aircraft(A, 0.55);
  net.add_aircraft(B, 0.65);
  auto p = policy();
  p.on_event({sdk::NetworkEventType::start, 0.0, -1, -1, -1}, net, net);
  EXPECT_TRUE(net.flights.empty());
  ASSERT_EQ(net.charges.size(), 1u);
  EXPECT_EQ(net.charges[0].aircraft, 0);

  FakeNetwork other;
  other.add_aircraft(A, 0.75);
  auto q = policy(params_map({{"top_up_below", "80 %"}, {"charge_to", "0.9"}}));
  q.on_event({sdk::NetworkEventType::start, 0.0, -1, -1, -1}, other, other);
  ASSERT_EQ(other.charges.size(), 1u);
  EXPECT_DOUBLE_EQ(other.charges[0].target_soc, 0.9);
}

TEST(FirstAvailableDispatch, LogsARejectedCommandAndDoesNotRetryIt) {
  std::vector<std::string> messages;
  const sdk::Log log(
      [](void* context, sdk::LogLevel level, std::string_view message) {
        if (level == sdk::LogLevel::debug)
          static_cast<std::vector<std::string>*>(context)->emplace_back(message);
      },
      &messages, sdk::LogLevel::debug);
  FakeNetwork net;
  net.add_aircraft(A, 0.9);
  net.waiting[A][B] = 1;
  net.reject_reason = "FATO closed";
  auto p = policy(params_map(), log);
  p.on_event(kArrival, net, net);
  EXPECT_EQ(net.flights.size(), 1u);  // one attempt, no retry, no fallback command
  EXPECT_TRUE(net.charges.empty());
  EXPECT_EQ(p.rejected_commands(), 1);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find("aircraft 0"), std::string::npos) << messages[0];
  EXPECT_NE(messages[0].find("FATO closed"), std::string::npos) << messages[0];

  // The next event tries once more.
  p.on_event(kArrival, net, net);
  EXPECT_EQ(net.flights.size(), 2u);
  EXPECT_EQ(p.rejected_commands(), 2);
}

TEST(FirstAvailableDispatch, RejectsInconsistentParams) {
  FirstAvailableDispatch p;
  EXPECT_THROW(configure(p, params_map({{"top_up_below", "90 %"}, {"charge_to", "80 %"}})),
               sdk::ParamError);
  EXPECT_THROW(configure(p, params_map({{"charge_to", "120 %"}})), sdk::ParamError);
  EXPECT_THROW(configure(p, params_map({{"charge_too", "1"}})), sdk::ParamError);
}

}  // namespace
}  // namespace vertisim::plugins
