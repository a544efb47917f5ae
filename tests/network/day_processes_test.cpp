// The interleavings of the day's processes that the first, callback-chained day simulation left
// implicit: a landing and a take-off wanting one FATO in the same tick, holding for a pad and
// then landing, and a charge still running when the day ends.

#include <gtest/gtest.h>

#include "network/day_simulation.hpp"
#include "network_test_support.hpp"

namespace vertisim::network {
namespace {

using sdk::NetworkEventType;
constexpr auto kF = DaySimulation::kFlights;
constexpr auto kE = DaySimulation::kEvents;
constexpr auto kT = DaySimulation::kTrajectory;

// The flight of PhasedFlight: hover climb 10 s, en route 1840 s, hover descent 10 s. Taxi out
// 30 s, taxi in 40 s, FATO separation 30 s (two_vertiports).

const std::vector<sdk::Value>& flight_of(Rows& rows, int aircraft) {
  for (const auto& row : rows.table(kF)) {
    if (num(row, kF, "aircraft") == aircraft) return row;
  }
  ADD_FAILURE() << "no flight of aircraft " << aircraft;
  return rows.table(kF).front();
}

// Aircraft 0 leaves A at 0 (lift-off 30, approach fix of B at 30 + 10 + 1840 = 1880). Aircraft
// 1, parked at B, is commanded at 1850, so its taxi ends at B's FATO at 1880 too. The FATO is
// free. The arrival first gets its pad (a grant: an event of that tick) and asks for the FATO
// only then, so the departure, asking in the taxi's own event, takes the FATO first even with
// arrivals first: the landing holds for the hover climb and the separation (10 + 30 s).
TEST(DayProcesses, ALandingAndATakeOffInTheSameTickOnAFreeFato) {
  for (const bool arrivals_first : {true, false}) {
    DayInputs in = two_vertiports(1, 1);
    in.operations.arrivals_first = arrivals_first;
    ScriptedPolicy policy(
        [](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
          if (e.type == NetworkEventType::start) {
            EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
            c.wake_at(1850.0);
          }
          if (e.type == NetworkEventType::wakeup) EXPECT_TRUE(c.fly({1, 0, 0}).accepted);
        });
    FlatCharger charger(315e3);
    Rows rows;
    DaySimulation day(in, policy, charger, PhasedFlight{}.calculator(), &rows);
    const DayResult r = day.run();
    ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
    const auto& landing = flight_of(rows, 0);
    const auto& takeoff = flight_of(rows, 1);
    EXPECT_DOUBLE_EQ(num(takeoff, kF, "departure_s"), 1880.0) << arrivals_first;
    EXPECT_DOUBLE_EQ(num(landing, kF, "fix_s"), 1880.0);
    EXPECT_DOUBLE_EQ(num(landing, kF, "landing_s"), 1920.0);
    EXPECT_DOUBLE_EQ(num(landing, kF, "hold_s"), 40.0);
    EXPECT_EQ(metric(r, "vertiport.B.holds"), 1.0);
  }
}

// The same tick on a FATO still blocked: aircraft 2 took off from B at 1860 (hover climb to
// 1870, separation to 1900), so at 1880 both the arrival and the departure queue for it. At 1900
// the queue's priority decides: arrivals first lands at 1900 and the departure leaves after the
// hover descent and the separation (1940); departures first the other way round.
TEST(DayProcesses, ALandingAndATakeOffQueuedInTheSameTickGoByTheFatoPriority) {
  for (const bool arrivals_first : {true, false}) {
    DayInputs in = two_vertiports(1, 2);
    in.operations.arrivals_first = arrivals_first;
    ScriptedPolicy policy(
        [](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
          if (e.type == NetworkEventType::start) {
            EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
            c.wake_at(1830.0);
            c.wake_at(1850.0);
          }
          if (e.type == NetworkEventType::wakeup) {
            EXPECT_TRUE(c.fly({v.now_s() < 1840.0 ? 2 : 1, 0, 0}).accepted);
          }
        });
    FlatCharger charger(315e3);
    Rows rows;
    DaySimulation day(in, policy, charger, PhasedFlight{}.calculator(), &rows);
    const DayResult r = day.run();
    ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
    EXPECT_DOUBLE_EQ(num(flight_of(rows, 2), kF, "departure_s"), 1860.0);
    const auto& landing = flight_of(rows, 0);
    const auto& takeoff = flight_of(rows, 1);
    if (arrivals_first) {
      EXPECT_DOUBLE_EQ(num(landing, kF, "landing_s"), 1900.0);
      EXPECT_DOUBLE_EQ(num(landing, kF, "hold_s"), 20.0);
      EXPECT_DOUBLE_EQ(num(takeoff, kF, "departure_s"), 1940.0);  // 1900 + 10 + 30
    } else {
      EXPECT_DOUBLE_EQ(num(takeoff, kF, "departure_s"), 1900.0);
      EXPECT_DOUBLE_EQ(num(landing, kF, "landing_s"), 1940.0);  // 1900 + 10 + 30
      EXPECT_DOUBLE_EQ(num(landing, kF, "hold_s"), 60.0);
    }
  }
}

// B has one parking pad, taken by aircraft 1. Aircraft 0 reaches B's fix at 1880 and holds for
// a pad; aircraft 1 is commanded away at 2000 and lifts off at 2030, freeing the pad, but the
// FATO is then in its hover climb and separation until 2070: the holder lands at 2070 after a
// 190-s hold drawn at the hold power, and touches down at 2080. The view shows it holding, its
// SoC falling, and the records show the hold.
TEST(DayProcesses, HoldingForAPadThenLanding) {
  DayInputs in = two_vertiports(1, 1);
  in.operations.ground_delay = false;  // the airborne hold itself (energy_safety_test: on)
  in.network.vertiports[1].parking_pads = 1;
  in.network.vertiports[1].chargers = 1;
  const PhasedFlight flight;  // hold power 400 kW
  std::vector<double> soc_while_holding;
  ScriptedPolicy policy(
      [&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) {
          EXPECT_TRUE(c.fly({0, 1, 0}).accepted);
          c.wake_at(1900.0);
          c.wake_at(1990.0);
          c.wake_at(2000.0);
        }
        if (e.type != NetworkEventType::wakeup) return;
        if (v.now_s() < 1995.0) {
          EXPECT_EQ(v.aircraft(0).state, sdk::AircraftState::holding);
          EXPECT_EQ(v.aircraft(0).vertiport, -1);
          soc_while_holding.push_back(v.aircraft(0).soc);
        } else {
          EXPECT_TRUE(c.fly({1, 0, 0}).accepted);
        }
      });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, charger, flight.calculator(), &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();

  const auto& f = flight_of(rows, 0);
  EXPECT_DOUBLE_EQ(num(f, kF, "fix_s"), 1880.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "landing_s"), 2070.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "arrival_s"), 2080.0);
  EXPECT_DOUBLE_EQ(num(f, kF, "hold_s"), 190.0);
  EXPECT_NEAR(num(f, kF, "hold_kwh"), 400.0 * 190.0 / 3600.0, 1e-9);
  const double at_fix = 1.0 - (flight.total_kwh() - 1.25) / 160.0;  // all but the hover descent
  ASSERT_EQ(soc_while_holding.size(), 2u);
  EXPECT_NEAR(soc_while_holding[0], at_fix - 400.0 * 20.0 / 3600.0 / 160.0, 1e-12);
  EXPECT_NEAR(soc_while_holding[1], at_fix - 400.0 * 110.0 / 3600.0 / 160.0, 1e-12);
  EXPECT_NEAR(num(f, kF, "soc_arrival"), at_fix - (400.0 * 190.0 / 3600.0 + 1.25) / 160.0, 1e-12);
  EXPECT_DOUBLE_EQ(num(flight_of(rows, 1), kF, "departure_s"), 2030.0);

  // The hold in the records: the holding trace at the fix, the hold event when the FATO came.
  bool traced = false, logged = false;
  for (const auto& row : rows.table(kT)) {
    if (num(row, kT, "aircraft") == 0 && str(row, kT, "state") == "holding") {
      traced = true;
      EXPECT_DOUBLE_EQ(num(row, kT, "time_s"), 1880.0);
      EXPECT_NEAR(num(row, kT, "soc"), at_fix, 1e-12);
    }
  }
  for (const auto& row : rows.table(kE)) {
    if (str(row, kE, "event") == "hold") {
      logged = true;
      EXPECT_DOUBLE_EQ(num(row, kE, "time_s"), 2070.0);
      EXPECT_EQ(str(row, kE, "detail"), "hold_s=190 power_kw=400");
    }
  }
  EXPECT_TRUE(traced);
  EXPECT_TRUE(logged);
  EXPECT_EQ(metric(r, "holding.count"), 1.0);
  EXPECT_DOUBLE_EQ(metric(r, "holding.max_s"), 190.0);
}

// A charge that would end after the horizon and drain is still running when the day stops: no
// charge row, no session counted, no energy charged, the aircraft charging on its charger (the
// audit agrees), the charger busy from the start of the charge to the end; destroying the day
// destroys the suspended process.
TEST(DayProcesses, AChargeInterruptedByTheEndOfTheDay) {
  DayInputs in = two_vertiports(1, 0);
  in.fleet.initial_soc = 0.3;
  in.horizon_s = 3600.0;
  in.operations.drain_s = 600.0;
  FlatCharger charger(10e3);  // 0.3 -> 1.0 of 160 kWh at 10 kW: 11.2 h
  ScriptedPolicy policy(
      [](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
        if (e.type == NetworkEventType::start) c.wake_at(200.0);
        if (e.type == NetworkEventType::wakeup) {
          EXPECT_TRUE(c.charge({0, 1.0}).accepted);
          EXPECT_EQ(v.aircraft(0).state, sdk::AircraftState::charging);
          EXPECT_EQ(v.free_chargers(0), 1);  // the charger is taken at once
        }
        EXPECT_NE(e.type, NetworkEventType::charge_finished);
      });
  Rows rows;
  DayResult r;
  {
    DaySimulation day(in, policy, charger, PhasedFlight{}.calculator(), &rows);
    r = day.run();
  }
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  EXPECT_TRUE(rows.table(DaySimulation::kCharges).empty());
  EXPECT_EQ(metric(r, "charging.sessions"), 0.0);
  EXPECT_EQ(metric(r, "energy.charged_kwh"), 0.0);
  EXPECT_EQ(metric(r, "dispatch.commands.charge"), 1.0);
  // Charging from 200 s to the end at 4200 s, of 2 chargers.
  EXPECT_NEAR(metric(r, "vertiport.A.charger_utilization"), 4000.0 / 4200.0 / 2.0, 1e-12);
  EXPECT_NEAR(metric(r, "aircraft.share.charging"), 4000.0 / 4200.0, 1e-12);
  bool charging_traced = false;
  for (const auto& row : rows.table(kT)) {
    if (str(row, kT, "state") == "charging") {
      charging_traced = true;
      EXPECT_DOUBLE_EQ(num(row, kT, "time_s"), 200.0);
    }
  }
  EXPECT_TRUE(charging_traced);
}

}  // namespace
}  // namespace vertisim::network
