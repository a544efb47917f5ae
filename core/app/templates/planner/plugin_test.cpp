// Unit test of @NAME@: configured as the host configures it
// (vertisim/sdk/testing.hpp), then
// given a tiny planning grid.
#include <gtest/gtest.h>

#include "@MODEL@.hpp"
#include "vertisim/sdk/testing.hpp"

namespace {

namespace sdk = vertisim::sdk;
namespace kit = vertisim::sdk::testing;
using @MODEL@_plugin::@CLASS@;

TEST(@CLASS@, ReadsTheDemandOfTheGrid) {
  @CLASS@ planner;
  kit::configure(planner, kit::params({{"time_limit", "10 s"}}));
  sdk::PlanningInputs inputs;
  inputs.vertiports = 2;
  inputs.steps = 4;
  inputs.soc_levels = 8;
  inputs.level_soc = 0.1;
  inputs.flight_demand.assign(2 * 2 * 4, 0);
  inputs.flight_demand[inputs.index(0, 1, 2)] = 3;
  const sdk::Plan plan = planner.plan(inputs);
  EXPECT_EQ(plan.status, sdk::PlanStatus::infeasible);
  EXPECT_NE(plan.message.find("3 flights"), std::string::npos) << plan.message;
}

TEST(@CLASS@, ReportsInconsistentInputs) {
  @CLASS@ planner;
  kit::configure(planner);
  EXPECT_EQ(planner.plan({}).status, sdk::PlanStatus::error);
}

}  // namespace
