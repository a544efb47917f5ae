// plan.json: round trip, the fleet at the start of the day (idle plus arcs across the cut),
// located errors for a malformed file, and the check against the scenario's own inputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "planning/plan_file.hpp"
#include "planning/planning_inputs.hpp"
#include "vertisim/sdk/params.hpp"

namespace vertisim::planning {
namespace {

namespace fs = std::filesystem;

// Two vertiports, 10 steps of 5 min, 4 levels; every flight takes 3 steps and 2 levels.
sdk::RunPlan small_plan() {
  sdk::RunPlan run;
  sdk::PlanningInputs& in = run.inputs;
  in.vertiports = 2;
  in.steps = 10;
  in.step_s = 300.0;
  in.soc_levels = 4;
  in.reserve_soc = 0.2;
  in.level_soc = 0.2;
  in.flight_demand.assign(40, 0);
  in.flight_demand[in.index(0, 1, 2)] = 1;
  in.flight_steps.assign(40, 3);
  in.flight_levels.assign(40, 2);
  in.charge_time_s = {300, 300, 600, 900.5};
  in.chargers = {2, -1};
  in.parking_pads = {3, -1};
  sdk::Plan& p = run.plan;
  p.status = sdk::PlanStatus::optimal;
  p.message = "fleet at its \"LP\" bound";
  p.initial_idle.assign(10, 0);
  p.initial_idle[0 * 5 + 4] = 1;  // one at A with level 4
  p.flights = {{0, 1, 2, 4, 1},   // A -> B at step 2, lands at level 2 in step 5
               {1, 0, 8, 2, 1}};  // B -> A at step 8: in the air across the cut, ends step 1
  p.charges = {{1, 5, 2, 4, 1},   // B, step 5, 2 -> 4: 1500.5 s = 6 steps, ends at step 11
               {0, 1, 0, 1, 2}};  // A, step 1, two sessions 0 -> 1
  p.fleet_size = 3;
  p.objective = 3.00002;
  p.rows = 12;
  p.columns = 34;
  p.integer_columns = 30;
  return run;
}

const std::vector<std::string> kIds{"A", "B"};

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("vertisim-plan-file-" + name);
  std::ofstream(p) << text;
  return p;
}

std::string to_json(const sdk::RunPlan& run) {
  std::ostringstream out;
  write_plan_json(run, kIds, out);
  return out.str();
}

TEST(PlanFile, FleetAtStartCountsIdleAircraftAndArcsAcrossTheCut) {
  const auto fleet = sdk::fleet_at_start(small_plan());
  ASSERT_EQ(fleet.size(), 3u);
  EXPECT_EQ(fleet[0].vertiport, 0);  // idle at A, level 4
  EXPECT_EQ(fleet[0].soc_level, 4);
  EXPECT_EQ(fleet[0].available_step, 0);
  EXPECT_EQ(fleet[1].vertiport, 0);  // the B -> A flight of step 8 lands in step 1
  EXPECT_EQ(fleet[1].soc_level, 0);
  EXPECT_EQ(fleet[1].available_step, 1);
  EXPECT_EQ(fleet[2].vertiport, 1);  // the B charge of step 5 ends in step 11 = next day's 1
  EXPECT_EQ(fleet[2].soc_level, 4);
  EXPECT_EQ(fleet[2].available_step, 1);
}

// sdk::arc_end: where each arc of the small plan ends, wrapped into the day or not.
TEST(PlanFile, ArcEndsAreWhereTheFlowsAndTheStartingFleetPutThem) {
  const sdk::RunPlan run = small_plan();
  const sdk::ArcEnd out = sdk::arc_end(run.inputs, run.plan.flights[0]);
  EXPECT_EQ(out.vertiport, 1);
  EXPECT_EQ(out.soc_level, 2);
  EXPECT_EQ(out.length, 3);
  EXPECT_EQ(out.end_step, 5);
  EXPECT_EQ(out.step, 5);
  EXPECT_FALSE(out.crosses_day_end);
  const sdk::ArcEnd back = sdk::arc_end(run.inputs, run.plan.flights[1]);
  EXPECT_EQ(back.vertiport, 0);
  EXPECT_EQ(back.soc_level, 0);
  EXPECT_EQ(back.end_step, 11);
  EXPECT_EQ(back.step, 1);
  EXPECT_TRUE(back.crosses_day_end);
  const sdk::ArcEnd charge = sdk::arc_end(run.inputs, run.plan.charges[0]);
  EXPECT_EQ(charge.vertiport, 1);
  EXPECT_EQ(charge.soc_level, 4);
  EXPECT_EQ(charge.length, 6);
  EXPECT_EQ(charge.step, 1);
  EXPECT_TRUE(charge.crosses_day_end);
  // An unreachable target still lasts one step (charge_steps() is negative there).
  sdk::RunPlan broken = small_plan();
  broken.inputs.charge_time_s[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sdk::arc_end(broken.inputs, broken.plan.charges[0]).length, 1);
}

TEST(PlanFile, TheFullLevelIsExactlyAFullBattery) {
  sdk::PlanningInputs in;
  in.reserve_soc = 0.2;
  for (int k : {8, 11, 22, 32, 44}) {
    in.soc_levels = k;
    in.level_soc = (1.0 - in.reserve_soc) / k;
    EXPECT_EQ(in.soc_of_level(k), 1.0) << k;  // 0.2 + 11 * (0.8 / 11) rounds above 1
    EXPECT_LT(in.soc_of_level(k - 1), 1.0) << k;
  }
}

TEST(PlanFile, RoundTripKeepsEveryField) {
  const sdk::RunPlan run = small_plan();
  const fs::path file = write("round-trip.json", to_json(run));
  const sdk::RunPlan back = read_plan_json(file, kIds);
  EXPECT_EQ(back.plan.status, run.plan.status);
  EXPECT_EQ(back.plan.message, run.plan.message);
  EXPECT_EQ(back.plan.fleet_size, 3);
  EXPECT_DOUBLE_EQ(back.plan.objective, run.plan.objective);
  EXPECT_EQ(back.plan.initial_idle, run.plan.initial_idle);
  ASSERT_EQ(back.plan.flights.size(), 2u);
  EXPECT_EQ(back.plan.flights[1].origin, 1);
  EXPECT_EQ(back.plan.flights[1].departure_step, 8);
  EXPECT_EQ(back.plan.flights[1].soc_level, 2);
  ASSERT_EQ(back.plan.charges.size(), 2u);
  EXPECT_EQ(back.plan.charges[1].count, 2);
  EXPECT_EQ(back.inputs.flight_demand, run.inputs.flight_demand);
  EXPECT_EQ(back.inputs.charge_time_s, run.inputs.charge_time_s);
  EXPECT_EQ(back.inputs.chargers, run.inputs.chargers);
  EXPECT_EQ(back.inputs.parking_pads, run.inputs.parking_pads);
  EXPECT_EQ(to_json(back), to_json(run));  // byte-identical when written again
  fs::remove(file);
}

TEST(PlanFile, MalformedPlanIsLocatedByLineAndKeyPath) {
  std::string text = to_json(small_plan());
  const std::string levels = "\"soc_level\": [4,2]";
  ASSERT_NE(text.find(levels), std::string::npos);
  text.replace(text.find(levels), levels.size(), "\"soc_level\": [4,0]");
  const fs::path file = write("bad-level.json", text);
  try {
    read_plan_json(file, kIds);
    FAIL() << "accepted a departure at level 0";
  } catch (const sdk::ParamError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string() + ":"), std::string::npos) << what;
    EXPECT_NE(what.find("flights.soc_level: entry 1 is 0"), std::string::npos) << what;
  }
  fs::remove(file);
}

TEST(PlanFile, FleetSizeMustMatchTheStateAtStepZero) {
  std::string text = to_json(small_plan());
  text.replace(text.find("\"fleet_size\": 3"), 15, "\"fleet_size\": 4");
  const fs::path file = write("bad-fleet.json", text);
  EXPECT_THROW(read_plan_json(file, kIds), sdk::ParamError);
  fs::remove(file);
}

TEST(PlanFile, OtherVertiportsAreRefused) {
  const fs::path file = write("ids.json", to_json(small_plan()));
  try {
    read_plan_json(file, {"A", "C"});
    FAIL();
  } catch (const sdk::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("vertiport_ids: the plan is for other vertiports"),
              std::string::npos)
        << e.what();
  }
  fs::remove(file);
}

TEST(PlanFile, MismatchNamesTheFirstDifference) {
  const sdk::RunPlan run = small_plan();
  sdk::PlanningInputs scenario = run.inputs;
  EXPECT_TRUE(plan_mismatch(run.inputs, scenario, kIds).empty());
  scenario.flight_demand[scenario.index(1, 0, 7)] = 2;
  auto why = plan_mismatch(run.inputs, scenario, kIds);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(why[0], "flight demand B -> A in step 7: plan 0, scenario 2");
  scenario = run.inputs;
  scenario.parking_pads = {3, 20};
  why = plan_mismatch(run.inputs, scenario, kIds);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(why[0], "parking pads at B: plan no limit, scenario 20");
  scenario.parking_pads.clear();  // a plan made with limits does not fit a scenario without
  why = plan_mismatch(run.inputs, scenario, kIds);
  ASSERT_FALSE(why.empty());
  EXPECT_EQ(why[0], "parking pads at A: plan 3, scenario no limit");
  scenario = run.inputs;
  scenario.soc_levels = 8;
  why = plan_mismatch(run.inputs, scenario, kIds);
  ASSERT_FALSE(why.empty());
  EXPECT_EQ(why[0].rfind("soc_levels", 0), 0u) << why[0];
}

TEST(PlanFile, PlanningInputsReadBackAsWritten) {
  const sdk::PlanningInputs in = small_plan().inputs;
  std::ostringstream out;
  write_planning_inputs_json(in, out);
  const fs::path file = write("inputs.json", out.str());
  const sdk::PlanningInputs back = read_planning_inputs_json(file);
  EXPECT_EQ(back.steps, in.steps);
  EXPECT_EQ(back.flight_steps, in.flight_steps);
  EXPECT_EQ(back.flight_levels, in.flight_levels);
  EXPECT_EQ(back.charge_time_s, in.charge_time_s);
  fs::remove(file);
}

// Values the reader used to accept (issue 14): a reserve of 100 %, levels of 100 %, a step of
// 1e300 s. Each is a located ParamError naming the key, with the range.
TEST(PlanFile, PlanningInputsOutOfRangeAreRefused) {
  const sdk::PlanningInputs in = small_plan().inputs;
  std::ostringstream out;
  write_planning_inputs_json(in, out);
  const std::string good = out.str();
  struct Case {
    std::string key, value, words;
  };
  const Case cases[] = {
      {"reserve_soc", "1", "reserve_soc: value 1 is out of range; expected between 0 and 0.99"},
      {"level_soc", "1", "level_soc: reserve_soc + soc_levels x level_soc is 4.2"},
      {"step_s", "1e300",
       "step_s: value 1e300 is out of range; expected between 0.001 and "
       "86400 s"},
      {"step_s", "0.0001", "step_s: value 0.0001 is out of range"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const std::string key = "\"" + c.key + "\": ";
    const std::size_t at = text.find(key);
    ASSERT_NE(at, std::string::npos) << c.key;
    const std::size_t end = text.find_first_of(",\n", at + key.size());
    text.replace(at + key.size(), end - at - key.size(), c.value);
    const fs::path file = write("bad-inputs.json", text);
    try {
      read_planning_inputs_json(file);
      ADD_FAILURE() << c.key << " = " << c.value << " accepted";
    } catch (const sdk::ParamError& e) {
      EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file.string() + ":"), std::string::npos) << e.what();
    }
    fs::remove(file);
  }
}

}  // namespace
}  // namespace vertisim::planning
