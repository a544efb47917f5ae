// The operations that keep an aircraft from flying itself empty (network/arrival_safety.cpp):
// ground delay before airborne hold (and the pad exchange of two full vertiports), the host's
// dispatch-time check of the expected hold, minimum-energy priority, diversion, and energy
// exhaustion as a recorded safety event that ends the aircraft's day, not the run.
//
// The test flight (PhasedFlight) uses 65 kWh of 160 kWh (0.40625 of capacity) in 1920 s; an
// aircraft lifting off full reaches the fix with 1 - 63.75 / 160 = 0.6015625 and holds at
// `hold_w` (400 kW by default: 1 / 1440 of capacity per second).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "network/day_simulation.hpp"
#include "network_test_support.hpp"

namespace vertisim::network {
namespace {

using sdk::NetworkEventType;
constexpr auto kF = DaySimulation::kFlights;
constexpr auto kE = DaySimulation::kEvents;

constexpr double kAtFix = 1.0 - 63.75 / 160.0;  // SoC at the fix after a flight from full

// Events of one type, in time order.
std::vector<std::vector<sdk::Value>> events(Rows& rows, const std::string& type) {
  std::vector<std::vector<sdk::Value>> out;
  for (const auto& r : rows.table(kE))
    if (str(r, kE, "event") == type) out.push_back(r);
  return out;
}

DayResult run_day(DayInputs in, ScriptedPolicy& policy, Rows& rows,
                  const PhasedFlight& flight = {}) {
  FlatCharger charger(315e3);
  DaySimulation day(std::move(in), policy, charger, flight.calculator(), &rows);
  DayResult r = day.run();
  EXPECT_TRUE(r.audit.passed) << (r.audit.passed ? "" : r.audit.failures.front());
  return r;
}

// B's one pad is taken by aircraft 1. Aircraft 0, commanded to B at 0 s, stays on its pad at A
// (ground delay) instead of holding in the air, until aircraft 1 is commanded away at 2000 s: the
// recheck of 2000 s runs before that command (state changes before policy wakeups), so it is
// released at 2010 s, lifts off at 2040 s and lands without a hold.
TEST(EnergySafety, GroundDelayKeepsADepartureOnItsPadUntilTheDestinationHasAPadInSight) {
  DayInputs in = two_vertiports(1, 1);
  in.network.vertiports[1].parking_pads = 1;
  in.network.vertiports[1].chargers = 1;
  in.operations.max_ground_delay_s = 3600.0;
  std::vector<sdk::AircraftState> seen;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
          c.wake_at(1000.0);
          c.wake_at(2000.0);
        }
        if (e.type != NetworkEventType::wakeup) return;
        if (v.now_s() < 1500.0) {
          seen.push_back(v.aircraft(0).state);
          EXPECT_EQ(v.aircraft(0).vertiport, 0);
        } else {
          EXPECT_TRUE(c.fly({1, 0, 0}).accepted);
        }
      });
  Rows rows;
  const DayResult r = run_day(in, policy, rows);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], sdk::AircraftState::departing);
  EXPECT_EQ(metric(r, "operations.ground_delays"), 1.0);
  EXPECT_DOUBLE_EQ(metric(r, "operations.ground_delay_s"), 2010.0);
  EXPECT_EQ(metric(r, "operations.ground_delays_released_at_limit"), 0.0);
  EXPECT_EQ(metric(r, "holding.count"), 0.0);
  EXPECT_EQ(metric(r, "flights.flown"), 2.0);
  ASSERT_EQ(events(rows, "ground_delay").size(), 1u);
  for (const auto& f : rows.table(kF)) {
    if (num(f, kF, "aircraft") == 0.0) EXPECT_DOUBLE_EQ(num(f, kF, "departure_s"), 2040.0);
  }
}

// Both vertiports full (one pad each, one aircraft each), each aircraft commanded to the other:
// without a rule they would wait on each other for ever. The second command sees the first
// aircraft held on the ground for its own origin and counts its pad as freeing (the exchange):
// it is released at once, and the first at its next recheck, 10 s later.
TEST(EnergySafety, TwoFullVertiportsExchangeTheirPadsInsteadOfWaitingOnEachOther) {
  DayInputs in = two_vertiports(1, 1);
  for (auto& v : in.network.vertiports) v.parking_pads = 1, v.chargers = 1;
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type != NetworkEventType::start) return;
        EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
        EXPECT_TRUE(c.fly({1, 0, 0}).accepted);
      });
  Rows rows;
  const DayResult r = run_day(in, policy, rows);
  EXPECT_EQ(metric(r, "flights.flown"), 2.0);
  EXPECT_EQ(metric(r, "operations.ground_delays"), 1.0);
  EXPECT_DOUBLE_EQ(metric(r, "operations.ground_delay_s"), 10.0);
  EXPECT_EQ(metric(r, "operations.ground_delays_released_at_limit"), 0.0);
  EXPECT_EQ(metric(r, "holding.count"), 0.0);
}

// A destination whose pad never frees: after operations.max_ground_delay the departure is
// released anyway and holds; with nowhere to divert to (A is out of reach at the reserve), it
// declares minimum energy at reserve + 5 %, then runs empty at the fix: a safety event. The
// aircraft leaves the day with its passengers, the run completes and its audit passes, and no
// SoC below zero is ever settled.
TEST(EnergySafety, AnAircraftThatRunsEmptyHoldingIsASafetyEventAndTheRunCompletes) {
  DayInputs in = two_vertiports(1, 1);
  in.network.vertiports[1].parking_pads = 1;
  in.network.vertiports[1].chargers = 1;
  in.operations.max_ground_delay_s = 600.0;
  in.passengers = {{0.0, 0, 1}, {0.0, 0, 1}};
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) EXPECT_TRUE(c.wake_at(1.0).accepted);
        if (e.type == NetworkEventType::wakeup) EXPECT_TRUE(c.fly({0, 1, 4}).accepted);
      });
  Rows rows;
  const DayResult r = run_day(in, policy, rows);
  EXPECT_EQ(metric(r, "operations.ground_delays_released_at_limit"), 1.0);
  EXPECT_DOUBLE_EQ(metric(r, "operations.ground_delay_s"), 600.0);
  EXPECT_EQ(metric(r, "safety.energy_exhausted"), 1.0);
  EXPECT_EQ(metric(r, "operations.min_energy_priorities"), 1.0);
  EXPECT_EQ(metric(r, "operations.diversions"), 0.0);
  EXPECT_EQ(metric(r, "aircraft.soc_below_zero"), 0.0);
  EXPECT_GE(metric(r, "aircraft.min_soc"), 0.0);
  EXPECT_EQ(metric(r, "passengers.on_board_at_end"), 2.0);
  EXPECT_GT(metric(r, "aircraft.share.out_of_service"), 0.0);
  // Boarding 120 s, ground delay 600 s, taxi 30 s, 1850 s from lift-off to the fix; then the
  // whole SoC at the fix at 400 kW (1440 s per unit of capacity).
  const auto exhausted = events(rows, "energy_exhausted");
  ASSERT_EQ(exhausted.size(), 1u);
  const double fix = 1.0 + 120.0 + 600.0 + 30.0 + 1850.0;
  EXPECT_NEAR(num(exhausted[0], kE, "time_s"), fix + kAtFix * 1440.0, 1e-3);
  const auto priority = events(rows, "minimum_energy");
  ASSERT_EQ(priority.size(), 1u);
  EXPECT_NEAR(num(priority[0], kE, "time_s"), fix + (kAtFix - 0.25) * 1440.0, 1e-3);
}

// The same hold with a diversion margin of 30 %: at SoC 0.5, still without a pad, the aircraft
// diverts to A (its own pad there is free; 0.5 - 0.3984 stays above zero), lands there below the
// reserve (counted as a reserve intrusion), and is idle at A.
TEST(EnergySafety, AHolderWithoutAPadDivertsToAReachableVertiportWithAPad) {
  DayInputs in = two_vertiports(1, 1);
  in.network.vertiports[1].parking_pads = 1;
  in.network.vertiports[1].chargers = 1;
  in.operations.ground_delay = false;
  in.operations.min_energy_margin = 0.35;
  in.operations.diversion_margin = 0.3;
  int at_a = -1;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
        if (e.type == NetworkEventType::aircraft_idle && e.aircraft == 0) at_a = e.vertiport;
        (void)v;
      });
  Rows rows;
  const DayResult r = run_day(in, policy, rows);
  EXPECT_EQ(metric(r, "operations.diversions"), 1.0);
  EXPECT_EQ(metric(r, "safety.energy_exhausted"), 0.0);
  EXPECT_EQ(metric(r, "safety.reserve_intrusions"), 1.0);
  EXPECT_EQ(at_a, 0);
  const auto diversion = events(rows, "diversion");
  ASSERT_EQ(diversion.size(), 1u);
  EXPECT_NEAR(num(diversion[0], kE, "time_s"), 1880.0 + (kAtFix - 0.5) * 1440.0, 1e-3);
  EXPECT_NEAR(metric(r, "safety.min_landing_soc"), 0.5 - 63.75 / 160.0, 1e-9);
}

// Two holders at B, whose one pad frees at 3030 s: aircraft 0 arrived first with more energy;
// aircraft 1, arriving later near the reserve, declares minimum energy and gets the pad first.
TEST(EnergySafety, AMinimumEnergyHolderGetsThePadAheadOfEarlierHoldersWithMoreEnergy) {
  DayInputs in = two_vertiports(0, 0);
  in.network.vertiports[1].parking_pads = 1;
  in.network.vertiports[1].chargers = 1;
  in.operations.ground_delay = false;
  in.fleet.aircraft = std::vector<FleetPlacement::Aircraft>{{0, 1.0}, {0, 0.66}, {1, 1.0}};
  PhasedFlight flight;
  flight.hold_w = 40e3;
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
          c.wake_at(100.0);
          c.wake_at(3000.0);
        }
        if (e.type != NetworkEventType::wakeup) return;
        if (e.time_s < 200.0)
          EXPECT_TRUE(c.fly({1, 1, 0}).accepted);
        else
          EXPECT_TRUE(c.fly({2, 0, 0}).accepted);
      });
  Rows rows;
  const DayResult r = run_day(in, policy, rows, flight);
  // Aircraft 1 declares at SoC 0.25, 0.0116 / (1 / 14400) = 167 s after its fix at 1980 s
  // (aircraft 0 only much later, still holding).
  const auto priority = events(rows, "minimum_energy");
  ASSERT_GE(priority.size(), 1u);
  EXPECT_EQ(num(priority[0], kE, "aircraft"), 1.0);
  EXPECT_NEAR(num(priority[0], kE, "time_s"), 1980.0 + (0.66 - 63.75 / 160.0 - 0.25) * 14400.0,
              1e-3);
  // The first landing at B is aircraft 1's, right after aircraft 2's take-off and separation.
  double first_b = 1e9;
  int first = -1;
  for (const auto& f : rows.table(kF)) {
    if (str(f, kF, "destination") == "B" && num(f, kF, "landing_s") < first_b)
      first_b = num(f, kF, "landing_s"), first = static_cast<int>(num(f, kF, "aircraft"));
  }
  EXPECT_EQ(first, 1);
  EXPECT_DOUBLE_EQ(first_b, 3070.0);
}

// The host refuses a flight whose energy plus the hold expected at the destination (one holder
// there: a landing of 10 s plus 30 s of separation at 400 kW) would end below the reserve, and
// says why; without the holder the same flight is accepted.
TEST(EnergySafety, TheHostRefusesAFlightThatTheExpectedHoldWouldTakeBelowTheReserve) {
  for (const bool with_holder : {true, false}) {
    DayInputs in = two_vertiports(0, 0);
    in.network.vertiports[1].parking_pads = 1;
    in.network.vertiports[1].chargers = 1;
    in.operations.ground_delay = false;
    in.fleet.aircraft = std::vector<FleetPlacement::Aircraft>{{0, 1.0}, {0, 0.61}, {1, 1.0}};
    sdk::CommandResult refused;
    ScriptedPolicy policy(
        [&](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
          if (e.type == NetworkEventType::start) {
            if (with_holder) EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
            c.wake_at(1900.0);
          }
          if (e.type == NetworkEventType::wakeup) refused = c.fly({1, 1, 0});
        });
    Rows rows;
    const DayResult r = run_day(in, policy, rows);
    EXPECT_EQ(refused.accepted, !with_holder);
    EXPECT_EQ(metric(r, "operations.expected_hold_refusals"), with_holder ? 1.0 : 0.0);
    if (with_holder) {
      EXPECT_NE(refused.reason.find("expected hold at B (40 s, 1 holding)"), std::string::npos)
          << refused.reason;
    }
  }
}

}  // namespace
}  // namespace vertisim::network
