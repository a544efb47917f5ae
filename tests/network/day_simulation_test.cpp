// DaySimulation with scripted policies: hand-computed times of the state machine, FATO
// separation and holding, pads, chargers, airspace, command validation, records, determinism.

#include "network/day_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "kernel/time.hpp"
#include "network_test_support.hpp"
#include "plugin/catalog.hpp"
#include "plugin/guarded_models.hpp"

namespace vertisim::network {
namespace {

using sdk::NetworkEventType;
constexpr auto kF = DaySimulation::kFlights;
constexpr auto kP = DaySimulation::kPassengers;
constexpr auto kC = DaySimulation::kCharges;
constexpr auto kT = DaySimulation::kTrajectory;

// 30 minutes and 30 % of the battery for every flight (the whole flight counts as cruise).
sdk::FlightEstimate half_hour(int, int, int, double) {
  return {1800.0, 0.3 * kCapacity, 0.3};
}

TEST(DaySimulation, OneAircraftOnePassengerHasHandComputedTimes) {
  DayInputs in = two_vertiports(1, 0);
  in.passengers = {{100.0, 0, 1}};
  const PhasedFlight flight;  // 1860 s, 65 kWh
  std::vector<sdk::FlightEstimate> estimates;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::passenger_arrived) {
          estimates.push_back(v.estimate_flight(0, 1, 1, v.now_s()));
          EXPECT_TRUE(c.fly({0, 1, 4}).accepted);
        }
      });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, flight.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();

  // Gate to gate: taxi out 30 + flight 1860 + taxi in 40.
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_DOUBLE_EQ(estimates[0].duration_s, 1930.0);
  EXPECT_NEAR(estimates[0].energy_j, 65.0 * kKwh, 1e-6);

  // Arrives 100 s and boards at once; boarding 120 s -> 220; taxi out 30 s -> 250; the FATO is
  // free: hover climb 250..260; en route 1900 s -> approach fix at 2100; pad and FATO free: hover
  // descent 2100..2110 (touchdown); taxi in 40 s -> 2150; deboarding 120 s -> 2270.
  ASSERT_EQ(rows.table(kP).size(), 1u);
  const auto& p = rows.table(kP)[0];
  EXPECT_DOUBLE_EQ(num(p, kP, "arrival_s"), 100.0);
  EXPECT_DOUBLE_EQ(num(p, kP, "boarded_s"), 100.0);
  EXPECT_DOUBLE_EQ(num(p, kP, "departed_s"), 250.0);
  EXPECT_DOUBLE_EQ(num(p, kP, "landed_s"), 2110.0);
  EXPECT_DOUBLE_EQ(num(p, kP, "delivered_s"), 2270.0);
  EXPECT_DOUBLE_EQ(num(p, kP, "wait_s"), 0.0);
  EXPECT_DOUBLE_EQ(num(p, kP, "boarding_s"), 150.0);
  EXPECT_DOUBLE_EQ(num(p, kP, "flight_s"), 1860.0);
  EXPECT_DOUBLE_EQ(num(p, kP, "trip_s"), 2170.0);

  ASSERT_EQ(rows.table(kF).size(), 1u);
  const auto& f = rows.table(kF)[0];
  EXPECT_DOUBLE_EQ(num(f, kF, "command_s"), 100.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "departure_s"), 250.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "fix_s"), 2100.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "landing_s"), 2100.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "arrival_s"), 2110.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "hold_s"), 0.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "airspace_delay_s"), 0.0);
  EXPECT_NEAR(num(f, kF, "energy_kwh"), 65.0, 1e-9);
  EXPECT_NEAR(num(f, kF, "hover_climb_kwh"), 1.25, 1e-12);
  EXPECT_NEAR(num(f, kF, "cruise_kwh"), 43.4, 1e-12);
  EXPECT_NEAR(num(f, kF, "hover_descent_kwh"), 1.25, 1e-12);
  EXPECT_NEAR(num(f, kF, "soc_arrival"), 1.0 - 65.0 / 160.0, 1e-12);
  EXPECT_EQ(num(f, kF, "passengers"), 1.0);
  EXPECT_EQ(num(f, kF, "repositioning"), 0.0);

  // The aircraft's states in the trajectory table, with times.
  std::vector<std::pair<std::string, double>> states;
  for (const auto& row : rows.table(kT))
    states.emplace_back(str(row, kT, "state"), num(row, kT, "time_s"));
  const std::vector<std::pair<std::string, double>> expected = {
      {"boarding", 100}, {"taxi_out", 220},         {"departure_queue", 250},
      {"takeoff", 250},  {"climb_transition", 260}, {"climb", 320},
      {"cruise", 440},   {"descent", 1940},         {"descent_transition", 2040},
      {"landing", 2100}, {"taxi_in", 2110},         {"deboarding", 2150},
      {"idle", 2270}};
  EXPECT_EQ(states, expected);
  // Altitude at the start of cruise is the climb's top; SoC there is after the climb energy.
  const auto& cruise = rows.table(kT)[6];
  EXPECT_NEAR(num(cruise, kT, "altitude_m"), 15.24 + 91.44 + 335.28, 1e-9);
  EXPECT_NEAR(num(cruise, kT, "soc"), 1.0 - (1.25 + 5.5 + 7.0) / 160.0, 1e-12);

  EXPECT_EQ(metric(r, "passengers.delivered"), 1.0);
  EXPECT_EQ(metric(r, "flights.flown"), 1.0);
  EXPECT_DOUBLE_EQ(metric(r, "passengers.trip_s.max"), 2170.0);
  EXPECT_DOUBLE_EQ(metric(r, "flights.load_factor"), 0.25);
  EXPECT_NEAR(metric(r, "energy.phase.cruise_kwh"), 43.4, 1e-9);
  // Shares of the fleet's time add up to one.
  double shares = 0;
  for (const auto& m : r.summary.metrics)
    if (m.name.rfind("aircraft.share.", 0) == 0) shares += m.value;
  EXPECT_NEAR(shares, 1.0, 1e-12);
}

TEST(DaySimulation, SocSeenByPoliciesDropsPhaseByPhaseDuringTheFlight) {
  DayInputs in = two_vertiports(1, 0);
  const PhasedFlight flight;
  std::map<double, double> soc;  // time -> SoC seen
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          EXPECT_TRUE(c.fly({0, 1, 0}).accepted);  // lifts off at 30 s (no boarding, taxi 30 s)
          for (double t : {30.0, 40.0, 100.0, 220.0, 970.0, 1770.0, 1950.0}) c.wake_at(t);
        }
        if (e.type == NetworkEventType::wakeup) soc[v.now_s()] = v.aircraft(0).soc;
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, flight.calculator());
  ASSERT_TRUE(day.run().audit.passed);
  const auto after = [](double kwh) { return 1.0 - kwh / 160.0; };
  EXPECT_NEAR(soc[30.0], 1.0, 1e-12);                              // lift-off
  EXPECT_NEAR(soc[40.0], after(1.25), 1e-12);                      // end of hover climb
  EXPECT_NEAR(soc[100.0], after(1.25 + 5.5), 1e-12);               // end of climb transition
  EXPECT_NEAR(soc[220.0], after(1.25 + 5.5 + 7.0), 1e-12);         // top of climb
  EXPECT_NEAR(soc[970.0], after(13.75 + 43.4 / 2), 1e-12);         // half the cruise
  EXPECT_NEAR(soc[1770.0], after(13.75 + 43.4 + 1.6 / 2), 1e-12);  // half the descent
  EXPECT_NEAR(soc[1950.0], after(65.0), 1e-12);                    // parked at B
}

TEST(DaySimulation, InvalidCommandsAreRejectedWithAReasonAndCounted) {
  DayInputs in = two_vertiports(1, 0);
  in.network.vertiports[1].chargers = 0;
  std::vector<std::string> reasons;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          reasons.push_back(c.fly({7, 1, 0}).reason);     // unknown aircraft
          reasons.push_back(c.fly({0, 5, 0}).reason);     // unknown vertiport
          reasons.push_back(c.fly({0, 0, 0}).reason);     // already there
          reasons.push_back(c.fly({0, 1, 9}).reason);     // too many seats
          reasons.push_back(c.charge({0, 0.5}).reason);   // target below SoC
          reasons.push_back(c.charge({-1, 1.0}).reason);  // unknown aircraft
          EXPECT_TRUE(c.fly({0, 1, 0}).accepted);         // a repositioning flight
          reasons.push_back(c.fly({0, 1, 0}).reason);     // busy now
          reasons.push_back(c.charge({0, 1.0}).reason);   // busy now
          c.wake_at(NAN);                                 // refused and counted
        }
        if (e.type == NetworkEventType::aircraft_idle) {
          reasons.push_back(c.charge({0, 1.0}).reason);  // B has no charger
        }
      });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, half_hour, &rows);
  const DayResult r = day.run();
  ASSERT_EQ(reasons.size(), 9u);
  EXPECT_NE(reasons[0].find("unknown aircraft 7"), std::string::npos);
  EXPECT_NE(reasons[1].find("unknown destination"), std::string::npos);
  EXPECT_NE(reasons[2].find("already there"), std::string::npos);
  EXPECT_NE(reasons[3].find("max_passengers 9"), std::string::npos);
  EXPECT_NE(reasons[4].find("target SoC"), std::string::npos);
  EXPECT_NE(reasons[5].find("unknown aircraft -1"), std::string::npos);
  EXPECT_NE(reasons[6].find("is departing (taxi_out), not idle"), std::string::npos) << reasons[6];
  EXPECT_NE(reasons[7].find("not idle"), std::string::npos);
  EXPECT_NE(reasons[8].find("has no charger"), std::string::npos);
  EXPECT_EQ(metric(r, "dispatch.rejected_commands"), 10.0);
  EXPECT_EQ(metric(r, "flights.repositioning"), 1.0);
  EXPECT_EQ(metric(r, "flights.empty"), 1.0);
  int logged = 0;
  for (const auto& row : rows.table(DaySimulation::kEvents))
    if (std::get<std::string>(row[1]) == "rejected") ++logged;
  EXPECT_EQ(logged, 10);
  EXPECT_TRUE(r.audit.passed);
}

TEST(DaySimulation, FlightThatWouldBreakTheReserveIsRefusedAndChargingRestoresIt) {
  DayInputs in = two_vertiports(1, 0);
  in.fleet.initial_soc = 0.45;  // 0.45 - 0.3 < 0.2
  in.passengers = {{0.0, 0, 1}};
  std::vector<bool> accepted;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::passenger_arrived) {
          accepted.push_back(c.fly({0, 1, 4}).accepted);
          EXPECT_TRUE(c.charge({0, 1.0}).accepted);
        }
        if (e.type == NetworkEventType::charge_finished) {
          EXPECT_NEAR(v.aircraft(0).soc, 1.0, 1e-12);
          accepted.push_back(c.fly({0, 1, 4}).accepted);
        }
      });
  FlatCharger charger(kCapacity / 1000.0);  // 1000 s for a full charge
  DaySimulation day(in, policy, charger, half_hour);
  const DayResult r = day.run();
  ASSERT_EQ(accepted.size(), 2u);
  EXPECT_FALSE(accepted[0]);
  EXPECT_TRUE(accepted[1]);
  EXPECT_EQ(metric(r, "passengers.delivered"), 1.0);
  EXPECT_EQ(metric(r, "charging.sessions"), 1.0);
  EXPECT_NEAR(metric(r, "energy.charged_kwh"), 0.55 * 160, 1e-9);
  EXPECT_EQ(metric(r, "aircraft.reserve_violations"), 0.0);
  EXPECT_DOUBLE_EQ(metric(r, "passengers.wait_s.max"), 550.0);  // 0.55 of 1000 s
}

TEST(DaySimulation, ChargerQueueServesAircraftInTurn) {
  DayInputs in = two_vertiports(3, 0);
  in.network.vertiports[0].chargers = 1;
  in.fleet.initial_soc = 0.5;
  std::vector<double> finished_at;
  std::vector<sdk::AircraftState> states;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          for (int a = 0; a < 3; ++a) EXPECT_TRUE(c.charge({a, 1.0}).accepted);
          EXPECT_EQ(v.free_chargers(0), 0);
          for (int a = 0; a < 3; ++a) states.push_back(v.aircraft(a).state);
        }
        if (e.type == NetworkEventType::charge_finished) finished_at.push_back(v.now_s());
      });
  FlatCharger charger(kCapacity / 1000.0);  // 500 s from 50 % to 100 %
  Rows rows;
  DaySimulation day(in, policy, charger, half_hour, &rows);
  const DayResult r = day.run();
  EXPECT_EQ(finished_at, (std::vector<double>{500.0, 1000.0, 1500.0}));
  EXPECT_EQ(states, std::vector<sdk::AircraftState>(3, sdk::AircraftState::charging));
  ASSERT_EQ(rows.table(kC).size(), 3u);
  EXPECT_DOUBLE_EQ(num(rows.table(kC)[2], kC, "wait_s"), 1000.0);
  EXPECT_DOUBLE_EQ(num(rows.table(kC)[2], kC, "start_s"), 1000.0);
  EXPECT_DOUBLE_EQ(metric(r, "charging.mean_wait_s"), 500.0);
  EXPECT_TRUE(r.audit.passed);
}

// Two aircraft take off together from a two-FATO vertiport (airspace separation off) and reach
// B's approach fix together. B has one FATO: the first lands (hover descent 10 s) and the FATO
// stays blocked for the 30 s separation, so the second holds exactly 10 + 30 s at the fix and
// pays hold power for it.
TEST(DaySimulation, FatoSeparationMakesTheSecondArrivalHold) {
  DayInputs in = two_vertiports(2, 0);
  in.network.vertiports[0].fato_pads = 2;
  in.airspace.enabled = false;
  PhasedFlight flight;
  flight.hold_w = 360e3;
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
          EXPECT_TRUE(c.fly({1, 1, 0}).accepted);
        }
      });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, flight.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  ASSERT_EQ(rows.table(kF).size(), 2u);
  const auto& first = rows.table(kF)[0];
  const auto& second = rows.table(kF)[1];
  EXPECT_DOUBLE_EQ(num(first, kF, "departure_s"), 30.0);
  EXPECT_DOUBLE_EQ(num(second, kF, "departure_s"), 30.0);
  EXPECT_DOUBLE_EQ(num(first, kF, "fix_s"), 1880.0);
  EXPECT_DOUBLE_EQ(num(second, kF, "fix_s"), 1880.0);
  EXPECT_DOUBLE_EQ(num(first, kF, "hold_s"), 0.0);
  EXPECT_DOUBLE_EQ(num(second, kF, "hold_s"), 40.0);
  EXPECT_DOUBLE_EQ(num(second, kF, "landing_s"), 1920.0);
  EXPECT_DOUBLE_EQ(num(second, kF, "arrival_s"), 1930.0);
  const double hold_kwh = 360e3 * 40.0 / kKwh;  // 4 kWh
  EXPECT_NEAR(num(second, kF, "hold_kwh"), hold_kwh, 1e-12);
  EXPECT_NEAR(num(second, kF, "energy_kwh"), 65.0 + hold_kwh, 1e-9);
  EXPECT_NEAR(num(first, kF, "soc_arrival") - num(second, kF, "soc_arrival"), hold_kwh / 160.0,
              1e-12);
  EXPECT_EQ(metric(r, "holding.count"), 1.0);
  EXPECT_DOUBLE_EQ(metric(r, "holding.total_s"), 40.0);
  EXPECT_NEAR(metric(r, "energy.phase.hold_kwh"), hold_kwh, 1e-12);
  EXPECT_EQ(metric(r, "vertiport.B.holds"), 1.0);
  EXPECT_EQ(metric(r, "aircraft.share.holding") > 0.0, true);
}

// With no movement time (hover descent 0 s) the second arrival holds exactly the separation.
TEST(DaySimulation, WithInstantLandingsTheHoldIsExactlyTheSeparation) {
  DayInputs in = two_vertiports(2, 0);
  in.network.vertiports[0].fato_pads = 2;
  in.airspace.enabled = false;
  in.layouts = {VertiportLayout{30.0, 30.0, 40.0}, VertiportLayout{75.0, 30.0, 40.0}};
  PhasedFlight flight;
  flight.duration_s[flight::phase_index(flight::FlightPhase::hover_descent)] = 0.0;
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          c.fly({0, 1, 0});
          c.fly({1, 1, 0});
        }
      });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, flight.calculator(), &rows);
  ASSERT_TRUE(day.run().audit.passed);
  EXPECT_DOUBLE_EQ(num(rows.table(kF)[1], kF, "hold_s"), 75.0);
}

// One FATO at A: two aircraft commanded at once queue for it; the second takes off after the
// first's hover climb (10 s) and the separation (30 s).
TEST(DaySimulation, FatoSeparationQueuesDepartures) {
  DayInputs in = two_vertiports(2, 0);
  PhasedFlight flight;
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          c.fly({0, 1, 0});
          c.fly({1, 1, 0});
          c.wake_at(35.0);
        }
        if (e.type == NetworkEventType::wakeup) {
          EXPECT_EQ(v.aircraft(1).state, sdk::AircraftState::departing);  // still at the FATO
          EXPECT_EQ(v.aircraft(1).vertiport, 0);
        }
      });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, flight.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  EXPECT_DOUBLE_EQ(num(rows.table(kF)[0], kF, "departure_s"), 30.0);
  EXPECT_DOUBLE_EQ(num(rows.table(kF)[1], kF, "departure_s"), 70.0);
  EXPECT_DOUBLE_EQ(metric(r, "vertiport.A.fato_mean_wait_s"), 20.0);  // (0 + 40) / 2
  // Lift-offs 40 s apart: no airspace conflict (a cruise mile takes 24 s), no hold at B either
  // (B's FATO is free again 40 s after the first landing).
  EXPECT_DOUBLE_EQ(num(rows.table(kF)[1], kF, "airspace_delay_s"), 0.0);
  EXPECT_DOUBLE_EQ(num(rows.table(kF)[1], kF, "hold_s"), 0.0);
}

// Two aircraft lift off together (two FATOs): the follower may enter each cruise segment only
// when the leader has left it, so it falls one segment behind: delay = one mile at the cruise
// ground speed (100 km in 1500 s), flown at the mean cruise power.
TEST(DaySimulation, AirspaceSeparatesCruisingAircraft) {
  DayInputs in = two_vertiports(2, 0);
  in.network.vertiports[0].fato_pads = 2;
  in.network.vertiports[1].fato_pads = 2;
  PhasedFlight flight;
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          c.fly({0, 1, 0});
          c.fly({1, 1, 0});
        }
      });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, flight.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  const double speed = 100000.0 / 1500.0;
  const double delay = 1609.344 / speed;
  const auto& lead = rows.table(kF)[0];
  const auto& follow = rows.table(kF)[1];
  EXPECT_DOUBLE_EQ(num(lead, kF, "airspace_delay_s"), 0.0);
  EXPECT_NEAR(num(follow, kF, "airspace_delay_s"), delay, 1e-9);
  EXPECT_NEAR(num(follow, kF, "fix_s"), 1880.0 + delay, 1e-3);
  EXPECT_NEAR(num(follow, kF, "airspace_delay_kwh"), delay * 43.4 / 1500.0, 1e-9);
  EXPECT_EQ(metric(r, "airspace.delayed_flights"), 1.0);
  EXPECT_NEAR(metric(r, "airspace.max_delay_s"), delay, 1e-9);
}

TEST(DaySimulation, ArrivalWithoutAFreePadHoldsUntilOneIsFreed) {
  DayInputs in = two_vertiports(1, 1);
  in.operations.ground_delay = false;         // the airborne hold itself (energy_safety_test: on)
  in.network.vertiports[1].parking_pads = 1;  // taken by the aircraft parked at B
  in.network.vertiports[1].chargers = 1;
  PhasedFlight flight;
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
          c.wake_at(2000.0);
        }
        if (e.type == NetworkEventType::wakeup) {
          EXPECT_TRUE(c.fly({1, 0, 0}).accepted);
        }
      });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, flight.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  // Aircraft 0 reaches B's fix at 30 + 1850 = 1880 s and holds: no pad. Aircraft 1 leaves its
  // pad when its take-off starts (command 2000 + taxi 30 = 2030); the pad goes to aircraft 0,
  // which then waits for the FATO: blocked by the take-off (10 s) + separation (30 s) until 2070.
  const auto& arrival = rows.table(kF)[0];
  EXPECT_DOUBLE_EQ(num(arrival, kF, "fix_s"), 1880.0);
  EXPECT_DOUBLE_EQ(num(arrival, kF, "landing_s"), 2070.0);
  EXPECT_DOUBLE_EQ(num(arrival, kF, "hold_s"), 190.0);
  EXPECT_EQ(metric(r, "vertiport.B.holds"), 1.0);
}

// A plan's starting state: an aircraft still on a flight across the start of the day for which
// no pad is left enters its vertiport when that flight ends (5 aircraft at A with 4 pads). It
// holds no pad before, is airborne for the policy, cannot be commanded, and becomes idle when it
// enters. With a pad left it is parked at once.
TEST(DaySimulation, AircraftOfTheStartingStateEnterWhenTheirArcEnds) {
  DayInputs in = two_vertiports(1, 0);  // 4 parking pads at A
  in.fleet.aircraft.emplace();
  for (int k = 0; k < 4; ++k) in.fleet.aircraft->push_back({0, 0.9, 0.0});
  in.fleet.aircraft->push_back({0, 0.6, 900.0});
  std::vector<std::pair<double, int>> idle;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& view, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          const sdk::AircraftStatus late = view.aircraft(4);
          EXPECT_EQ(late.state, sdk::AircraftState::flying);
          EXPECT_EQ(late.vertiport, -1);
          EXPECT_EQ(late.destination, 0);
          EXPECT_DOUBLE_EQ(late.soc, 0.6);
          EXPECT_FALSE(c.fly({4, 1, 0}).accepted);  // not there yet
          EXPECT_TRUE(c.fly({0, 1, 0}).accepted);   // frees a pad at A at take-off
        }
        if (e.type == NetworkEventType::aircraft_idle) idle.push_back({e.time_s, e.aircraft});
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, half_hour);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  ASSERT_FALSE(idle.empty());
  EXPECT_DOUBLE_EQ(idle.front().first, 900.0);
  EXPECT_EQ(idle.front().second, 4);
  // Without the free pad it would wait: five aircraft never fit on four pads at once.
  DayInputs full = two_vertiports(1, 0);
  full.fleet.aircraft.emplace();
  for (int k = 0; k < 5; ++k) full.fleet.aircraft->push_back({0, 0.9, 0.0});
  EXPECT_THROW(DaySimulation(full, policy, charger, half_hour), std::invalid_argument);
  // Three idle aircraft and one on an arc: a pad is left, so it is parked at once.
  DayInputs room = two_vertiports(1, 0);
  room.fleet.aircraft.emplace();
  for (int k = 0; k < 3; ++k) room.fleet.aircraft->push_back({0, 0.9, 0.0});
  room.fleet.aircraft->push_back({0, 0.6, 900.0});
  ScriptedPolicy check(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& view, sdk::CommandSink&) {
        if (e.type == NetworkEventType::start) {
          EXPECT_EQ(view.aircraft(3).state, sdk::AircraftState::idle);
          EXPECT_EQ(view.aircraft(3).vertiport, 0);
        }
      });
  DaySimulation parked(room, check, charger, half_hour);
  EXPECT_TRUE(parked.run().audit.passed);
}

TEST(DaySimulation, PolicyThatThrowsBecomesAPluginErrorNamingIt) {
  DayInputs in = two_vertiports(1, 1);
  ScriptedPolicy policy([](const sdk::NetworkEvent&, const sdk::NetworkView&, sdk::CommandSink&) {
    throw std::runtime_error("policy bug");
  });
  FlatCharger charger(315e3);
  plugin::GuardedDispatch guarded(policy, "dispatch.buggy", "plugins.dispatch");
  DaySimulation day(in, guarded, charger, half_hour, nullptr, &plugin::rethrow_with_context);
  try {
    day.run();
    FAIL() << "expected an error";
  } catch (const plugin::PluginError& e) {
    EXPECT_STREQ(e.what(),
                 "at simulation time 0.000 s (00:00:00.000 after the start): plugin "
                 "'dispatch.buggy' (plugins.dispatch) failed in on_event: policy bug");
  }
}

// An error later in the day names the simulation time of the event it happened in.
TEST(DaySimulation, AnErrorDuringTheDayNamesItsSimulationTime) {
  DayInputs in = two_vertiports(1, 1);
  in.passengers = {{4321.5, 0, 1}};  // 01:12:01.500
  double failed_at = -1.0;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink&) {
        if (e.type != NetworkEventType::passenger_arrived) return;
        failed_at = e.time_s;
        throw std::runtime_error("policy bug");
      });
  FlatCharger charger(315e3);
  plugin::GuardedDispatch guarded(policy, "dispatch.buggy", "plugins.dispatch");
  DaySimulation day(in, guarded, charger, half_hour, nullptr, &plugin::rethrow_with_context);
  try {
    day.run();
    FAIL() << "expected an error";
  } catch (const plugin::PluginError& e) {
    EXPECT_EQ(failed_at, 4321.5);
    EXPECT_EQ(std::string(e.what()).rfind(
                  "at simulation time 4321.500 s (01:12:01.500 after the start): ", 0),
              0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("failed in on_event: policy bug"), std::string::npos);
  }
}

TEST(DaySimulation, RejectsInconsistentNetworks) {
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent&, const sdk::NetworkView&, sdk::CommandSink&) {});
  FlatCharger charger(315e3);
  {
    DayInputs in = two_vertiports(5, 0);  // 4 pads at A
    EXPECT_THROW(DaySimulation(in, policy, charger, half_hour), std::invalid_argument);
  }
  {
    DayInputs in = two_vertiports(1, 0);
    in.network.vertiports[1].chargers = 5;  // more chargers than pads
    EXPECT_THROW(DaySimulation(in, policy, charger, half_hour), std::invalid_argument);
  }
  {
    DayInputs in = two_vertiports(1, 0);
    in.network.vertiports[0].fato_pads = 0;
    EXPECT_THROW(DaySimulation(in, policy, charger, half_hour), std::invalid_argument);
  }
  {
    DayInputs in = two_vertiports(1, 0);
    in.layout.taxi_in_s = -1.0;
    EXPECT_THROW(DaySimulation(in, policy, charger, half_hour), std::invalid_argument);
  }
}

TEST(DaySimulation, LayoutPresets) {
  sdk::VertiportInfo info{"A", "A", {}, 1, 6, 3};
  VertiportLayout layout;
  apply_layout_preset("two_fato", info, layout);
  EXPECT_EQ(info.fato_pads, 2);
  EXPECT_EQ(info.parking_pads, 6);
  EXPECT_DOUBLE_EQ(layout.taxi_out_s, 45.0);
  apply_layout_preset("single_fato", info, layout);
  EXPECT_EQ(info.fato_pads, 1);
  try {
    apply_layout_preset("three_fato", info, layout);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("single_fato, two_fato"), std::string::npos);
  }
}

TEST(DaySimulation, SameInputsGiveIdenticalRecords) {
  auto run_once = [] {
    DayInputs in = two_vertiports(2, 2);
    for (int k = 0; k < 40; ++k) in.passengers.push_back({k * 97.0, k % 2, 1 - k % 2});
    ScriptedPolicy policy(
        [](const sdk::NetworkEvent&, const sdk::NetworkView& v, sdk::CommandSink& c) {
          for (int a = 0; a < v.aircraft_count(); ++a) {
            const auto s = v.aircraft(a);
            if (s.state != sdk::AircraftState::idle) continue;
            const int other = 1 - s.vertiport;
            if (v.waiting_passengers(s.vertiport, other) > 0) {
              if (!c.fly({a, other, 4}).accepted) c.charge({a, 1.0});
            }
          }
        });
    FlatCharger charger(315e3);
    Rows rows;
    PhasedFlight flight;
    flight.per_passenger_kwh = 0.5;
    DaySimulation day(in, policy, charger, flight.calculator(), &rows);
    day.run();
    return rows.tables;
  };
  const auto a = run_once();
  EXPECT_FALSE(a.at(kF).empty());
  EXPECT_EQ(a, run_once());
}

// ---------------------------------------------------------------- the dispatch contract
// What dispatch_policy.hpp states about time, wake_at and the view, each checked on a run.

// The SDK's tick is the kernel's; event times are whole ticks; passengers arrive on the tick
// (longest_waiting_since_s), demand() keeps the requested times; wake_at rounds to the nearest
// tick and says so.
TEST(DispatchContract, TimesAreSecondsOnTheKernelsMillisecondTick) {
  EXPECT_EQ(sdk::kTickS, kernel::to_seconds(1));
  DayInputs in = two_vertiports(1, 0);
  in.passengers = {{100.0004, 0, 1}};
  std::vector<double> event_times;
  std::vector<double> wakeups;
  sdk::WakeupResult asked;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        event_times.push_back(e.time_s);
        EXPECT_EQ(e.time_s, v.now_s());
        if (e.type == NetworkEventType::passenger_arrived) {
          EXPECT_EQ(v.longest_waiting_since_s(0, 1), 100.0);
          EXPECT_EQ(v.demand().at(0).arrival_time_s, 100.0004);
          asked = c.wake_at(200.0006);
        }
        if (e.type == NetworkEventType::wakeup) wakeups.push_back(e.time_s);
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, half_hour);
  ASSERT_TRUE(day.run().audit.passed);
  ASSERT_EQ(event_times.size(), 3u);  // start, passenger, wakeup
  EXPECT_EQ(event_times[1], 100.0);
  EXPECT_TRUE(asked.accepted);
  EXPECT_EQ(asked.time_s, kernel::to_seconds(200001));
  EXPECT_EQ(wakeups, std::vector<double>{kernel::to_seconds(200001)});
  for (double t : event_times) EXPECT_EQ(t, kernel::to_seconds(kernel::to_ticks(t)));
}

// Durations from the view are the models' unrounded seconds; the step the host simulates ends on
// the nearest tick.
TEST(DispatchContract, DurationsAreUnroundedAndStepsEndOnTheNearestTick) {
  DayInputs in = two_vertiports(1, 0);
  in.fleet.initial_soc = 0.5;
  double estimate = 0.0;
  std::vector<double> finished;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          estimate = v.charge_time_s(0.5, 1.0);
          EXPECT_TRUE(c.charge({0, 1.0}).accepted);
        }
        if (e.type == NetworkEventType::charge_finished) finished.push_back(e.time_s);
      });
  FlatCharger charger(0.5 * kCapacity / 500.0004);  // half a battery in 500.0004 s
  DaySimulation day(in, policy, charger, half_hour);
  ASSERT_TRUE(day.run().audit.passed);
  EXPECT_NEAR(estimate, 500.0004, 1e-9);
  EXPECT_EQ(finished, std::vector<double>{500.0});
}

// Inside a wakeup, a time at or before now (or rounding to now) runs at the next tick, and the
// result says when; nothing is refused. Requests for one tick share one wakeup.
TEST(DispatchContract, AWakeupAtOrBeforeNowFromAWakeupRunsAtTheNextTick) {
  DayInputs in = two_vertiports(1, 0);
  std::vector<double> wakeups;
  std::vector<sdk::WakeupResult> results;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) results.push_back(c.wake_at(50.0));
        if (e.type != NetworkEventType::wakeup) return;
        wakeups.push_back(v.now_s());
        if (v.now_s() == 50.0) {
          const double deadline = v.now_s() + 1e-9;  // "now", recomputed in floating point
          results.push_back(c.wake_at(deadline));
          results.push_back(c.wake_at(v.now_s() - 3.0));
          results.push_back(c.wake_at(v.now_s() + 0.0004));
        }
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, half_hour);
  const DayResult r = day.run();
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0].time_s, 50.0);
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_TRUE(results[k].accepted) << k;
    EXPECT_EQ(results[k].time_s, kernel::to_seconds(50001)) << k;
  }
  EXPECT_EQ(wakeups, (std::vector<double>{50.0, kernel::to_seconds(50001)}));
  EXPECT_EQ(metric(r, "dispatch.rejected_commands"), 0.0);
}

// From any other event, a time at or before now runs in this tick, after every state change of
// the tick (both passengers arriving at 100 s are waiting when it runs).
TEST(DispatchContract, AWakeupAtOrBeforeNowFromAnotherEventRunsAfterThisTicksChanges) {
  DayInputs in = two_vertiports(1, 0);
  in.passengers = {{100.0, 0, 1}, {100.0, 0, 1}};
  std::vector<std::pair<double, int>> wakeups;  // time, passengers waiting
  std::vector<sdk::WakeupResult> results;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::passenger_arrived && v.waiting_passengers(0, 1) == 1)
          results.push_back(c.wake_at(99.0));
        if (e.type == NetworkEventType::wakeup)
          wakeups.emplace_back(v.now_s(), v.waiting_passengers(0, 1));
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, half_hour);
  const DayResult r = day.run();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].accepted);
  EXPECT_EQ(results[0].time_s, 100.0);
  EXPECT_EQ(wakeups, (std::vector<std::pair<double, int>>{{100.0, 2}}));
  EXPECT_EQ(metric(r, "dispatch.rejected_commands"), 0.0);
}

// Only a non-finite time is refused (and counted); a time after the end of the run is accepted
// and never comes.
TEST(DispatchContract, WakeAtRefusesOnlyNonFiniteTimes) {
  DayInputs in = two_vertiports(1, 0);
  std::vector<sdk::WakeupResult> results;
  int wakeups = 0;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          results.push_back(c.wake_at(NAN));
          results.push_back(c.wake_at(INFINITY));
          results.push_back(c.wake_at(1e300));
          results.push_back(c.wake_at(4 * 3600.0 + 1.0));  // horizon 3 h + drain 1 h, then 1 s
        }
        if (e.type == NetworkEventType::wakeup) ++wakeups;
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, half_hour);
  const DayResult r = day.run();
  ASSERT_EQ(results.size(), 4u);
  EXPECT_FALSE(results[0].accepted);
  EXPECT_TRUE(std::isnan(results[0].time_s));
  EXPECT_NE(results[0].reason.find("not finite"), std::string::npos) << results[0].reason;
  EXPECT_FALSE(results[1].accepted);
  EXPECT_TRUE(results[2].accepted);
  EXPECT_EQ(results[2].time_s, 1e300);
  EXPECT_TRUE(results[3].accepted);
  EXPECT_EQ(results[3].time_s, 4 * 3600.0 + 1.0);
  EXPECT_EQ(wakeups, 0);
  EXPECT_EQ(metric(r, "dispatch.rejected_commands"), 2.0);
}

// An accepted command shows in the view at once, inside the same on_event call, with no time
// passing: boarding or departing, destination set, passengers off the queue, a charger taken.
TEST(DispatchContract, TheViewShowsAnAcceptedCommandAtOnce) {
  DayInputs in = two_vertiports(3, 0);
  in.fleet.initial_soc = 0.8;
  in.passengers = {{10.0, 0, 1}, {10.0, 0, 1}};
  bool checked = false;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type != NetworkEventType::passenger_arrived || v.waiting_passengers(0, 1) != 2)
          return;
        const double now = v.now_s();
        ASSERT_TRUE(c.fly({0, 1, 4}).accepted);
        EXPECT_EQ(v.aircraft(0).state, sdk::AircraftState::boarding);
        EXPECT_EQ(v.aircraft(0).vertiport, 0);
        EXPECT_EQ(v.aircraft(0).destination, 1);
        EXPECT_EQ(v.aircraft(0).passengers, 2);
        EXPECT_EQ(v.waiting_passengers(0, 1), 0);
        EXPECT_TRUE(std::isnan(v.longest_waiting_since_s(0, 1)));
        ASSERT_TRUE(c.fly({1, 1, 0}).accepted);  // nobody to board: taxis out at once
        EXPECT_EQ(v.aircraft(1).state, sdk::AircraftState::departing);
        EXPECT_EQ(v.aircraft(1).destination, 1);
        EXPECT_EQ(v.free_chargers(0), 2);
        ASSERT_TRUE(c.charge({2, 1.0}).accepted);
        EXPECT_EQ(v.aircraft(2).state, sdk::AircraftState::charging);
        EXPECT_EQ(v.free_chargers(0), 1);
        EXPECT_FALSE(c.fly({2, 1, 0}).accepted);  // and later commands are checked against it
        EXPECT_EQ(v.now_s(), now);
        checked = true;
      });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, half_hour);
  ASSERT_TRUE(day.run().audit.passed);
  EXPECT_TRUE(checked);
}

// An aircraft waiting for a charger shows as charging at its vertiport, like the one charging;
// both keep the SoC of the charge command until their charge_finished.
TEST(DispatchContract, AnAircraftWaitingForAChargerIsShownCharging) {
  DayInputs in = two_vertiports(2, 0);
  in.network.vertiports[0].chargers = 1;
  in.fleet.initial_soc = 0.5;
  std::map<double, std::vector<sdk::AircraftStatus>> seen;  // time -> both aircraft
  std::map<double, int> free;
  std::vector<std::pair<double, int>> finished;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          EXPECT_TRUE(c.charge({0, 1.0}).accepted);
          EXPECT_TRUE(c.charge({1, 1.0}).accepted);  // queues: the only charger is taken
          c.wake_at(0.0);
          c.wake_at(250.0);
        }
        if (e.type == NetworkEventType::charge_finished)
          finished.emplace_back(e.time_s, e.aircraft);
        if (e.type == NetworkEventType::wakeup) {
          seen[v.now_s()] = {v.aircraft(0), v.aircraft(1)};
          free[v.now_s()] = v.free_chargers(0);
        }
      });
  FlatCharger charger(kCapacity / 1000.0);  // 1000 s for a full charge, 500 s for half
  Rows rows;
  DaySimulation day(in, policy, charger, half_hour, &rows);
  ASSERT_TRUE(day.run().audit.passed);
  for (double t : {0.0, 250.0}) {
    ASSERT_EQ(seen[t].size(), 2u) << t;
    for (const auto& a : seen[t]) {
      EXPECT_EQ(a.state, sdk::AircraftState::charging) << t << " aircraft " << a.id;
      EXPECT_EQ(a.vertiport, 0);
      EXPECT_EQ(a.soc, 0.5);
    }
    EXPECT_EQ(free[t], 0) << t;
  }
  EXPECT_EQ(finished, (std::vector<std::pair<double, int>>{{500.0, 0}, {1000.0, 1}}));
  ASSERT_EQ(rows.table(kC).size(), 2u);
  EXPECT_DOUBLE_EQ(num(rows.table(kC)[1], kC, "wait_s"), 500.0);  // it waited, shown charging
}

TEST(DaySimulation, RunsOnce) {
  DayInputs in = two_vertiports(1, 0);
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent&, const sdk::NetworkView&, sdk::CommandSink&) {});
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, half_hour);
  day.run();
  EXPECT_THROW(day.run(), std::logic_error);
}

}  // namespace
}  // namespace vertisim::network
