#pragma once
// planner.fleet_milp: the FleetPlanner of the paper (§IV-B), a MILP solved in process by CBC.
// See fleet_milp.hpp for the model and docs/optimizer.md for the formulation.
//
// Parameters:
//   time_limit:    60 s           wall clock for the whole solve, model building included
//   relative_gap:  0              stop at this relative gap (0 = prove optimality; "1 %" = 0.01)
//   threads:       1              CBC threads (more than 1 is not deterministic)
//   seed:          plugin seed    CBC/CLP random seed (0 = CBC's built-in default)
//   flight_weight: 1e-5           α in fleet + α · flights; α · flights must stay below 1
//   formulation:   strengthened   or `plain` (every column, all integer: the reference form)
//   log_level:     1              CBC verbosity 0..4; solver lines are logged at debug level
//
// plan() always returns a plan whose status says what was proven; a returned schedule has
// passed verify_plan() (otherwise the status is `error` and the message names the problem).

#include "fleet_milp.hpp"
#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::plugins::planner {

class FleetMilpPlanner final : public sdk::FleetPlanner {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  sdk::Plan plan(const sdk::PlanningInputs& inputs) override;

  const MilpOptions& options() const { return options_; }
  // The full report of the last plan() call (LP bound, bounds, verification, timings).
  const MilpReport& last_report() const { return last_; }

 private:
  MilpOptions options_;
  sdk::Log log_;
  MilpReport last_;
};

}  // namespace vertisim::plugins::planner
