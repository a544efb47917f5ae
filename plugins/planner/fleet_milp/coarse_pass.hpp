#pragma once
// The planner's coarse pass (docs/optimizer.md §4): the same day on K/2 levels of twice the
// size, solved first, and its schedule lifted back to K levels as the first incumbent.

#include <optional>
#include <vector>

#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::plugins::planner {

// `in` on K/2 levels (K even). Conservative: a flight uses ceil(κ/2) coarse levels (at least half
// its fine levels, so a coarse level k' stands for at least fine level 2k' all along); a coarse
// level charges in the time of its two fine levels.
sdk::PlanningInputs coarse_inputs(const sdk::PlanningInputs& in);

struct LiftedSchedule {
  std::vector<sdk::PlannedFlight> flights;  // count 1 each, fine levels
  std::vector<sdk::PlannedCharge> charges;
};

// Flies the coarse `plan` (made for `coarse` = coarse_inputs(fine)) with K-level aircraft: a
// flight from fine level L lands at L - κ; a session to coarse level y' charges from L to 2y'
// (none when L is there already), never longer than the coarse session. Over the day the
// aircraft end with at least the levels they started with; restarting the day from the end
// levels until nothing changes (levels only rise, up to K) makes the lifted day periodic. Same
// fleet, flights, vertiport occupancy and at most the coarse charger use. Empty when the coarse
// plan cannot be followed (not for a valid plan, but rounding could make a fine session one step
// longer than its coarse one: the lift then gives up). The caller verifies the result.
std::optional<LiftedSchedule> lift_schedule(const sdk::PlanningInputs& fine,
                                            const sdk::PlanningInputs& coarse,
                                            const sdk::Plan& plan);

}  // namespace vertisim::plugins::planner
