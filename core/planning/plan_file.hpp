#pragma once
// The plan file: what `vertisim plan` writes as plan.json and a run with `planning.plan` reads
// back. It holds the planning inputs the plan was solved on, so a plan is self-contained, and a
// run can check that it still fits its scenario (same grid, same demand) before flying it.
//
// JSON written by the host and read with the scenario's YAML reader (JSON is YAML), so a
// hand-edited file gets the same file:line:col errors as a scenario.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::planning {

// `vertiport_ids` name the vertiports by index (written for the reader's sake and checked on
// reading).
void write_plan_json(const sdk::RunPlan& plan, const std::vector<std::string>& vertiport_ids,
                     std::ostream& out);

// Reads a plan.json. Throws sdk::ParamError (file:line:col, key path) for a malformed file and
// for a plan whose flights, charges or initial state fall outside its own grid.
sdk::RunPlan read_plan_json(const std::filesystem::path& file,
                            const std::vector<std::string>& vertiport_ids);

// Reads the planning inputs written by write_planning_inputs_json (hand-edited or not);
// sizes and value ranges are checked.
sdk::PlanningInputs read_planning_inputs_json(const std::filesystem::path& file);

// Why `plan` (read from a file) cannot be flown in a scenario whose own planning inputs are
// `scenario`: a different grid, other charger or parking limits, or a different flight demand
// (first difference named). Empty when it fits. τ, κ and γ may differ (e.g. hand-edited); the
// run flies what the plan says.
std::vector<std::string> plan_mismatch(const sdk::PlanningInputs& plan,
                                       const sdk::PlanningInputs& scenario,
                                       const std::vector<std::string>& vertiport_ids);

}  // namespace vertisim::planning
