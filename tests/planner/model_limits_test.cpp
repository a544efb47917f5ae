// The planner's size limits and its deadline inside model building (issue 14, item 1): the size
// estimate matches the model built, models beyond the stated limits are refused before anything
// is built, and building stops at the deadline. Every deadline here is on the fake clock, so no
// test depends on the machine's speed or load.

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "fake_clock.hpp"
#include "fleet_bounds.hpp"
#include "fleet_milp.hpp"
#include "fleet_model.hpp"
#include "planner_instances.hpp"
#include "planner_test_support.hpp"

namespace vertisim::plugins::planner {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ModelLimits, EstimateMatchesTheBuiltModel) {
  std::vector<sdk::PlanningInputs> instances;
  for (int levels : {8, 16, 32}) {
    test::PaperInstanceOptions o;
    o.levels = levels;
    o.chargers = 2;
    instances.push_back(test::paper_instance(o));
  }
  test::PaperInstanceOptions three;
  three.vertiports = 3;
  three.levels = 8;
  instances.push_back(test::paper_instance(three));
  instances.back().parking_pads.assign(3, 4);
  for (const sdk::PlanningInputs& in : instances)
    for (Formulation f : {Formulation::strengthened, Formulation::plain}) {
      const MilpOptions opt = options(f);
      const ModelSize z = estimate_model_size(in, opt);
      const BuiltModel bm = build_model(in, opt);
      ASSERT_FALSE(bm.out_of_time);
      EXPECT_EQ(z.rows, bm.m.rows()) << to_string(f) << ", " << in.soc_levels << " levels";
      EXPECT_EQ(z.columns, bm.m.columns()) << to_string(f) << ", " << in.soc_levels << " levels";
      const auto nonzeros = static_cast<std::int64_t>(bm.m.index.size());
      EXPECT_GE(z.nonzeros, nonzeros);  // entries on one row merge only in the built model
      EXPECT_LE(z.nonzeros, nonzeros + nonzeros / 20) << "the estimate is an upper bound, close";
    }
}

// `vertisim plan --set planning.step="1 s"`: 86 400 steps.
TEST(ModelLimits, OneSecondStepsAreRefusedBeforeBuilding) {
  sdk::PlanningInputs in = test::blank_instance(2, 86400, 8, 300, 3, 1.0);
  in.charge_time_s = test::taper_gammas(8);
  for (int t = 0; t < in.steps; t += 300) in.flight_demand[in.index(0, 1, t)] = 1;
  test::FakeClock clock;
  MilpOptions opt = options();
  opt.time_limit_s = 10.0;
  opt.clock = clock.function();
  const MilpReport r = solve_fleet_milp_report(in, opt);
  EXPECT_EQ(r.plan.status, sdk::PlanStatus::error);
  EXPECT_TRUE(contains(r.plan.message, "model too large")) << r.plan.message;
  EXPECT_TRUE(contains(r.plan.message, "limit of 4000000 columns")) << r.plan.message;
  EXPECT_TRUE(contains(r.plan.message, "86400 steps")) << r.plan.message;
  EXPECT_EQ(r.plan.columns, 0);
  EXPECT_EQ(r.lp_solves, 0);
  EXPECT_EQ(r.build_s, 0.0);
}

// `--inputs` with step_s: 0.001: every charge session lasts millions of steps.
TEST(ModelLimits, TinyStepsAreRefusedOnTheirNonzeros) {
  test::PaperInstanceOptions o;
  o.levels = 8;
  o.chargers = 2;
  sdk::PlanningInputs in = test::paper_instance(o);
  in.step_s = 0.001;
  const MilpReport r = solve_fleet_milp_report(in, options());
  EXPECT_EQ(r.plan.status, sdk::PlanStatus::error);
  EXPECT_TRUE(contains(r.plan.message, "limit of 40000000 nonzeros")) << r.plan.message;
  EXPECT_EQ(r.plan.columns, 0);
}

// `--levels 1000`.
TEST(ModelLimits, LevelsBeyondTheLimitAreRefused) {
  test::PaperInstanceOptions o;
  o.levels = 1000;
  const sdk::PlanningInputs in = test::paper_instance(o);
  const MilpReport r = solve_fleet_milp_report(in, options());
  EXPECT_EQ(r.plan.status, sdk::PlanStatus::error);
  EXPECT_TRUE(contains(r.plan.message, "soc_levels 1000 exceeds the planner's limit of 256"))
      << r.plan.message;
  EXPECT_EQ(r.coarse_s, 0.0);  // refused before the coarse pass too
}

TEST(ModelLimits, LoweredLimitsRefuseASmallModel) {
  const sdk::PlanningInputs in = test::paper_instance({.levels = 8});
  MilpOptions opt = options();
  opt.max_rows = 100;
  const MilpReport r = solve_fleet_milp_report(in, opt);
  EXPECT_EQ(r.plan.status, sdk::PlanStatus::error);
  EXPECT_TRUE(contains(r.plan.message, "limit of 100 rows")) << r.plan.message;
  opt = options();
  EXPECT_EQ(model_size_problem(in, opt), "");
}

TEST(ModelLimits, StepsBeyondAWeekOrNotFiniteAreInvalidInputs) {
  for (double step : {1e300, 604801.0, std::numeric_limits<double>::infinity(), 0.0, -5.0}) {
    sdk::PlanningInputs in = test::paper_instance({.levels = 8});
    in.step_s = step;
    const sdk::Plan plan = solve_fleet_milp(in, options());
    EXPECT_EQ(plan.status, sdk::PlanStatus::error) << step;
    EXPECT_TRUE(contains(plan.message, "step_s must lie in (0, 604800] s")) << plan.message;
  }
}

// The clock is read while the model is built: a deadline that passes part-way stops building.
TEST(ModelLimits, BuildingStopsAtTheDeadline) {
  const sdk::PlanningInputs in = test::paper_instance({.levels = 16});
  test::FakeClock clock;
  clock.tick(1.0);  // one second per reading
  const Deadline deadline(5.5, clock.function());
  const BuiltModel bm = build_model(in, options(), deadline);
  EXPECT_TRUE(bm.out_of_time);
  const BuiltModel full = build_model(in, options());
  EXPECT_LT(bm.m.columns(), full.m.columns());
  EXPECT_LE(clock.now(), 8.0);  // it stopped at the first reading past the deadline
}

// Through the solve: the plain form builds without an energy-free LP before it, so the fake
// clock's readings before building are few and fixed.
TEST(ModelLimits, SolveReportsTheDeadlineWhileBuilding) {
  const sdk::PlanningInputs in = test::paper_instance({.levels = 16});
  test::FakeClock clock;
  clock.tick(1.0);
  MilpOptions opt = options(Formulation::plain);
  opt.time_limit_s = 6.5;
  opt.clock = clock.function();
  const MilpReport r = solve_fleet_milp_report(in, opt);
  EXPECT_EQ(r.plan.status, sdk::PlanStatus::time_limit_no_solution) << r.plan.message;
  EXPECT_TRUE(contains(r.plan.message, "time limit (6.5 s) reached while building the model"))
      << r.plan.message;
  EXPECT_EQ(r.lp_solves, 0);
  EXPECT_EQ(r.cbc_runs, 0);
}

TEST(ModelLimits, EnergyFreeLpDoesNotStartAfterTheDeadline) {
  const sdk::PlanningInputs in = test::paper_instance({.levels = 8});
  test::FakeClock clock;
  const Deadline deadline(1.0, clock.function());
  clock.jump(2.0);
  MilpReport rep;
  EXPECT_EQ(energy_free_lp(in, deadline, &rep), -1.0);
  EXPECT_EQ(rep.lp_solves, 0);
}

}  // namespace
}  // namespace vertisim::plugins::planner
