// planner.fleet_milp as a plugin: parameters read the way the host passes them, plan() solving.

#include "planner_plugin.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>

#include "planner_instances.hpp"
#include "vertisim/sdk/params.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::plugins::planner {
namespace {

sdk::ParamNode params_map(std::initializer_list<std::pair<std::string, std::string>> scalars = {}) {
  sdk::ParamNode node = sdk::ParamNode::make_map();
  for (const auto& [key, value] : scalars) node.set(key, sdk::ParamNode::make_scalar(value));
  return node;
}

// Configures the way the host does, then rejects keys the plugin did not read.
void configure(FleetMilpPlanner& planner, const sdk::ParamNode& node, std::uint64_t seed = 7) {
  const sdk::Params params(node, "plugins.planner.params");
  const sdk::ScenarioInfo scenario{"test", "", 7, 0, 86400.0};
  const sdk::PluginContext context{params, {}, scenario, "plugins.planner", seed};
  planner.configure(context);
  params.check_no_unknown_keys();
}

TEST(FleetMilpPlanner, DefaultsMatchTheDesign) {
  FleetMilpPlanner planner;
  configure(planner, params_map(), 42);
  const MilpOptions& o = planner.options();
  EXPECT_DOUBLE_EQ(o.time_limit_s, 60.0);
  EXPECT_DOUBLE_EQ(o.relative_gap, 0.0);
  EXPECT_EQ(o.threads, 1);
  EXPECT_EQ(o.seed, 42u);  // the plugin's own stream seed
  EXPECT_DOUBLE_EQ(o.flight_weight, 1e-5);
  EXPECT_EQ(o.formulation, Formulation::strengthened);
  EXPECT_EQ(o.log_level, 1);
  EXPECT_TRUE(o.model_file.empty());
  EXPECT_TRUE(o.coarse_first);
  EXPECT_TRUE(o.count_boundary_aircraft);
  EXPECT_TRUE(o.forbid_below_reserve);
}

TEST(FleetMilpPlanner, ReadsItsParameters) {
  FleetMilpPlanner planner;
  configure(planner, params_map({{"time_limit", "2 min"},
                                 {"relative_gap", "1 %"},
                                 {"threads", "2"},
                                 {"seed", "9"},
                                 {"flight_weight", "0.001"},
                                 {"formulation", "plain"},
                                 {"log_level", "0"},
                                 {"model_file", "out/model.mps"},
                                 {"coarse_first", "false"}}));
  const MilpOptions& o = planner.options();
  EXPECT_DOUBLE_EQ(o.time_limit_s, 120.0);
  EXPECT_DOUBLE_EQ(o.relative_gap, 0.01);
  EXPECT_EQ(o.threads, 2);
  EXPECT_EQ(o.seed, 9u);
  EXPECT_DOUBLE_EQ(o.flight_weight, 0.001);
  EXPECT_EQ(o.formulation, Formulation::plain);
  EXPECT_EQ(o.log_level, 0);
  EXPECT_EQ(o.model_file, "out/model.mps");
  EXPECT_FALSE(o.coarse_first);
}

TEST(FleetMilpPlanner, RejectsBadParameters) {
  FleetMilpPlanner planner;
  EXPECT_THROW(configure(planner, params_map({{"formulation", "fancy"}})), sdk::ParamError);
  EXPECT_THROW(configure(planner, params_map({{"time_limit", "0 s"}})), sdk::ParamError);
  EXPECT_THROW(configure(planner, params_map({{"threads", "0"}})), sdk::ParamError);
  EXPECT_THROW(configure(planner, params_map({{"time_limt", "5 s"}})), sdk::ParamError);  // typo
  EXPECT_THROW(configure(planner, params_map({{"time_limit", "1e300 s"}})), sdk::ParamError);
  // model_file naming a folder is refused when configured, with the folder named.
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "vertisim-planner-model-folder";
  std::filesystem::create_directories(folder);
  try {
    configure(planner, params_map({{"model_file", folder.string()}}));
    ADD_FAILURE() << "a folder was accepted as model_file";
  } catch (const sdk::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, not a file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(folder);
}

TEST(FleetMilpPlanner, PlansAndVerifies) {
  FleetMilpPlanner planner;
  configure(planner, params_map({{"log_level", "0"}}));
  sdk::PlanningInputs in = test::blank_instance(2, 24, 2, 1, 1, 3600.0);
  for (int t = 0; t < 24; ++t) {
    in.flight_demand[in.index(0, 1, t)] = 1;
    in.flight_demand[in.index(1, 0, t)] = 1;
  }
  in.charge_time_s = {1800.0, 1800.0};
  sdk::FleetPlanner& base = planner;
  const sdk::Plan plan = base.plan(in);
  ASSERT_EQ(plan.status, sdk::PlanStatus::optimal) << plan.message;
  EXPECT_EQ(plan.fleet_size, 3);
  EXPECT_TRUE(planner.last_report().verification.empty());
  EXPECT_TRUE(verify_plan(in, plan).empty());
  EXPECT_GT(planner.last_report().lp_bound, 0.0);
}

}  // namespace
}  // namespace vertisim::plugins::planner
