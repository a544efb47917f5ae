// Plans replayed in their own world (`planning.replay`) are flown exactly as planned: the
// consistency test between the fleet planner and the day simulation, on plans of the shipped
// scenarios at several resolutions (the paper scenario at 32 levels and the five-vertiport
// network are replayed by cli_test, which plans them). Each plan is made without a wall-clock
// limit, so a loaded machine only makes the test slower.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "plan_replay.hpp"
#include "temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::TempFolder;

const std::string kScenarios = std::string(VERTISIM_SOURCE_DIR) + "/scenarios/";
const std::string kNoTimeLimit = " --set 'plugins.planner.params.time_limit=1e6 s'";

int plan_fleet(const std::string& plan_output) {
  const std::string key = ": optimal, fleet ";
  const auto at = plan_output.find(key);
  return at == std::string::npos ? -1 : std::stoi(plan_output.substr(at + key.size()));
}

struct Case {
  const char* name;
  const char* scenario;
  const char* sets;  // the plan's grid, given to the plan and to the run
};

class PlanReplay : public testing::TestWithParam<Case> {};

TEST_P(PlanReplay, AVerifiedPlanReplayedIsFlownExactlyAsPlanned) {
  const Case& c = GetParam();
  const TempFolder folder(std::string("replay-") + c.name);
  const std::string plan_dir = (folder.path() / "plan").string();
  const std::string scenario = kScenarios + c.scenario;
  const cli_support::CliResult plan = cli_support::run_cli(
      VERTISIM_CLI, "plan " + scenario + c.sets + kNoTimeLimit + " -o " + plan_dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.output;
  const int fleet = plan_fleet(plan.output);
  ASSERT_GT(fleet, 0) << plan.output;
  plan_replay::expect_exact_replay(VERTISIM_CLI, scenario, c.sets, plan_dir, fleet);
  // Flown with the scenario's own physics (the plan's own wind): everyone served, every planned
  // flight flown, nobody runs empty, no task without its aircraft.
  const cli_support::CliResult run = cli_support::run_cli(
      VERTISIM_CLI, "run " + scenario + c.sets +
                        " --set plugins.dispatch.plugin=dispatch.optimized"
                        " --set plugins.dispatch.params={} --set planning.plan=" +
                        plan_dir + " --no-outputs");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  using plan_replay::summary_value;
  EXPECT_EQ(summary_value(run.output, "plan.flights.flown"),
            summary_value(run.output, "plan.flights.planned"))
      << run.output;
  for (const char* zero : {"passengers.unserved", "safety.energy_exhausted",
                           "plan.tasks_without_rotation", "plan.flights.pending_at_end"})
    EXPECT_EQ(summary_value(run.output, zero), 0.0) << zero << "\n" << run.output;
}

INSTANTIATE_TEST_SUITE_P(
    ShippedScenarios, PlanReplay,
    testing::Values(
        Case{"monterey_k8_10min", "monterey.yaml",
             " --set 'planning.step=10 min' --set planning.soc_levels=8"},
        Case{"monterey_k8", "monterey.yaml", " --set planning.soc_levels=8"},
        Case{"monterey_k16", "monterey.yaml", " --set planning.soc_levels=16"},
        Case{"monterey_120mi_k8", "monterey.yaml",
             " --set 'network.vertiports.1.from.distance=120 mi' --set planning.soc_levels=8"},
        Case{"bay_area_3", "bay-area-3.yaml", ""}),
    [](const testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace

namespace {

// A replay needs a plan-driven dispatch: with the scenario's heuristic it is refused at the key
// that asked for it, before the day runs (bad input: exit 2).
TEST(PlanReplayInput, AReplayWithoutAPlanDrivenDispatchIsRefusedAtItsKey) {
  const cli_support::CliResult r = cli_support::run_cli(
      VERTISIM_CLI, "run " + kScenarios + "monterey.yaml --set planning.replay=true --no-outputs");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--set:1:17: planning.replay: a replay flies a fleet plan, but dispatch "
                          "'dispatch.on_demand' does not fly one"),
            std::string::npos)
      << r.output;
}

}  // namespace
