// The SDK test kit (vertisim/sdk/testing.hpp) on a tiny dispatch policy, as a plugin author
// would use it: configure the policy as the host does, hand it the fake network, read back the
// commands it gave.
#include "vertisim/sdk/testing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

namespace sdk = vertisim::sdk;
namespace kit = vertisim::sdk::testing;

// Flies every waiting passenger pair with an idle aircraft at the origin that has the energy
// (flight plus reserve); charges an idle aircraft below `charge_below` where a charger is free.
class TinyPolicy final : public sdk::DispatchPolicy {
 public:
  void configure(const sdk::PluginContext& c) override {
    charge_below_ = c.params.fraction("charge_below", 0.6);
  }
  void on_event(const sdk::NetworkEvent&, const sdk::NetworkView& view,
                sdk::CommandSink& commands) override {
    const int n = static_cast<int>(view.network().vertiports.size());
    for (int id = 0; id < view.aircraft_count(); ++id) {
      const sdk::AircraftStatus a = view.aircraft(id);
      if (a.state != sdk::AircraftState::idle) continue;
      bool flew = false;
      for (int to = 0; to < n && !flew; ++to) {
        const int waiting = to == a.vertiport ? 0 : view.waiting_passengers(a.vertiport, to);
        if (waiting == 0) continue;
        const auto e = view.estimate_flight(a.vertiport, to, waiting, view.now_s());
        if (a.soc - e.soc_used < view.aircraft_spec().reserve_soc) continue;
        flew = static_cast<bool>(commands.fly({id, to, view.aircraft_spec().seats}));
      }
      if (!flew && a.soc < charge_below_ && view.free_chargers(a.vertiport) > 0)
        commands.charge({id, 1.0});
    }
  }

 private:
  double charge_below_ = 0.6;
};

TEST(TestingKit, FakeNetworkRecordsFlightsAndBoardsPassengers) {
  kit::FakeNetwork net;  // A and B, one charger each, every flight 30 % SoC
  net.add_aircraft(0, 0.9);
  net.set_waiting(0, 1, 6);
  TinyPolicy policy;
  kit::configure(policy);
  policy.on_event(kit::passenger_arrived(0, 1), net, net);
  ASSERT_EQ(net.flights.size(), 1u);
  EXPECT_EQ(net.flights[0].aircraft, 0);
  EXPECT_EQ(net.flights[0].destination, 1);
  EXPECT_EQ(net.fleet[0].state, sdk::AircraftState::flying);
  EXPECT_EQ(net.fleet[0].passengers, 4);  // the seats
  EXPECT_EQ(net.waiting_passengers(0, 1), 2);
  EXPECT_TRUE(net.charges.empty());
}

TEST(TestingKit, ChargesOnlyWhereAChargerIsFree) {
  kit::FakeNetwork net;
  net.add_aircraft(0, 0.4);
  net.add_aircraft(0, 0.5);
  TinyPolicy policy;
  kit::configure(policy, kit::params({{"charge_below", "60 %"}}));
  policy.on_event(kit::start(), net, net);
  ASSERT_EQ(net.charges.size(), 1u);  // A has one charger
  EXPECT_EQ(net.charges[0].aircraft, 0);
  EXPECT_EQ(net.free_chargers(0), 0);
  EXPECT_EQ(net.fleet[1].state, sdk::AircraftState::idle);
}

TEST(TestingKit, RejectedCommandsChangeNothing) {
  kit::FakeNetwork net;
  net.add_aircraft(0, 0.9);
  net.set_waiting(0, 1, 1);
  net.reject_reason = "FATO closed";
  TinyPolicy policy;
  kit::configure(policy);
  policy.on_event(kit::passenger_arrived(0, 1), net, net);
  EXPECT_EQ(net.flights.size(), 1u);  // recorded, though rejected
  EXPECT_EQ(net.fleet[0].state, sdk::AircraftState::idle);
  EXPECT_EQ(net.waiting_passengers(0, 1), 1);
}

// wake_at answers as the host does outside a wakeup: the tick it runs at, never before now.
TEST(TestingKit, WakeAtAnswersTheTickTheWakeupRunsAt) {
  kit::FakeNetwork net;  // now 600 s
  EXPECT_EQ(net.wake_at(900.0004).time_s, 900.0);
  EXPECT_EQ(net.wake_at(900.0006).time_s, 900.001);
  EXPECT_EQ(net.wake_at(12.0).time_s, 600.0);
  const sdk::WakeupResult refused = net.wake_at(NAN);
  EXPECT_FALSE(refused.accepted);
  EXPECT_TRUE(std::isnan(refused.time_s));
  EXPECT_EQ(net.wakeups.size(), 4u);  // every request is recorded
}

TEST(TestingKit, FlightEstimateCanDependOnTheRoute) {
  kit::FakeNetwork net(kit::network({"A", "B", "C"}));  // two chargers each
  net.estimate = [](int, int to, int, double) {
    return sdk::FlightEstimate{900.0, 0.0, to == 2 ? 0.75 : 0.1};
  };
  net.add_aircraft(0, 0.9);
  net.set_waiting(0, 2, 1);  // C is too far for 90 % SoC with the 20 % reserve
  net.set_waiting(0, 1, 1);
  TinyPolicy policy;
  kit::configure(policy);
  policy.on_event(kit::passenger_arrived(0, 2), net, net);
  ASSERT_EQ(net.flights.size(), 1u);
  EXPECT_EQ(net.flights[0].destination, 1);
  EXPECT_TRUE(std::isnan(net.longest_waiting_since_s(1, 0)));
  EXPECT_DOUBLE_EQ(net.charge_time_s(0.5, 1.0), 900.0);
}

TEST(TestingKit, ConfigureRejectsUnknownKeysAndCapturesLogs) {
  TinyPolicy policy;
  EXPECT_THROW(kit::configure(policy, kit::params({{"charge_belwo", "50 %"}})), sdk::ParamError);
  std::vector<std::string> lines;
  const sdk::Log log = kit::capture_log(lines);
  log.info("hello");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "hello");
}

}  // namespace
