#pragma once
// Fractional diving: the primal heuristic at a fixed fleet (docs/optimizer.md §4, step 6).

#include <chrono>
#include <cstddef>
#include <functional>
#include <vector>

#include "OsiClpSolverInterface.hpp"
#include "deadline.hpp"
#include "fleet_milp.hpp"
#include "vertisim/sdk/log.hpp"

namespace vertisim::plugins::planner {

// The dive's end game: at most this many fractional columns (its node budget per attempt is
// MilpOptions::end_game_nodes).
inline constexpr std::size_t kEndGameColumns = 600;

// Branch and cut on the solver's MILP as its column bounds stand, until `deadline` (the dive's)
// or its node budget: returns the values of every column of an integer solution, or an empty
// vector.
using NeighbourhoodSearch = std::function<std::vector<double>(const Deadline& deadline)>;

// From an optimal LP solution, rounds a batch of the integer columns whose values are closest to
// an integer (lower bound raised to ceil(x) when the fraction is >= 0.5, upper bound lowered to
// floor(x) otherwise), re-solves the LP with the primal simplex from the current basis (the
// dual simplex, the usual choice after bound changes, is 5-20x slower here) and repeats until
// the LP solution is integral. The batch doubles after a success. A batch that makes the LP
// infeasible is undone and retried at half the size; a single column is then tried the other way
// round. Once few columns are fractional (where rounding tends to fail batch after batch), the
// end game hands the neighbourhood of the LP point to `search` (branch and cut with every
// integral column fixed and every fractional one between its floor and ceiling): a small MIP
// that is solved, or found empty, in seconds. Returns the integral solution, or an empty vector.
// The column bounds are restored on return.
//
// `solver` holds an optimal LP of the MILP whose integer columns are `integers`; the dive stops
// at `deadline` (its re-solves too; they are counted in rep.lp_solves / lp_stopped). `rounds` is
// set to the number of rounds (LP points looked at). `search` may be empty (no end game).
std::vector<double> fractional_dive(OsiClpSolverInterface& solver, const std::vector<int>& integers,
                                    const Deadline& deadline, int& rounds,
                                    const NeighbourhoodSearch& search, MilpReport& rep,
                                    const sdk::Log& log);

}  // namespace vertisim::plugins::planner
