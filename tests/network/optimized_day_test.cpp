// dispatch.optimized in the day simulation, on hand-made plans: best-fit assignment by SoC,
// holding until the planned time, the rule when behind plan, charge sessions to the planned
// level (and skipped when not needed), and the adherence metrics.

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "network/day_simulation.hpp"
#include "network_test_support.hpp"
#include "optimized.hpp"
#include "plugin_test_support.hpp"

namespace vertisim::network {
namespace {

using plugins::OptimizedDispatch;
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

DayResult fly(DayInputs in, OptimizedDispatch& policy, Rows& rows,
              const PhasedFlight& flight = {}) {
  FlatCharger charger(315e3);
  test::configure(policy, test::params_map(), 1, sdk::ScenarioInfo{"t", "", 1, 0, in.horizon_s});
  DaySimulation day(std::move(in), policy, charger, flight.calculator(), &rows);
  DayResult r = day.run();
  EXPECT_TRUE(r.audit.passed) << r.audit.failures.front();
  return r;
}

TEST(Optimized, BestFitLeavesTheFullAircraftForTheFlightThatNeedsItAndHoldsUntilItsTime) {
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
}

TEST(Optimized, BehindPlanAFlightLeavesAsSoonAsAnEligibleAircraftIsIdleThere) {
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
}

TEST(Optimized, ChargesToThePlannedLevelAndSkipsASessionNoLongerNeeded) {
  auto run = plan_on_grid();
  run->plan.charges = {{0, 0, 1, 4, 1},   // at 0 s: 40 % -> 100 %
                       {0, 1, 1, 4, 1}};  // at 600 s: the aircraft is busy, then already full
  run->plan.flights = {{0, 1, 3, 4, 1}};  // A -> B at 1800 s needs the full battery
  DayInputs in = two_vertiports(0, 0);
  start_at(*run, in, 0, 1);  // 40 %
  in.passengers = {{1000, 0, 1}};
  in.plan = run;
  OptimizedDispatch policy;
  Rows rows;
  const DayResult r = fly(std::move(in), policy, rows);
  ASSERT_EQ(rows.table(DaySimulation::kCharges).size(), 1u);
  EXPECT_DOUBLE_EQ(num(rows.table(DaySimulation::kCharges)[0], DaySimulation::kCharges, "soc_to"),
                   1.0);
  EXPECT_EQ(metric(r, "plan.charges.started"), 1.0);
  EXPECT_EQ(metric(r, "plan.charges.skipped"), 1.0);
  EXPECT_EQ(metric(r, "plan.flights.flown"), 1.0);
  EXPECT_EQ(metric(r, "plan.flight_delay_s.max"), 0.0);
  EXPECT_EQ(metric(r, "passengers.unserved"), 0.0);
  EXPECT_EQ(metric(r, "plan.tasks_without_rotation"), 0.0);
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
