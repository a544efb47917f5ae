// The solve of docs/optimizer.md §4, stage by stage (fleet_solve.hpp). Where the rest lives:
// fleet_model (the arc model), plan_check (flows, checks and plan assembly without a solver),
// fleet_bounds (bounds that need no branching), cbc_driver (CLP and CBC calls),
// fractional_dive (the primal heuristic), coarse_pass (K/2 levels first).

#include "fleet_milp.hpp"

#include "fleet_solve.hpp"

namespace vertisim::plugins::planner {

const char* to_string(Formulation f) {
  return f == Formulation::plain ? "plain" : "strengthened";
}

MilpReport solve_fleet_milp_report(const sdk::PlanningInputs& in, const MilpOptions& opt,
                                   const sdk::Log& log) {
  FleetSolve solve(in, opt, log);
  if (!solve.validate()) return solve.finalise();
  solve.coarse_pass();
  if (!solve.build() || !solve.root_lp()) return solve.finalise();
  if (solve.strengthened()) {
    solve.fleet_bounds();
    solve.use_coarse_schedule();
    for (int fleet = solve.fleet_lower_bound(); solve.searching(); ++fleet)
      if (!solve.search_at_fleet(fleet)) break;
  } else {
    solve.branch_and_cut();
  }
  return solve.finalise();
}

sdk::Plan solve_fleet_milp(const sdk::PlanningInputs& inputs, const MilpOptions& options,
                           const sdk::Log& log) {
  return solve_fleet_milp_report(inputs, options, log).plan;
}

}  // namespace vertisim::plugins::planner
