// The plan's profile (core/planning/plan_profile) and the occupancy it is built on
// (sdk::plan_occupancy): a one-aircraft day worked out by hand.
#include <gtest/gtest.h>

#include <vector>

#include "planning/plan_profile.hpp"

namespace vertisim::planning {
namespace {

// Two vertiports, 4 steps of 5 min, 2 levels; flights take 1 step and 1 level, a level charges
// in one step. One aircraft: A -> B in step 0, charges at B in step 1, B -> A in step 2 (a
// repositioning flight: nothing is demanded that way), charges at A in step 3 into the next
// day's step 0, where it departs again.
sdk::RunPlan one_aircraft_day() {
  sdk::RunPlan run;
  sdk::PlanningInputs& in = run.inputs;
  in.vertiports = 2;
  in.steps = 4;
  in.step_s = 300.0;
  in.soc_levels = 2;
  in.reserve_soc = 0.2;
  in.level_soc = 0.4;
  in.flight_demand.assign(16, 0);
  in.flight_demand[in.index(0, 1, 0)] = 1;
  in.flight_steps.assign(16, 1);
  in.flight_levels.assign(16, 1);
  in.charge_time_s = {300.0, 300.0};
  in.chargers = {1, 1};
  in.parking_pads = {2, -1};
  sdk::Plan& p = run.plan;
  p.status = sdk::PlanStatus::optimal;
  p.initial_idle.assign(6, 0);
  p.flights = {{0, 1, 0, 2, 1}, {1, 0, 2, 2, 1}};
  p.charges = {{1, 1, 1, 2, 1}, {0, 3, 1, 2, 1}};
  p.fleet_size = 1;
  return run;
}

TEST(PlanOccupancy, CountsChargingBoardingLandingAndIdleAsThePlannerLimitsDo) {
  const sdk::RunPlan run = one_aircraft_day();
  const sdk::PlanOccupancy occ = sdk::plan_occupancy(run.inputs, run.plan);
  ASSERT_EQ(occ.steps, 4);
  // A: boarding in 0, landing in 2 (arrives in 3), charging in 3. B: landing in 0, charging in
  // 1, boarding in 2. Never idle: every arrival leaves again in its step.
  EXPECT_EQ(occ.ground, (std::vector<int>{1, 0, 1, 1, 1, 1, 1, 0}));
  EXPECT_EQ(occ.charging, (std::vector<int>{0, 0, 0, 1, 0, 1, 0, 0}));
}

TEST(PlanOccupancy, IdleAircraftOccupyAPadEveryStep) {
  sdk::RunPlan run = one_aircraft_day();
  run.plan.initial_idle[1 * 3 + 2] = 2;  // two more aircraft parked at B, level 2, all day
  const sdk::PlanOccupancy occ = sdk::plan_occupancy(run.inputs, run.plan);
  EXPECT_EQ(occ.ground, (std::vector<int>{1, 0, 1, 1, 3, 3, 3, 2}));
}

TEST(PlanOccupancy, RecordsOutsideTheGridAreSkipped) {
  sdk::RunPlan run = one_aircraft_day();
  run.plan.flights.push_back({0, 7, 1, 2, 1});  // no vertiport 7
  run.plan.charges.push_back({1, 9, 0, 1, 1});  // no step 9
  const sdk::PlanOccupancy occ = sdk::plan_occupancy(run.inputs, run.plan);
  EXPECT_EQ(occ.ground, (std::vector<int>{1, 0, 1, 1, 1, 1, 1, 0}));
}

TEST(PlanProfile, FleetAtStartFlightsByPairAndPeaks) {
  const PlanProfile p = plan_profile(one_aircraft_day());
  ASSERT_EQ(p.vertiports, 2);
  // The aircraft starts the day at A, finishing the charge that crosses the day's end.
  EXPECT_EQ(p.fleet_at_start, (std::vector<int>{1, 0}));
  EXPECT_EQ(p.flights_planned, (std::vector<long long>{0, 1, 1, 0}));
  EXPECT_EQ(p.flights_demanded, (std::vector<long long>{0, 1, 0, 0}));
  EXPECT_EQ(p.charger_peak, (std::vector<int>{1, 1}));
  EXPECT_EQ(p.charger_peak_step, (std::vector<int>{3, 1}));
  EXPECT_EQ(p.ground_peak, (std::vector<int>{1, 1}));
  EXPECT_EQ(p.ground_peak_step, (std::vector<int>{0, 0}));
}

}  // namespace
}  // namespace vertisim::planning
