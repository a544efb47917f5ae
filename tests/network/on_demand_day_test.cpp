// dispatch.on_demand in the day simulation: trip formation (seats or maximum wait), charging
// first, repositioning, the audit against broken policies and broken state, and a whole
// 24-hour two-vertiport day on the flight engine.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "basic_wind.hpp"
#include "flight/atmosphere.hpp"
#include "geo/great_circle.hpp"
#include "lift_cruise.hpp"
#include "network/day_simulation.hpp"
#include "network/engine_flights.hpp"
#include "network/flight_demand.hpp"
#include "network_test_support.hpp"
#include "on_demand.hpp"

namespace vertisim::network {
namespace {

using plugins::OnDemandDispatch;
using plugins::OnDemandParams;
using sdk::NetworkEventType;
constexpr auto kF = DaySimulation::kFlights;
constexpr auto kP = DaySimulation::kPassengers;

std::vector<double> boarded_times(Rows& rows) {
  std::vector<double> t;
  for (const auto& p : rows.table(kP)) t.push_back(num(p, kP, "boarded_s"));
  std::sort(t.begin(), t.end());
  return t;
}

TEST(OnDemand, FourPassengersFillATripAtOnce) {
  DayInputs in = two_vertiports(1, 0);
  in.passengers = {{0, 0, 1}, {10, 0, 1}, {20, 0, 1}, {30, 0, 1}};
  OnDemandDispatch policy;
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, PhasedFlight{}.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  EXPECT_EQ(boarded_times(rows), (std::vector<double>{30, 30, 30, 30}));
  ASSERT_EQ(rows.table(kF).size(), 1u);
  EXPECT_EQ(num(rows.table(kF)[0], kF, "passengers"), 4.0);
  EXPECT_DOUBLE_EQ(num(rows.table(kF)[0], kF, "departure_s"), 30 + 120 + 30);
  EXPECT_EQ(policy.trips(), 1);
}

TEST(OnDemand, ATripLeavesWhenTheFirstPassengerHasWaitedTheMaximum) {
  DayInputs in = two_vertiports(1, 0);
  in.passengers = {{100, 0, 1}, {250, 0, 1}};
  OnDemandDispatch policy;  // max_wait 5 min
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, PhasedFlight{}.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  EXPECT_EQ(boarded_times(rows), (std::vector<double>{400, 400}));
  EXPECT_DOUBLE_EQ(metric(r, "passengers.wait_s.max"), 300.0);
  EXPECT_DOUBLE_EQ(metric(r, "passengers.wait_s.mean"), (300.0 + 150.0) / 2);
}

// With aircraft to spare, the simulation forms exactly the flights of form_flights().
TEST(OnDemand, WithAmpleFleetTheSimulationFormsTheAggregatedFlights) {
  DayInputs in = two_vertiports(40, 40);  // more than either side's trips in the two hours
  in.network.vertiports[0].parking_pads = 80;
  in.network.vertiports[1].parking_pads = 80;
  in.horizon_s = 2 * 3600.0;
  in.passengers = poisson_two_way(2000, in.horizon_s, 5);  // busy: many full trips
  OnDemandDispatch policy(OnDemandParams{240.0, 1.0, 0.0, 1, true, 0.0});
  FlatCharger charger(315e3);
  PhasedFlight flight;
  for (auto& d : flight.duration_s) d /= 10;  // short hops: aircraft come back quickly
  for (auto& e : flight.energy_kwh) e /= 10;
  Rows rows;
  DaySimulation day(in, policy, charger, flight.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  const auto formed = form_flights(in.passengers, 2, 4, 240.0);
  std::vector<double> expected;
  for (const auto& f : formed)
    for (int k = 0; k < f.passengers; ++k) expected.push_back(f.formed_s);
  std::sort(expected.begin(), expected.end());
  const auto got = boarded_times(rows);
  ASSERT_EQ(got.size(), expected.size());
  int mismatches = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    if (std::abs(got[k] - expected[k]) > 1e-3 && mismatches++ < 5)
      ADD_FAILURE() << k << ": boarded " << got[k] << ", formed " << expected[k];
  }
  EXPECT_EQ(metric(r, "flights.flown"), static_cast<double>(formed.size()));
}

TEST(OnDemand, AnAircraftThatLacksEnergyChargesFirst) {
  DayInputs in = two_vertiports(1, 0);
  in.fleet.initial_soc = 0.5;  // needs 0.40625 + 0.2
  in.passengers = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  OnDemandDispatch policy;
  FlatCharger charger(kCapacity / 1000.0);  // 500 s to full
  Rows rows;
  DaySimulation day(in, policy, charger, PhasedFlight{}.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  EXPECT_EQ(boarded_times(rows), (std::vector<double>{500, 500, 500, 500}));
  EXPECT_EQ(policy.charges(), 2);  // before the trip at A, and at B after landing
  EXPECT_EQ(metric(r, "dispatch.rejected_commands"), 0.0);
}

TEST(OnDemand, RepositionsWhenOneSideRunsDry) {
  DayInputs in = two_vertiports(2, 0);
  // Two trips A -> B use both aircraft; then a passenger waits at A: one flies back empty.
  in.passengers = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 1}, {4000, 0, 1}};
  OnDemandDispatch policy;
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, PhasedFlight{}.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  EXPECT_EQ(metric(r, "passengers.delivered"), 6.0);
  EXPECT_EQ(policy.repositionings(), 1);
  EXPECT_EQ(metric(r, "flights.repositioning"), 1.0);
  EXPECT_EQ(metric(r, "flights.empty"), 1.0);
  int empty_from_b = 0;
  for (const auto& f : rows.table(kF))
    if (str(f, kF, "origin") == "B" && num(f, kF, "passengers") == 0) ++empty_from_b;
  EXPECT_EQ(empty_from_b, 1);
}

TEST(OnDemand, ReadsItsParameters) {
  sdk::ParamNode node = sdk::ParamNode::make_map();
  node.set("max_wait", sdk::ParamNode::make_scalar("3 min"));
  node.set("charge_to", sdk::ParamNode::make_scalar("90 %"));
  node.set("top_up_below", sdk::ParamNode::make_scalar("0.5"));
  node.set("keep_ready", sdk::ParamNode::make_scalar("2"));
  node.set("reposition", sdk::ParamNode::make_scalar("false"));
  const sdk::Params params(node, "plugins.dispatch.params");
  const sdk::ScenarioInfo info;
  OnDemandDispatch policy;
  policy.configure(sdk::PluginContext{params, sdk::Log{}, info, "plugins.dispatch", 1});
  EXPECT_DOUBLE_EQ(policy.params().max_wait_s, 180.0);
  EXPECT_DOUBLE_EQ(policy.params().charge_to, 0.9);
  EXPECT_DOUBLE_EQ(policy.params().top_up_below, 0.5);
  EXPECT_EQ(policy.params().keep_ready, 2);
  EXPECT_FALSE(policy.params().reposition);
  sdk::ParamNode bad = sdk::ParamNode::make_map();
  bad.set("top_up_below", sdk::ParamNode::make_scalar("95 %"));
  bad.set("charge_to", sdk::ParamNode::make_scalar("90 %"));
  const sdk::Params bad_params(bad, "plugins.dispatch.params");
  EXPECT_THROW(
      policy.configure(sdk::PluginContext{bad_params, sdk::Log{}, info, "plugins.dispatch", 1}),
      sdk::ParamError);
}

// ---------------------------------------------------------------- audit

// A policy that tries every impossible thing: all of it is rejected, nothing breaks.
TEST(Audit, ImpossibleCommandsAreRejectedAndTheStateStaysConsistent) {
  DayInputs in = two_vertiports(2, 1);
  in.passengers = poisson_two_way(200, in.horizon_s, 3);
  int attempts = 0;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        for (int a = -1; a <= v.aircraft_count(); ++a) {
          ++attempts;
          c.fly({a, 1 - std::max(0, v.aircraft(a).vertiport), 4});  // idle ones do fly
          c.fly({a, 2, 1});
          c.fly({a, v.aircraft(a).vertiport, 1});
          c.charge({a, 2.0});
          c.charge({a, -1.0});
          c.fly({a, 0, -3});
        }
        // In the past: runs now (from a wakeup it would run at the next tick, every tick).
        if (e.type != NetworkEventType::wakeup) c.wake_at(-100.0);
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, PhasedFlight{}.calculator());
  const DayResult r = day.run();
  EXPECT_GT(attempts, 100);
  EXPECT_GT(metric(r, "dispatch.rejected_commands"), 500.0);
  EXPECT_TRUE(r.audit.passed) << r.audit.failures.front();
}

// A policy that sends an aircraft where no pad will ever be free. With ground delay (the
// default) it never leaves A: held on its pad to the end. Without, it holds at the fix until its
// battery is empty (A, its only alternate, is out of reach by then); the host cannot refuse the
// command (the pad might have been freed). Running empty is a recorded safety event, not a
// broken state: the audit passes and no SoC below zero is settled.
TEST(Audit, PolicyThatStrandsAnAircraftAtAFullVertiportIsASafetyEventNotAFailedAudit) {
  for (const bool ground_delay : {true, false}) {
    DayInputs in = two_vertiports(1, 1);
    in.network.vertiports[1].parking_pads = 1;
    in.network.vertiports[1].chargers = 1;
    in.operations.ground_delay = ground_delay;
    ScriptedPolicy policy(
        [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
          if (e.type == NetworkEventType::start) c.fly({0, 1, 0});
        });
    FlatCharger charger(315e3);
    DaySimulation day(in, policy, charger, PhasedFlight{}.calculator());
    const DayResult r = day.run();
    EXPECT_TRUE(r.audit.passed) << r.audit.failures.front();
    EXPECT_EQ(metric(r, "safety.energy_exhausted"), ground_delay ? 0.0 : 1.0);
    EXPECT_EQ(metric(r, "flights.started"), ground_delay ? 0.0 : 1.0);
    EXPECT_EQ(metric(r, "aircraft.soc_below_zero"), 0.0);
    EXPECT_EQ(metric(r, "aircraft.min_soc"), ground_delay ? 1.0 : 0.0);
  }
}

// Breaking the state from inside (test peer) during a run: the audit names what broke. `act`
// runs once, at the first event of type `trigger` at or after `at_s`, before the policy reacts.
DayResult run_with_sabotage(const std::function<void(DaySimulation&)>& act,
                            NetworkEventType trigger, double at_s) {
  DayInputs in = two_vertiports(2, 2);
  in.passengers = poisson_two_way(300, in.horizon_s, 9);
  OnDemandDispatch inner;
  DaySimulation* target = nullptr;
  bool done = false;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) c.wake_at(at_s);
        if (!done && e.type == trigger && v.now_s() >= at_s) {
          act(*target);
          done = true;
        }
        inner.on_event(e, v, c);
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, PhasedFlight{}.calculator());
  target = &day;
  DayResult r = day.run();
  EXPECT_TRUE(done);
  return r;
}

TEST(Audit, CatchesALostPassenger) {
  const DayResult clean =
      run_with_sabotage([](DaySimulation&) {}, NetworkEventType::passenger_arrived, 0.0);
  ASSERT_TRUE(clean.audit.passed) << clean.audit.failures.front();
  bool dropped = false;
  const DayResult r = run_with_sabotage(
      [&](DaySimulation& d) { dropped = DaySimulationTestPeer::drop_waiting_passenger(d); },
      NetworkEventType::passenger_arrived, 0.0);  // the one who just arrived waits
  ASSERT_TRUE(dropped);
  EXPECT_FALSE(r.audit.passed);
  EXPECT_TRUE(mentions(r.audit, "passengers not conserved")) << r.audit.failures.front();
}

TEST(Audit, CatchesALeakedCharger) {
  const DayResult r =
      run_with_sabotage([](DaySimulation& d) { DaySimulationTestPeer::leak_charger(d, 0); },
                        NetworkEventType::wakeup, 600.0);
  EXPECT_FALSE(r.audit.passed);
  EXPECT_TRUE(mentions(r.audit, "chargers at A")) << r.audit.failures.front();
}

TEST(Audit, CatchesAPadHeldByNobodyAndANegativeSoc) {
  DayInputs in = two_vertiports(2, 0);
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent&, const sdk::NetworkView&, sdk::CommandSink&) {});
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, PhasedFlight{}.calculator());
  ASSERT_TRUE(day.run().audit.passed);
  DaySimulationTestPeer::forget_pad(day, 1);
  DaySimulationTestPeer::drain(day, 0);
  const AuditResult r = DaySimulationTestPeer::audit(day);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(mentions(r, "aircraft 1 is idle at A without a pad there"));
  EXPECT_TRUE(mentions(r, "parking pads at A: 2 in use but 1 held"));
  EXPECT_TRUE(mentions(r, "below zero"));
}

// ---------------------------------------------------------------- the flight engine

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMile = 1609.344;

struct EngineFixture {
  plugins::ConstantWind wind{25.5 * kMile / 3600.0, 226.0 * kDeg};
  plugins::LiftCruiseAircraft aircraft;
  flight::ProfileSpec profile;
  DayInputs inputs;

  explicit EngineFixture(double miles = 80.0, int fleet_per_side = 12) {
    profile.close_altitude_budget();
    const sdk::GeoPoint a{36.587, -121.843};
    const sdk::GeoPoint b = geo::destination(a, 13.0 * kDeg, miles * kMile);
    inputs.network.vertiports = {{"A", "Monterey", a, 1, 12, 12}, {"B", "B", b, 1, 12, 12}};
    inputs.aircraft = aircraft.spec();
    inputs.fleet.aircraft_per_vertiport = {fleet_per_side, fleet_per_side};
    inputs.horizon_s = 86400.0;
  }
};

TEST(EngineFlights, LegsComeFromTheFlightEngineAndHoldingHovers) {
  EngineFixture fx;
  EngineFlights flights(fx.inputs.network, fx.profile, fx.wind, fx.aircraft);
  const FlightLeg a = flights.leg(0, 1, 4, 3600.0);
  const FlightLeg b = flights.leg(0, 1, 4, 3659.0);  // same minute: cached
  EXPECT_EQ(flights.engine_runs(), 1u);
  EXPECT_EQ(flights.cache_hits(), 1u);
  EXPECT_EQ(a.energy_j, b.energy_j);
  double t = 0, e = 0;
  for (std::size_t k = 0; k < kPhases; ++k) {
    t += a.phase_duration_s[k];
    e += a.phase_energy_j[k];
  }
  EXPECT_NEAR(t, a.duration_s, 1e-6);
  EXPECT_NEAR(e, a.energy_j, 1e-3);
  EXPECT_NEAR(a.route_distance_m(), 80.0 * kMile, 1.0);
  EXPECT_LT(flights.leg(0, 1, 0, 3600.0).energy_j, a.energy_j);  // passenger mass counts
  // Tailwind A -> B (wind from 226°, course 13°): less energy than B -> A.
  EXPECT_LT(a.energy_j, flights.leg(1, 0, 4, 3600.0).energy_j);
  const double rho = flight::isa_density(fx.profile.hover_fix_agl_m());
  EXPECT_NEAR(flights.hold_power_w(1, 2, 0.0), fx.aircraft.hover_power_w(1782.0 + 200.0, 0.0, rho),
              1e-6);
}

// The paper's case: 24 h, two vertiports 80 miles apart, ADD 500, wind 25.5 mph from 226°,
// 24 aircraft, on-demand dispatch. Every passenger is served, with plausible figures.
TEST(NetworkDay, TwentyFourHoursAdd500ServesEveryPassenger) {
  EngineFixture fx;
  fx.inputs.passengers = poisson_two_way(500, fx.inputs.horizon_s, 2019);
  EngineFlights flights(fx.inputs.network, fx.profile, fx.wind, fx.aircraft);
  OnDemandDispatch policy;
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(fx.inputs, policy, charger, flights.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  const double arrived = metric(r, "passengers.arrived");
  EXPECT_NEAR(arrived, 1000.0, 100.0);
  EXPECT_EQ(metric(r, "passengers.delivered"), arrived);
  EXPECT_EQ(metric(r, "passengers.unserved"), 0.0);
  EXPECT_EQ(metric(r, "aircraft.reserve_violations"), 0.0);
  EXPECT_GE(metric(r, "aircraft.min_soc"), 0.2 - 1e-9);
  EXPECT_EQ(metric(r, "dispatch.rejected_commands"), 0.0);
  EXPECT_GT(metric(r, "flights.load_factor"), 0.4);
  EXPECT_LE(metric(r, "flights.load_factor"), 1.0);
  EXPECT_LE(metric(r, "passengers.wait_s.p50"), 300.0 + 1e-9);
  EXPECT_LT(metric(r, "passengers.wait_s.p95"), 1800.0);
  // 80 miles at ~150 mph plus taxi, boarding and deboarding: roughly 40–50 minutes door to door.
  EXPECT_GT(metric(r, "passengers.trip_s.p50"), 35 * 60.0);
  EXPECT_LT(metric(r, "passengers.trip_s.p50"), 60 * 60.0);
  const double per_flight = metric(r, "energy.per_flight_kwh.mean");
  EXPECT_GT(per_flight, 55.0);
  EXPECT_LT(per_flight, 85.0);
  EXPECT_GT(metric(r, "energy.phase.cruise_kwh"), metric(r, "energy.phase.climb_kwh"));
  EXPECT_GT(metric(r, "aircraft.utilization"), 0.1);
  EXPECT_LT(metric(r, "aircraft.utilization"), 0.9);
  EXPECT_GT(metric(r, "charging.sessions"), metric(r, "flights.flown") * 0.5);
  EXPECT_NEAR(metric(r, "energy.charged_kwh"), metric(r, "energy.flight_kwh") - 0.0,
              metric(r, "energy.flight_kwh") * 0.35);
  // The tables add up.
  EXPECT_EQ(rows.table(kP).size(), static_cast<std::size_t>(arrived));
  EXPECT_EQ(rows.table(kF).size(), static_cast<std::size_t>(metric(r, "flights.flown")));
  double energy = 0;
  for (const auto& f : rows.table(kF)) {
    double phases = 0;
    for (const char* c :
         {"hover_climb_kwh", "climb_transition_kwh", "climb_kwh", "cruise_kwh", "descent_kwh",
          "descent_transition_kwh", "hover_descent_kwh", "hold_kwh", "airspace_delay_kwh"})
      phases += num(f, kF, c);
    EXPECT_NEAR(phases, num(f, kF, "energy_kwh"), 1e-9);
    energy += num(f, kF, "energy_kwh");
  }
  EXPECT_NEAR(energy, metric(r, "energy.flight_kwh"), 1e-6);
}

TEST(NetworkDay, SameSeedGivesIdenticalRecordsOnTheEngine) {
  auto once = [] {
    EngineFixture fx(60.0, 6);
    fx.inputs.passengers = poisson_two_way(300, fx.inputs.horizon_s, 77);
    EngineFlights flights(fx.inputs.network, fx.profile, fx.wind, fx.aircraft);
    OnDemandDispatch policy;
    FlatCharger charger(315e3);
    Rows rows;
    DaySimulation day(fx.inputs, policy, charger, flights.calculator(), &rows);
    const DayResult r = day.run();
    EXPECT_TRUE(r.audit.passed);
    return rows.tables;
  };
  const auto a = once();
  EXPECT_GT(a.at(kF).size(), 100u);
  EXPECT_EQ(a, once());
}

}  // namespace
}  // namespace vertisim::network
