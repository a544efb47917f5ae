// dispatch.optimized in the day simulation, on hand-made plans: every task flown by the aircraft
// of the plan's exact decomposition, holding until the planned time, the recovery rules (late,
// swap, longer and extra charges), charge sessions to the planned level (and skipped when not
// needed), an unbalanced plan refused, and the adherence metrics.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "network/day_simulation.hpp"
#include "network_test_support.hpp"
#include "optimized.hpp"
#include "plugin_test_support.hpp"

namespace vertisim::network {
namespace {

using plugins::OptimizedDispatch;
using plugins::PlanItineraries;
constexpr auto kF = DaySimulation::kFlights;
constexpr auto kP = DaySimulation::kPassengers;

// A grid of 10-min steps over the 3-hour test day, four levels of 20 % above a 20 % reserve.
// The test flight (PhasedFlight: 65 kWh of 160 kWh) uses κ = 3 levels; τ = 4 steps.
std::shared_ptr<sdk::RunPlan> plan_on_grid() {
  auto run = std::make_shared<sdk::RunPlan>();
  sdk::PlanningInputs& in = run->inputs;
  in.vertiports = 2;
  in.steps = 18;
  in.step_s = 600.0;
  in.soc_levels = 4;
  in.reserve_soc = 0.2;
  in.level_soc = 0.2;
  const std::size_t cells = 2 * 2 * 18;
  in.flight_demand.assign(cells, 0);
  in.flight_steps.assign(cells, 4);
  in.flight_levels.assign(cells, 3);
  in.charge_time_s.assign(4, 200.0);
  in.chargers = {2, 2};
  run->plan.status = sdk::PlanStatus::optimal;
  run->plan.initial_idle.assign(2 * 5, 0);
  return run;
}

// Marks one aircraft idle at step 0 at (vertiport, level) in the plan, and places it so.
void start_at(sdk::RunPlan& run, DayInputs& in, int vertiport, int level) {
  ++run.plan
        .initial_idle[static_cast<std::size_t>(vertiport * (run.inputs.soc_levels + 1) + level)];
  ++run.plan.fleet_size;
  if (!in.fleet.aircraft) in.fleet.aircraft.emplace();
  in.fleet.aircraft->push_back({vertiport, run.inputs.soc_of_level(level)});
}

// Places the plan's fleet as the host does (core/app/scenario_run.cpp): aircraft id a is
// sdk::fleet_at_start()[a], at its level's SoC, entering when its arc ends.
void place_as_host(const sdk::RunPlan& run, DayInputs& in) {
  in.fleet.aircraft.emplace();
  for (const sdk::StartingAircraft& a : sdk::fleet_at_start(run))
    in.fleet.aircraft->push_back(
        {a.vertiport, run.inputs.soc_of_level(a.soc_level), a.available_step * run.inputs.step_s});
}

// The energy of the test flight (PhasedFlight: 65 kWh of 160 kWh) as SoC, and the SoC an extra
// or longer charge aims at: flight + the 20 % reserve + the default 0.5 % margin.
constexpr double kFlightSoc = 65.0 / 160.0;
constexpr double kSizedSoc = kFlightSoc + 0.2 + 0.005;

DayResult fly(DayInputs in, OptimizedDispatch& policy, Rows& rows, const PhasedFlight& flight = {},
              const sdk::ParamNode& params = test::params_map()) {
  FlatCharger charger(315e3);
  test::configure(policy, params, 1, sdk::ScenarioInfo{"t", "", 1, 0, in.horizon_s});
  DaySimulation day(std::move(in), policy, charger, flight.calculator(), &rows);
  DayResult r = day.run();
  EXPECT_TRUE(r.audit.passed) << r.audit.failures.front();
  return r;
}

// The decomposition gives each flight the aircraft at exactly its level: the 80 % aircraft the
// level-3 flight, the full one the level-4 flight (aircraft 0 is full, but sdk::fleet_at_start()
// lists (A, 3) first: the SoC match, not the id order, binds them here).
TEST(Optimized, EachFlightTakesTheAircraftAtItsExactLevelAndHoldsUntilItsTime) {
  auto run = plan_on_grid();
  run->plan.flights = {{0, 1, 1, 3, 1},   // A -> B at 600 s, level 3 (SoC >= 80 %)
                       {0, 1, 2, 4, 1}};  // A -> B at 1200 s, level 4 (SoC 100 %)
  DayInputs in = two_vertiports(0, 0);
  start_at(*run, in, 0, 4);  // aircraft 0: full
  start_at(*run, in, 0, 3);  // aircraft 1: 80 %
  in.passengers = {{0, 0, 1}, {10, 0, 1}, {20, 0, 1}, {30, 0, 1}, {700, 0, 1}};
  in.plan = run;
  OptimizedDispatch policy;
  Rows rows;
  const DayResult r = fly(std::move(in), policy, rows);
  ASSERT_EQ(rows.table(kF).size(), 2u);
  // The 80 % aircraft (id 1) takes the level-3 flight, the full one the level-4 flight.
  EXPECT_EQ(num(rows.table(kF)[0], kF, "aircraft"), 1.0);
  EXPECT_EQ(num(rows.table(kF)[0], kF, "passengers"), 4.0);
  EXPECT_EQ(num(rows.table(kF)[1], kF, "aircraft"), 0.0);
  // Holding: ready at 0 s, the passengers board at the planned 600 s (and 1200 s), not before.
  std::vector<double> boarded;
  for (const auto& p : rows.table(kP)) boarded.push_back(num(p, kP, "boarded_s"));
  std::sort(boarded.begin(), boarded.end());
  EXPECT_EQ(boarded, (std::vector<double>{600, 600, 600, 600, 1200}));
  EXPECT_EQ(metric(r, "passengers.unserved"), 0.0);
  EXPECT_EQ(metric(r, "plan.flights.planned"), 2.0);
  EXPECT_EQ(metric(r, "plan.flights.flown"), 2.0);
  EXPECT_EQ(metric(r, "plan.flight_delay_s.max"), 0.0);
  EXPECT_EQ(metric(r, "plan.late_flights"), 0.0);
  EXPECT_EQ(metric(r, "plan.tasks_without_rotation"), 0.0);
  EXPECT_EQ(metric(r, "plan.recovery.swaps"), 0.0);
  for (const auto& t : policy.tasks()) EXPECT_EQ(t.flown_by, t.aircraft);
}

TEST(Optimized, BehindPlanAFlightLeavesAsSoonAsItsAircraftIsIdleThere) {
  auto run = plan_on_grid();
  // The plan has the first flight take 3 steps (τ), so the return is planned at 2400 s; but
  // the aircraft is idle at B only after boarding, taxi, the 1860 s flight, taxi and
  // deboarding: about 2760 s.
  run->inputs.flight_steps[run->inputs.index(0, 1, 1)] = 3;
  run->plan.flights = {{0, 1, 1, 4, 1}, {1, 0, 4, 1, 1}};
  DayInputs in = two_vertiports(0, 0);
  start_at(*run, in, 0, 4);
  in.passengers = {{0, 0, 1}, {100, 1, 0}};
  in.plan = run;
  OptimizedDispatch policy;
  Rows rows;
  PhasedFlight half;  // 32.5 kWh: the return fits the charge left without a session
  for (auto& e : half.energy_kwh) e /= 2;
  const DayResult r = fly(std::move(in), policy, rows, half);
  const double delay = metric(r, "plan.flight_delay_s.max");
  EXPECT_GT(delay, 300.0);
  EXPECT_LT(delay, 420.0);
  EXPECT_EQ(metric(r, "plan.late_flights"), 1.0);
  EXPECT_EQ(metric(r, "plan.flights.pending_at_end"), 0.0);
  EXPECT_DOUBLE_EQ(metric(r, "plan.flight_delay_s.mean"), delay / 2);
  // The passenger at B boards the moment the late flight is commanded.
  double boarded_b = -1;
  for (const auto& p : rows.table(kP))
    if (str(p, kP, "origin") == "B") boarded_b = num(p, kP, "boarded_s");
  EXPECT_DOUBLE_EQ(boarded_b, 2400.0 + delay);
  EXPECT_EQ(metric(r, "passengers.unserved"), 0.0);
  EXPECT_EQ(metric(r, "plan.tasks_without_rotation"), 0.0);
  EXPECT_EQ(metric(r, "plan.flights.off_step"), 0.0);  // within its planned step
  EXPECT_EQ(metric(r, "plan.recovery.swaps"), 0.0);
}

// The same day with the return planned one step earlier (τ = 2): commanded about 960 s after
// its due time, past the end of its 600 s step.
TEST(Optimized, AFlightCommandedAfterItsPlannedStepEndsIsOffStep) {
  for (const int tau : {3, 2}) {
    SCOPED_TRACE("tau " + std::to_string(tau));
    auto run = plan_on_grid();
    run->inputs.flight_steps[run->inputs.index(0, 1, 1)] = tau;
    run->plan.flights = {{0, 1, 1, 4, 1}, {1, 0, 1 + tau, 1, 1}};
    DayInputs in = two_vertiports(0, 0);
    start_at(*run, in, 0, 4);
    in.plan = run;
    OptimizedDispatch policy;
    Rows rows;
    PhasedFlight half;
    for (auto& e : half.energy_kwh) e /= 2;
    const DayResult r = fly(std::move(in), policy, rows, half);
    const double delay = metric(r, "plan.flight_delay_s.max");
    EXPECT_EQ(metric(r, "plan.flights.off_step"), tau == 2 ? 1.0 : 0.0) << delay;
    EXPECT_EQ(delay >= 600.0, tau == 2) << delay;
    EXPECT_EQ(metric(r, "plan.flights.flown"), 2.0);
  }
}

// The plan has two aircraft at (A, 1), each with a session to level 4; the second one really
// starts full, so its session is not needed and is skipped. (Before the exact decomposition this
// test planned both sessions for one aircraft, the second from level 1 at step 1 while the plan
// had it at level 4: a plan whose flows do not balance, now refused.)
TEST(Optimized, ChargesToThePlannedLevelAndSkipsASessionNoLongerNeeded) {
  auto run = plan_on_grid();
  run->plan.charges = {{0, 0, 1, 4, 1},   // at 0 s: 40 % -> 100 %, aircraft 0
                       {0, 1, 1, 4, 1}};  // at 600 s: aircraft 1, full already
  run->plan.flights = {{0, 1, 3, 4, 1}};  // A -> B at 1800 s needs the full battery
  DayInputs in = two_vertiports(0, 0);
  start_at(*run, in, 0, 1);  // 40 %
  start_at(*run, in, 0, 1);
  in.fleet.aircraft->back().soc = 1.0;
  in.passengers = {{1000, 0, 1}};
  in.plan = run;
  OptimizedDispatch policy;
  Rows rows;
  const DayResult r = fly(std::move(in), policy, rows);
  ASSERT_EQ(rows.table(DaySimulation::kCharges).size(), 1u);
  EXPECT_DOUBLE_EQ(num(rows.table(DaySimulation::kCharges)[0], DaySimulation::kCharges, "soc_to"),
                   1.0);
  EXPECT_EQ(num(rows.table(DaySimulation::kCharges)[0], DaySimulation::kCharges, "aircraft"), 0.0);
  EXPECT_EQ(metric(r, "plan.charges.started"), 1.0);
  EXPECT_EQ(metric(r, "plan.charges.skipped"), 1.0);
  EXPECT_EQ(metric(r, "plan.flights.flown"), 1.0);
  // The flight goes with aircraft 0, which reached (A, 4) first (step 1, the other at step 2).
  ASSERT_EQ(rows.table(kF).size(), 1u);
  EXPECT_EQ(num(rows.table(kF)[0], kF, "aircraft"), 0.0);
  EXPECT_EQ(metric(r, "plan.flight_delay_s.max"), 0.0);
  EXPECT_EQ(metric(r, "passengers.unserved"), 0.0);
  EXPECT_EQ(metric(r, "plan.tasks_without_rotation"), 0.0);
  EXPECT_EQ(metric(r, "plan.recovery.longer_charges"), 0.0);
}

// The greedy rule this replaces ("a token at the lowest level >= k", the tokens matched by the
// vertiport they stand at) lost aircraft 1, airborne at the start (A's one pad is taken), gave
// its session at (A, 1) to aircraft 0 at level 4, and then found nobody for aircraft 1's flight
// at step 6: that flight was never flown. The exact decomposition names aircraft 1 for the
// session at A and the step-6 flight, aircraft 0 for the step-3 flight and, at (B, 1) since
// step 7 (before aircraft 1, there from step 10), the session at B and the flight that crosses
// the day's end; each aircraft flies exactly those.
TEST(Optimized, EveryTaskIsFlownByTheAircraftTheDecompositionNames) {
  auto run = plan_on_grid();
  run->inputs.charge_time_s.assign(4, 400.0);  // 3 levels: 2 steps (the charger needs 1097 s)
  ++run->plan.initial_idle[4];                 // aircraft 0 at (A, 4)
  run->plan.flights = {{1, 0, 16, 4, 1},       // crosses the day end: aircraft 1 at (A, 1), step 2
                       {0, 1, 3, 4, 1},        // aircraft 0: (B, 1) at step 7
                       {0, 1, 6, 4, 1}};       // aircraft 1: (B, 1) at step 10
  run->plan.charges = {{0, 2, 1, 4, 1},        // aircraft 1 at A
                       {1, 10, 1, 4, 1}};      // aircraft 0 at B, for the crossing flight
  run->plan.fleet_size = 2;
  DayInputs in = two_vertiports(0, 0);
  in.network.vertiports[0].parking_pads = 1;  // aircraft 1 waits in the air for it
  in.network.vertiports[0].chargers = 1;
  place_as_host(*run, in);
  in.plan = run;
  OptimizedDispatch policy;
  Rows rows;
  const DayResult r = fly(std::move(in), policy, rows);
  const PlanItineraries& d = policy.decomposition();
  ASSERT_EQ(d.itineraries.size(), 2u);
  EXPECT_EQ(d.itineraries[0].size(), 3u);
  EXPECT_EQ(d.itineraries[1].size(), 2u);
  // Every task of the day flown by the aircraft its itinerary starts with (the next day's, in
  // the drain period, continue the itineraries: the day's last state is the plan's first).
  for (const auto& t : policy.tasks()) {
    if (t.next_day) continue;
    EXPECT_TRUE(t.done) << t.due_s;
    EXPECT_EQ(t.aircraft, t.itinerary) << t.due_s;
    EXPECT_EQ(t.flown_by, t.aircraft) << t.due_s;
  }
  std::vector<double> flown_by;
  for (const auto& f : rows.table(kF)) flown_by.push_back(num(f, kF, "aircraft"));
  EXPECT_EQ(flown_by, (std::vector<double>{0, 1, 0}));
  std::vector<double> charged_by;
  for (const auto& c : rows.table(DaySimulation::kCharges))
    if (num(c, DaySimulation::kCharges, "start_s") < 3 * 3600.0)
      charged_by.push_back(num(c, DaySimulation::kCharges, "aircraft"));
  EXPECT_EQ(charged_by, (std::vector<double>{1, 0}));
  EXPECT_EQ(metric(r, "plan.tasks_without_rotation"), 0.0);
  EXPECT_EQ(metric(r, "plan.flights.flown"), 3.0);
  EXPECT_EQ(metric(r, "plan.flights.pending_at_end"), 0.0);
  EXPECT_EQ(metric(r, "plan.flight_delay_s.max"), 0.0);
  EXPECT_EQ(metric(r, "plan.charges.started"), 2.0);
  EXPECT_EQ(metric(r, "plan.recovery.swaps"), 0.0);
  EXPECT_EQ(metric(r, "plan.recovery.extra_charges"), 0.0);
  EXPECT_EQ(metric(r, "plan.rejected_commands"), 0.0);
}

// Aircraft 1 (plan: level 4) really starts at 50 %, too low for its flight at step 1; aircraft 0
// (level 3, its own flight at step 4 after a session at step 2) takes it, and the two exchange
// the rest of their itineraries: aircraft 1 charges in the session of step 2 and flies the
// step-4 flight, both on time.
TEST(Optimized, AnAircraftTooLowForItsFlightSwapsWithAnIdleOneWhoseTaskIsNotDue) {
  auto run = plan_on_grid();
  run->plan.flights = {{0, 1, 1, 4, 1}, {0, 1, 4, 4, 1}};
  run->plan.charges = {{0, 2, 3, 4, 1}};
  DayInputs in = two_vertiports(0, 0);
  start_at(*run, in, 0, 3);  // aircraft 0: 80 %, itinerary 0 ((A, 3) comes first)
  start_at(*run, in, 0, 4);  // aircraft 1: itinerary 1, but at 50 %
  in.fleet.aircraft->back().soc = 0.5;
  in.plan = run;
  OptimizedDispatch policy;
  Rows rows;
  const DayResult r = fly(std::move(in), policy, rows);
  ASSERT_EQ(rows.table(kF).size(), 2u);
  EXPECT_EQ(num(rows.table(kF)[0], kF, "aircraft"), 0.0);
  EXPECT_DOUBLE_EQ(num(rows.table(kF)[0], kF, "command_s"), 600.0);
  EXPECT_EQ(num(rows.table(kF)[1], kF, "aircraft"), 1.0);
  EXPECT_DOUBLE_EQ(num(rows.table(kF)[1], kF, "command_s"), 2400.0);
  ASSERT_EQ(rows.table(DaySimulation::kCharges).size(), 1u);
  EXPECT_EQ(num(rows.table(DaySimulation::kCharges)[0], DaySimulation::kCharges, "aircraft"), 1.0);
  EXPECT_EQ(metric(r, "plan.recovery.swaps"), 1.0);
  EXPECT_EQ(metric(r, "plan.recovery.extra_charges"), 0.0);
  EXPECT_EQ(metric(r, "plan.flights.flown"), 2.0);
  EXPECT_EQ(metric(r, "plan.flight_delay_s.max"), 0.0);
  EXPECT_EQ(metric(r, "plan.charges.started"), 1.0);
  EXPECT_EQ(metric(r, "plan.rejected_commands"), 0.0);
  for (const auto& t : policy.tasks()) {
    EXPECT_TRUE(t.done);
    EXPECT_EQ(t.flown_by, 1 - t.aircraft) << t.due_s;  // each task by the other aircraft
  }
}

// The plan's κ for the flight is 2 levels (40 %), but it uses 40.6 %: the session before it
// charges beyond the plan's level 2 (60 %) to flight + reserve + margin, and the flight leaves
// on time. With the plan's 60 % the host would refuse it.
TEST(Optimized, ASessionChargesLongerWhenItsNextFlightNeedsMore) {
  for (const double margin : {0.005, 0.02}) {
    SCOPED_TRACE(margin);
    auto run = plan_on_grid();
    run->inputs.flight_levels[run->inputs.index(0, 1, 3)] = 2;
    run->plan.charges = {{0, 0, 1, 2, 1}};
    run->plan.flights = {{0, 1, 3, 2, 1}};
    DayInputs in = two_vertiports(0, 0);
    start_at(*run, in, 0, 1);
    in.plan = run;
    OptimizedDispatch policy;
    Rows rows;
    const DayResult r =
        fly(std::move(in), policy, rows, {},
            test::params_map({{"energy_margin", std::to_string(margin * 100) + " %"}}));
    ASSERT_EQ(rows.table(DaySimulation::kCharges).size(), 1u);
    EXPECT_NEAR(num(rows.table(DaySimulation::kCharges)[0], DaySimulation::kCharges, "soc_to"),
                kFlightSoc + 0.2 + margin, 1e-9);
    EXPECT_EQ(metric(r, "plan.recovery.longer_charges"), 1.0);
    EXPECT_EQ(metric(r, "plan.recovery.extra_charges"), 0.0);
    EXPECT_EQ(metric(r, "plan.flights.flown"), 1.0);
    EXPECT_EQ(metric(r, "plan.flight_delay_s.max"), 0.0);
    EXPECT_EQ(metric(r, "plan.rejected_commands"), 0.0);
  }
}

// One aircraft, planned full but at 50 %, nobody to swap with: it charges to what the flight
// needs and flies after (about 203 s late). Where the vertiport has no charger it cannot: the
// host refuses the flight (counted) and it stays pending.
TEST(Optimized, AFlightWhoseAircraftLacksTheEnergyChargesFirstWhereThereIsACharger) {
  for (const int chargers : {2, 0}) {
    SCOPED_TRACE("chargers " + std::to_string(chargers));
    auto run = plan_on_grid();
    run->plan.flights = {{0, 1, 1, 4, 1}};
    DayInputs in = two_vertiports(0, 0);
    in.network.vertiports[0].chargers = chargers;
    start_at(*run, in, 0, 4);
    in.fleet.aircraft->back().soc = 0.5;
    in.plan = run;
    OptimizedDispatch policy;
    Rows rows;
    const DayResult r = fly(std::move(in), policy, rows);
    if (chargers > 0) {
      ASSERT_EQ(rows.table(DaySimulation::kCharges).size(), 1u);
      EXPECT_NEAR(num(rows.table(DaySimulation::kCharges)[0], DaySimulation::kCharges, "soc_to"),
                  kSizedSoc, 1e-9);
      EXPECT_EQ(metric(r, "plan.recovery.extra_charges"), 1.0);
      EXPECT_EQ(metric(r, "plan.flights.flown"), 1.0);
      const double charge_s = (kSizedSoc - 0.5) * kCapacity / 315e3;
      EXPECT_NEAR(metric(r, "plan.flight_delay_s.max"), charge_s, 1.0);
      EXPECT_EQ(metric(r, "plan.late_flights"), 1.0);
      EXPECT_EQ(metric(r, "plan.rejected_commands"), 0.0);
    } else {
      EXPECT_TRUE(rows.table(DaySimulation::kCharges).empty());
      EXPECT_EQ(metric(r, "plan.recovery.extra_charges"), 0.0);
      EXPECT_EQ(metric(r, "plan.flights.pending_at_end"), 1.0);
      EXPECT_GE(metric(r, "plan.rejected_commands"), 1.0);
    }
    EXPECT_EQ(metric(r, "plan.recovery.swaps"), 0.0);
  }
}

// Two departures from (A, 4) at step 1 with one aircraft there: the flows do not balance, and
// the run fails at its first event naming the node.
TEST(Optimized, APlanWhoseFlowsDoNotBalanceIsRefusedNamingTheNode) {
  auto run = plan_on_grid();
  run->plan.flights = {{0, 1, 1, 4, 2}};
  DayInputs in = two_vertiports(0, 0);
  start_at(*run, in, 0, 4);
  in.plan = run;
  OptimizedDispatch policy;
  test::configure(policy, test::params_map(), 1, sdk::ScenarioInfo{"t", "", 1, 0, in.horizon_s});
  FlatCharger charger(315e3);
  DaySimulation day(std::move(in), policy, charger, PhasedFlight{}.calculator());
  try {
    day.run();
    FAIL() << "flew an unbalanced plan";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the plan's flow does not balance at vertiport 0, level "
                                         "4, step 1: 2 departures and sessions, 1 aircraft"),
              std::string::npos)
        << e.what();
  }
}

TEST(Optimized, WithoutAPlanTheRunFailsWithTheReason) {
  DayInputs in = two_vertiports(1, 0);
  OptimizedDispatch policy;
  EXPECT_TRUE(policy.needs_plan());
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, charger, PhasedFlight{}.calculator());
  try {
    day.run();
    FAIL() << "ran without a plan";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("flies a fleet plan"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vertisim::network

namespace vertisim::network {
namespace {

// The drain period flies the next day of the periodic plan: aircraft 0 ends the day at (B, 4),
// where itinerary 1 starts, and aircraft 1 at (A, 4), where itinerary 0 starts, so a day later
// aircraft 1 flies itinerary 0's A -> B flight (step 1 + 18) and aircraft 0 itinerary 1's B -> A
// flight (step 2 + 18), both before the end of the drain hour.
TEST(Optimized, TheDrainPeriodFliesTheNextDayOfThePlanWhereEachItineraryLeadsTo) {
  auto run = plan_on_grid();  // 18 steps of 600 s; τ = 4 steps, κ = 3 levels
  DayInputs in = two_vertiports(0, 0);
  run->plan.initial_idle[4] = 1;      // itinerary 0 at (A, 4)
  run->plan.initial_idle[5 + 4] = 1;  // itinerary 1 at (B, 4)
  run->plan.fleet_size = 2;
  run->plan.flights = {{0, 1, 1, 4, 1},   // itinerary 0: (B, 1) at step 5
                       {1, 0, 2, 4, 1}};  // itinerary 1: (A, 1) at step 6
  run->plan.charges = {{1, 5, 1, 4, 1},   // itinerary 0 ends the day at (B, 4)
                       {0, 6, 1, 4, 1}};  // itinerary 1 ends the day at (A, 4)
  place_as_host(*run, in);
  in.plan = run;
  OptimizedDispatch policy;
  Rows rows;
  const DayResult r = fly(std::move(in), policy, rows);
  EXPECT_EQ(metric(r, "plan.flights.flown"), 2.0);
  EXPECT_EQ(metric(r, "plan.flights.after_horizon"), 2.0);
  std::vector<std::pair<double, double>> next_day;  // (command time, aircraft)
  for (const auto& f : rows.table(kF)) {
    if (num(f, kF, "command_s") >= 3 * 3600.0)
      next_day.emplace_back(num(f, kF, "command_s"), num(f, kF, "aircraft"));
  }
  EXPECT_EQ(next_day, (std::vector<std::pair<double, double>>{{11400.0, 1.0}, {12000.0, 0.0}}));
}

}  // namespace
}  // namespace vertisim::network
