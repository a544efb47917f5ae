#pragma once
// @NAME@: a fleet planner (the offline optimizer `vertisim plan` and dispatch.optimized use).
// This starting point checks its inputs and reports how many flights the day asks for; it
// returns PlanStatus::infeasible with that message, so a run that needs a plan stops with a
// clear error until plan() builds a real fleet, flight and charging schedule
// (sdk/fleet_planner.hpp documents the grid; docs/optimizer.md the model of planner.fleet_milp).
//
// Parameters:
//   time_limit: 60 s   the solve's time budget (read, not used yet)

#include "vertisim/sdk/fleet_planner.hpp"

namespace @MODEL@_plugin {

class @CLASS@ final : public vertisim::sdk::FleetPlanner {
 public:
  // Every key configure() reads, declared once (`vertisim plugins --describe <name>`).
  static vertisim::sdk::ParamSpecList parameters();
  void configure(const vertisim::sdk::PluginContext& context) override;
  vertisim::sdk::Plan plan(const vertisim::sdk::PlanningInputs& inputs) override;

 private:
  double time_limit_s_ = 60.0;
};

}  // namespace @MODEL@_plugin
