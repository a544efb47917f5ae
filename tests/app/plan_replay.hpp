#pragma once
// The consistency check between the optimizer and the simulator (docs/architecture.md §5.5,
// "Replay"): a verified plan flown by dispatch.optimized with `planning.replay: true` must fly
// every planned flight in its planned step, serve every passenger, need no recovery and keep
// every aircraft above the reserve. Used by the tests that make plans.

#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace plan_replay {

// The value printed after `name` in a run summary line ("  passengers.unserved   0"); -1 when
// the line is missing.
inline double summary_value(const std::string& output, const std::string& name) {
  const auto at = output.find("  " + name + " ");
  if (at == std::string::npos) return -1.0;
  return std::stod(output.substr(at + name.size() + 2));
}

// Runs `scenario` (with `sets`, the plan's grid) flying `plan_dir` in replay and checks it
// flew exactly as planned with `fleet` aircraft. Returns the run's output.
inline std::string expect_exact_replay(const std::string& cli, const std::string& scenario,
                                       const std::string& sets, const std::string& plan_dir,
                                       int fleet) {
  const cli_support::CliResult run = cli_support::run_cli(
      cli, "run " + scenario + sets +
               " --set plugins.dispatch.plugin=dispatch.optimized --set plugins.dispatch.params={}"
               " --set planning.replay=true --set planning.plan=" +
               plan_dir + " --no-outputs");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const std::string& out = run.output;
  EXPECT_EQ(summary_value(out, "fleet.size"), fleet) << out;
  EXPECT_GT(summary_value(out, "plan.flights.planned"), 0.0) << out;
  EXPECT_EQ(summary_value(out, "plan.flights.flown"), summary_value(out, "plan.flights.planned"))
      << out;
  for (const char* zero :
       {"passengers.unserved", "passengers.waiting_at_end", "plan.flights.pending_at_end",
        "plan.flights.off_step", "plan.tasks_without_rotation", "plan.rejected_commands",
        "plan.recovery.swaps", "plan.recovery.extra_charges", "plan.recovery.longer_charges",
        "plan.charges.pending_at_end", "operations.ground_delays", "operations.diversions",
        "safety.energy_exhausted", "safety.reserve_intrusions", "dispatch.rejected_commands"})
    EXPECT_EQ(summary_value(out, zero), 0.0) << zero << "\n" << out;
  return out;
}

}  // namespace plan_replay
