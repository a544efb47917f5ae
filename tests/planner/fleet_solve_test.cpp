// The stages of the fleet-size solve (plugins/planner/fleet_milp/fleet_solve.hpp) run one by
// one on hand-sized instances: what each stage decides and what it leaves for the next.

#include "fleet_solve.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fake_clock.hpp"
#include "fleet_milp.hpp"
#include "planner_instances.hpp"
#include "planner_test_support.hpp"

namespace vertisim::plugins::planner {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(FleetSolve, ValidateRejectsBadInputsAndOptionsWithTheReason) {
  const MilpOptions opt = options();
  {
    sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
    in.flight_steps.pop_back();
    FleetSolve solve(in, opt);
    EXPECT_FALSE(solve.validate());
    EXPECT_TRUE(solve.finished());
    const MilpReport r = solve.finalise();
    EXPECT_EQ(r.plan.status, sdk::PlanStatus::error);
    EXPECT_TRUE(contains(r.plan.message, "invalid planning inputs: flight_steps has"))
        << r.plan.message;
  }
  {
    const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
    MilpOptions zero = opt;
    zero.time_limit_s = 0.0;
    FleetSolve solve(in, zero);
    EXPECT_FALSE(solve.validate());
    EXPECT_EQ(solve.report().plan.status, sdk::PlanStatus::error);
    EXPECT_TRUE(contains(solve.report().plan.message, "invalid options"))
        << solve.report().plan.message;
  }
  {
    sdk::PlanningInputs in = shuttle(4, 1, {900.0, 900.0, 900.0, 900.0});
    in.flight_levels[in.index(0, 1, 5)] = 5;  // κ = 5 > K = 4
    FleetSolve solve(in, opt);
    EXPECT_FALSE(solve.validate());
    EXPECT_EQ(solve.report().plan.status, sdk::PlanStatus::infeasible);
    EXPECT_TRUE(contains(solve.report().plan.message, "kappa = 5")) << solve.report().plan.message;
  }
  const sdk::PlanningInputs good = shuttle(2, 1, {1800.0, 1800.0});
  FleetSolve solve(good, opt);
  EXPECT_TRUE(solve.validate());
  EXPECT_FALSE(solve.finished());
}

// Below K = 24 there is no coarse pass: nothing is lifted, no incumbent comes from it.
TEST(FleetSolve, NoCoarsePassBelowTwentyFourLevels) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  const MilpOptions opt = options();
  FleetSolve solve(in, opt);
  ASSERT_TRUE(solve.validate());
  solve.coarse_pass();
  ASSERT_TRUE(solve.root_lp());
  solve.fleet_bounds();
  solve.use_coarse_schedule();
  EXPECT_FALSE(solve.has_incumbent());
  EXPECT_EQ(solve.report().coarse_fleet, -1);
  EXPECT_EQ(solve.report().coarse_s, 0.0);
}

TEST(FleetSolve, RootLpAndFleetBoundsGiveTheFleetAndFlightsBounds) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  const MilpOptions opt = options();
  const int energy_free = energy_free_fleet_bound(in);  // before build() takes the solver lock
  FleetSolve solve(in, opt);
  ASSERT_TRUE(solve.validate());
  ASSERT_TRUE(solve.build());
  EXPECT_EQ(solve.report().energy_free_bound, energy_free);
  EXPECT_GT(solve.report().plan.rows, 0);
  ASSERT_TRUE(solve.root_lp()) << solve.report().plan.message;
  const double root = solve.report().lp_bound;
  EXPECT_GT(root, 2.0);
  EXPECT_LE(root, 3.0 + 48e-5 + 1e-9);
  EXPECT_DOUBLE_EQ(solve.bound(), root);
  solve.fleet_bounds();
  const MilpReport& r = solve.report();
  EXPECT_GT(r.fleet_lp_bound, 2.0);
  EXPECT_LE(r.fleet_lp_bound, 3.0 + 1e-9);
  EXPECT_EQ(solve.fleet_lower_bound(), 3);
  EXPECT_EQ(r.fleet_lower_bound, 3);
  EXPECT_EQ(solve.flights_lower_bound(), 48);  // the demand: 24 each way
  EXPECT_EQ(r.flights_lower_bound, 48);
  EXPECT_NEAR(solve.bound(), 3 + 48e-5, 1e-12);
  EXPECT_FALSE(solve.has_incumbent());
}

TEST(FleetSolve, SearchAtTheFleetBoundFindsTheKnownOptimum) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  const MilpOptions opt = options();
  FleetSolve solve(in, opt);
  ASSERT_TRUE(solve.validate() && solve.root_lp());
  solve.fleet_bounds();
  EXPECT_FALSE(solve.search_at_fleet(solve.fleet_lower_bound()));  // the search is over
  EXPECT_TRUE(solve.has_incumbent());
  EXPECT_TRUE(solve.proven()) << solve.how();
  EXPECT_EQ(solve.report().plan.fleet_size, 3);
  EXPECT_EQ(flights_of(solve.report().plan), 48);
  const MilpReport r = solve.finalise();
  EXPECT_EQ(r.plan.status, sdk::PlanStatus::optimal) << r.plan.message;
  EXPECT_TRUE(r.verification.empty());
  EXPECT_TRUE(verify_plan(in, r.plan).empty());
}

// One aircraft fewer than the bound: the fixed-fleet LP is infeasible, the stage says "go on
// with the next fleet" and the proven fleet bound rises to the searched fleet + 1.
TEST(FleetSolve, SearchBelowTheBoundProvesThatFleetInfeasible) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  const MilpOptions opt = options();
  FleetSolve solve(in, opt);
  ASSERT_TRUE(solve.validate() && solve.root_lp());
  solve.fleet_bounds();
  EXPECT_TRUE(solve.search_at_fleet(2));
  EXPECT_EQ(solve.report().fleet_lower_bound, 3);
  EXPECT_FALSE(solve.has_incumbent());
  EXPECT_GE(solve.bound(), 3.0);
}

TEST(FleetSolve, PlainBranchAndCutFindsTheSameOptimum) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  const MilpOptions opt = options(Formulation::plain);
  FleetSolve solve(in, opt);
  ASSERT_FALSE(solve.strengthened());
  ASSERT_TRUE(solve.validate() && solve.root_lp());
  EXPECT_TRUE(solve.branch_and_cut());
  EXPECT_TRUE(solve.proven());
  const MilpReport r = solve.finalise();
  ASSERT_EQ(r.plan.status, sdk::PlanStatus::optimal) << r.plan.message;
  EXPECT_EQ(r.plan.fleet_size, 3);
  EXPECT_EQ(flights_of(r.plan), 48);
}

// κ = K = 2 and two flights each way per hour need 96 full sessions a day; one charger per
// vertiport gives 48 session-steps. Two departures from A in step 0 need two pads there in that
// step. The LP relaxation is infeasible in both cases, and the diagnosis says which limit.
TEST(FleetSolve, DiagnosisNamesChargersOrParking) {
  const MilpOptions opt = options();
  {
    sdk::PlanningInputs in = shuttle(2, 2, {1800.0, 1800.0}, 2);
    in.chargers = {1, 1};
    FleetSolve solve(in, opt);
    ASSERT_TRUE(solve.validate());
    EXPECT_FALSE(solve.root_lp());
    const std::string m = solve.report().plan.message;
    EXPECT_EQ(solve.report().plan.status, sdk::PlanStatus::infeasible);
    EXPECT_TRUE(contains(m, "infeasible: the LP relaxation is infeasible")) << m;
    EXPECT_TRUE(contains(m, "without the charger limits it is feasible")) << m;
    EXPECT_FALSE(contains(m, "parking")) << m;
  }
  {
    sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
    in.flight_demand[in.index(0, 1, 0)] = 2;
    in.flight_demand[in.index(1, 0, 0)] = 2;
    in.parking_pads = {1, -1};
    FleetSolve solve(in, opt);
    ASSERT_TRUE(solve.validate());
    ASSERT_TRUE(solve.build());
    // The stage alone: the LP is infeasible with the parking rows and feasible without them.
    EXPECT_TRUE(
        contains(solve.diagnose_infeasibility(), "without the parking limits it is feasible"));
  }
  {
    sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
    in.flight_demand[in.index(0, 1, 0)] = 2;
    in.flight_demand[in.index(1, 0, 0)] = 2;
    in.parking_pads = {1, -1};
    FleetSolve solve(in, opt);
    ASSERT_TRUE(solve.validate());
    EXPECT_FALSE(solve.root_lp());
    const std::string m = solve.report().plan.message;
    EXPECT_TRUE(contains(m, "without the parking limits it is feasible")) << m;
    EXPECT_FALSE(contains(m, "charger")) << m;
  }
}

// ---------------------------------------------------------------------------------------------
// The time limit (docs/optimizer.md, "Time limit"), on a clock the test moves: the deadline
// passes at a chosen moment, not after some seconds of a machine that may be loaded.

// A deadline that has passed before any solver stage: nothing is solved, and the message names
// the stage it kept from starting. K = 32 would start with the coarse pass: it is skipped too.
TEST(FleetSolve, PassedDeadlineStartsNoSolverStage) {
  test::FakeClock clock;
  clock.tick(1000.0);  // every reading after the first is past the deadline
  MilpOptions opt = options();
  opt.time_limit_s = 60.0;
  opt.clock = clock.function();
  test::PaperInstanceOptions o;
  o.levels = 32;
  const MilpReport r = solve_fleet_milp_report(test::paper_instance(o), opt);
  EXPECT_EQ(r.plan.status, sdk::PlanStatus::time_limit_no_solution);
  EXPECT_TRUE(contains(r.plan.message, "time limit (60 s) reached before building the model"))
      << r.plan.message;
  EXPECT_EQ(r.lp_solves, 0);
  EXPECT_EQ(r.cbc_runs, 0);
  EXPECT_EQ(r.coarse_s, 0.0);
  EXPECT_EQ(r.plan.rows, 0);  // not even built
}

// The same stage by stage: once the deadline has passed, root_lp and search_at_fleet start no
// LP and no branch and cut.
TEST(FleetSolve, StagesAfterTheDeadlineDoNotStart) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  test::FakeClock clock;
  MilpOptions opt = options();
  opt.time_limit_s = 60.0;
  opt.clock = clock.function();
  {
    FleetSolve solve(in, opt);
    ASSERT_TRUE(solve.validate() && solve.build());
    const int lps = solve.report().lp_solves;  // the energy-free LP
    clock.jump(61.0);
    EXPECT_FALSE(solve.root_lp());
    const MilpReport r = solve.finalise();
    EXPECT_EQ(r.plan.status, sdk::PlanStatus::time_limit_no_solution);
    EXPECT_TRUE(contains(r.plan.message, "reached before the root LP")) << r.plan.message;
    EXPECT_EQ(r.lp_solves, lps);
  }
  {
    FleetSolve solve(in, opt);
    ASSERT_TRUE(solve.validate() && solve.root_lp());
    solve.fleet_bounds();
    const MilpReport before = solve.report();
    clock.jump(61.0);
    EXPECT_FALSE(solve.searching());
    EXPECT_FALSE(solve.search_at_fleet(solve.fleet_lower_bound()));
    const MilpReport r = solve.finalise();
    EXPECT_EQ(r.lp_solves, before.lp_solves);
    EXPECT_EQ(r.cbc_runs, 0);
    EXPECT_EQ(r.plan.status, sdk::PlanStatus::time_limit_no_solution);
    EXPECT_TRUE(contains(r.plan.message, "without an integer solution")) << r.plan.message;
  }
}

// The deadline passes during the root LP (500 simplex iterations into it): CLP's deadline
// handler stops it, and the solve ends there.
TEST(FleetSolve, DeadlineDuringTheRootLpStopsIt) {
  test::PaperInstanceOptions o;
  o.levels = 4;
  const sdk::PlanningInputs in = test::paper_instance(o);
  test::FakeClock clock;
  MilpOptions opt = options();
  opt.time_limit_s = 5.0;
  opt.clock = clock.function();
  FleetSolve solve(in, opt);
  ASSERT_TRUE(solve.validate() && solve.build());
  const MilpReport built = solve.report();
  EXPECT_EQ(built.lp_stopped, 0);
  clock.tick(0.01);
  EXPECT_FALSE(solve.root_lp());
  const MilpReport r = solve.finalise();
  EXPECT_EQ(r.plan.status, sdk::PlanStatus::time_limit_no_solution);
  EXPECT_TRUE(contains(r.plan.message, "while solving the root LP")) << r.plan.message;
  EXPECT_EQ(r.lp_solves, built.lp_solves + 1);
  EXPECT_EQ(r.lp_stopped, 1);
  EXPECT_GE(r.lp_deadline_stops, 1);
}

// A three-vertiport instance whose branch and cut runs thousands of nodes. The deadline passes
// in the tree search, 30 000 clock readings after it starts: CBC's deadline handler stops the
// search, and nothing is claimed proven from it. CBC's and CLP's own limits count real seconds
// (as many as the fake clock has left), so the fake 300 s is far beyond the 3-4 s the readings
// take at load 9 on 2 cores: those limits never come first.
TEST(FleetSolve, DeadlineDuringBranchAndCutStopsTheSearch) {
  const sdk::PlanningInputs in = test::random_instance(28, 3, 16, 5, true);
  test::FakeClock clock;
  MilpOptions opt = options(Formulation::plain);
  opt.time_limit_s = 300.0;
  opt.clock = clock.function();
  FleetSolve solve(in, opt);
  ASSERT_TRUE(solve.validate() && solve.root_lp()) << solve.report().plan.message;
  clock.tick(1e-2);
  EXPECT_TRUE(solve.branch_and_cut());
  EXPECT_FALSE(solve.proven());
  const MilpReport r = solve.finalise();
  EXPECT_EQ(r.cbc_runs, 1);
  EXPECT_EQ(r.cbc_stopped, 1);
  EXPECT_GE(r.cbc_deadline_stops, 1);
  EXPECT_TRUE(r.plan.status == sdk::PlanStatus::feasible ||
              r.plan.status == sdk::PlanStatus::time_limit_no_solution)
      << sdk::to_string(r.plan.status) << ": " << r.plan.message;
  EXPECT_TRUE(contains(r.plan.message, "time limit")) << r.plan.message;
  if (r.plan.status == sdk::PlanStatus::feasible) {
    EXPECT_TRUE(r.verification.empty());
    EXPECT_LT(r.plan.best_bound, r.plan.objective);
  }
}

}  // namespace
}  // namespace vertisim::plugins::planner
