#pragma once
// The fleet-size and charging MILP of the paper (§IV-B, eq. 2–6) with the two fixes of
// docs/optimizer.md §2, built in memory and solved in process by CBC/CLP. A plain library: no
// plugin machinery is needed to call solve_fleet_milp(); planner_plugin.hpp wraps it as a
// FleetPlanner.
//
// Model (docs/optimizer.md has the full statement). Steps t in [0, S) form a periodic day: every
// time index is taken modulo S, so the state after step S-1 is the state at step 0.
//   n_i^k(t)     idle aircraft at vertiport i with level k at the START of step t, i.e. carried
//                over from step t-1 (from S-1 when t = 0);
//   u_ij^k(t)    departures i -> j in step t at level k; they are available at j with level
//                k - κ_ij^t in step t + τ_ij^t; created only for max(1, κ_ij^t) <= k <= K;
//   C_i^xy(t)    charge sessions at i starting in step t at level x, ending at level y > x,
//                available again in step t + d_xy, d_xy = max(1, ceil(Σ_{k=x+1..y} γ_k / Δt)).
// Flow balance per (i, k, t): n(t) + arrivals(t) + charge ends(t)
//                                = departures(t) + charge starts(t) + n(t+1).
// Demand: Σ_k u_ij^k(t) >= f_ij^t. Charger capacity: sessions in progress at i in step t
// <= chargers[i] (when >= 0). Objective: fleet + α · Σ u.
//
// Fleet (fix #2). Every aircraft is, at every instant, on exactly one arc of the time-expanded
// network (an idle arc t-1 -> t, a flight, or a charge session). Place the cut between step
// S-1 and step 0: the fleet is the number of arcs crossing it,
//   fleet = Σ_{i,k} n_i^k(0)                                   (idle across the cut)
//         + Σ u_ij^k(t) · floor((t + τ_ij^t) / S)               (flights still flying, or
//         + Σ C_i^xy(t) · floor((t + d_xy) / S)                  charging, at the cut),
// where floor(·/S) counts how many times an arc started in step t wraps past step 0 (1 for an
// arc that ends in step S or later, 0 otherwise). Flow conservation makes the count the same at
// every cut of a periodic solution; verify_plan() asserts that. The paper's eq. 2 counts only
// n(0) + C(0) (what is idle or starts charging in step 0) and misses aircraft in flight or
// mid-charge across the boundary.
//
// Thread safety: CBC 2.10 keeps global state in its solver driver; calls into this file are
// serialised by a process-wide mutex. Run many solves in separate processes for parallelism.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vertisim/sdk/fleet_planner.hpp"
#include "vertisim/sdk/log.hpp"

namespace vertisim::plugins::planner {

enum class Formulation : std::uint8_t {
  // Exact reductions and bounds (docs/optimizer.md): dominated charge sessions removed, idle
  // columns continuous, an explicit integer fleet column with a proven lower bound and top
  // branching priority, objective-spacing increment α.
  strengthened,
  // The model exactly as stated (both fixes included): every column, all integer, fleet as
  // objective coefficients. The reference the strengthened form is tested against.
  plain,
};

const char* to_string(Formulation f);

// The largest model the planner builds (docs/optimizer.md, "Model size limits"): a model whose
// estimate (estimate_model_size(), counted from the inputs before anything is built) exceeds
// one of these is refused with status error and a message that names the limit. The shipped
// scenarios stay far inside (the largest, monterey.yaml on 32 levels, has 20 484 rows,
// 97 633 columns and 0.75 M nonzeros).
inline constexpr int kMaxSocLevels = 256;
inline constexpr std::int64_t kMaxModelRows = 4'000'000;
inline constexpr std::int64_t kMaxModelColumns = 4'000'000;
inline constexpr std::int64_t kMaxModelNonzeros = 40'000'000;
// The longest planning step check_inputs() accepts, in seconds (a week).
inline constexpr double kMaxStepSeconds = 604800.0;
// The fractional dive's end game (docs/optimizer.md §4): branch-and-bound nodes per attempt.
inline constexpr long kEndGameNodes = 2000;

struct MilpOptions {
  double time_limit_s = 60.0;   // wall clock, model building included
  double relative_gap = 0.0;    // stop when (best - bound) / |best| <= this; 0 = prove optimality
  int threads = 1;              // CBC threads (CBC's parallel search is not deterministic)
  std::uint64_t seed = 0;       // CBC/CLP random seed; 0 = CBC's default
  double flight_weight = 1e-5;  // α; α · (number of flights) must stay below 1
  Formulation formulation = Formulation::strengthened;
  int log_level = 1;  // CBC verbosity 0 (silent) .. 4; messages go to sdk::Log at debug level
  // When set, the MILP as built (this formulation, integer columns marked) is written to this
  // file in MPS format before solving, for other solvers or for inspection.
  std::string model_file;
  // Strengthened form, K >= 24 and even: solve the day on K/2 levels first (with 40 % of the
  // time limit) and lift its schedule to K levels as the first incumbent; when it meets the
  // K-level bounds the dive is not needed.
  bool coarse_first = true;
  // Nodes per end-game attempt of the fractional dive (>= 0). A budget in work rather than in
  // seconds: a solve that time_limit_s does not stop takes the same path, and returns the same
  // plan, on a busy machine as on an idle one.
  long end_game_nodes = kEndGameNodes;
  // The clock time_limit_s is measured on: seconds on a monotonic clock (any origin). Empty:
  // the steady wall clock. Tests set it to make the deadline pass at a chosen moment.
  std::function<double()> clock;
  // Model size limits (defaults: the constants above); tests lower them.
  int max_soc_levels = kMaxSocLevels;
  std::int64_t max_rows = kMaxModelRows;
  std::int64_t max_columns = kMaxModelColumns;
  std::int64_t max_nonzeros = kMaxModelNonzeros;

  // Comparison switches that reproduce the paper's statement without its fixes. Plans solved
  // with either switch off are NOT valid (verify_plan reports why); tests use them to show what
  // the fixes change.
  bool count_boundary_aircraft = true;  // false: fleet = Σ n(after step 0) + Σ C(0) (eq. 2)
  bool forbid_below_reserve = true;     // false: departures at k < κ land at level 0
};

// What solve_fleet_milp_report() knows beyond the SDK's Plan.
struct MilpReport {
  sdk::Plan plan;
  double lp_bound = 0.0;        // root LP relaxation of the objective (fleet + α · flights)
  double fleet_lp_bound = 0.0;  // LP relaxation of the fleet alone (strengthened form)
  int energy_free_bound = 0;    // energy_free_fleet_bound(), a valid lower bound on the fleet
  int fleet_lower_bound = 0;    // the proven lower bound the solver started from
  std::int64_t charge_columns_removed = 0;  // dominated charge sessions not generated
  double build_s = 0.0;                     // building the model (and the energy-free bound)
  double lp_s = 0.0;                        // own root LP solves before branch and cut
  double mip_s = 0.0;                       // CbcMain1
  std::int64_t flights_lower_bound = 0;     // LP bound on flights at fleet_lower_bound
  double flights_lp = 0.0;                  // the flights LP behind it (before rounding up)
  std::int64_t columns_fixed = 0;           // integer columns fixed to 0 by reduced-cost fixing
  int dive_rounds = 0;                      // LP re-solves of the fractional dive
  int end_game_runs = 0;                    // the dive's end-game branch-and-cut runs
  long end_game_nodes = 0;                  // their nodes
  int end_game_node_stops = 0;              // of those runs, stopped at end_game_nodes
  double dive_s = 0.0;                      // time in the fractional dive
  double coarse_s = 0.0;                    // the coarse pass on K/2 levels, lift included
  int coarse_fleet = -1;                    // fleet of the lifted coarse schedule; -1: none
  std::vector<std::string> verification;    // verify_plan() of the returned plan (empty = valid)
  // The time limit at work (docs/optimizer.md, "Time limit"); the coarse pass included.
  int lp_solves = 0;            // own LP solves started (not those inside CBC)
  int lp_stopped = 0;           // of those, stopped by the time limit or the deadline
  int cbc_runs = 0;             // CbcMain1 runs started
  int cbc_stopped = 0;          // of those, stopped by the deadline (-sec, event handler, LPs cut)
  long lp_deadline_stops = 0;   // stop decisions of CLP's deadline handler (inside CBC too)
  long cbc_deadline_stops = 0;  // stop decisions of CBC's deadline handler
};

// Solves the MILP. Never throws for bad inputs: they come back as PlanStatus::error /
// infeasible with a message naming the first offending (i, j, t).
sdk::Plan solve_fleet_milp(const sdk::PlanningInputs& inputs, const MilpOptions& options,
                           const sdk::Log& log = {});
MilpReport solve_fleet_milp_report(const sdk::PlanningInputs& inputs, const MilpOptions& options,
                                   const sdk::Log& log = {});

// Rows, columns and nonzeros of the model solve_fleet_milp() would build in
// `options.formulation` (the fleet column and row included; nonzeros counted before entries on
// the same row merge, so never below the built model's), counted from the inputs in
// O(V^2 S + V L^2 + L^3) without building anything. The inputs must pass check_inputs().
struct ModelSize {
  std::int64_t rows = 0;
  std::int64_t columns = 0;
  std::int64_t nonzeros = 0;
};
ModelSize estimate_model_size(const sdk::PlanningInputs& inputs, const MilpOptions& options);
// Why the model is too large for `options`' limits ("" when it is within them): soc_levels
// above max_soc_levels, or the estimate above max_rows / max_columns / max_nonzeros. The message
// states the estimate, the limit and what to change.
std::string model_size_problem(const sdk::PlanningInputs& inputs, const MilpOptions& options);

// Problems with the inputs themselves (sizes, negative values, τ < 1, ...); empty when usable.
std::vector<std::string> check_inputs(const sdk::PlanningInputs& inputs);

// Reasons no schedule can exist, found without solving: a demanded flight whose κ exceeds K
// (no level can serve it without landing below the reserve; only when forbid_below_reserve),
// a demanded flight needing a level charging can never reach, or energy use with no charger
// anywhere. Each message names the (i, j, t). Empty when no such cause is found.
std::vector<std::string> structural_infeasibilities(const sdk::PlanningInputs& inputs,
                                                    bool forbid_below_reserve = true);

// The energy-free relaxation: the smallest fleet that flies the demanded flights (repositioning
// flights allowed, flight times τ, energy ignored). A min-cost circulation on the time-expanded
// (vertiport, step) network, solved exactly (its LP is integral); a valid lower bound on the
// MILP's fleet. This is Gertsbakh & Gurevich's minimum fleet with deadheading.
int energy_free_fleet_bound(const sdk::PlanningInputs& inputs);

// Σ over vertiports of the maximum cumulative departure deficit of the demanded flights alone
// (Gertsbakh-Gurevich without deadheading), plus the demanded flights in the air at the cut.
// It is the minimum fleet when no repositioning flight is allowed, and NOT a lower bound of the
// MILP, which may reposition aircraft (the tests show an instance where it exceeds the optimum).
int deficit_fleet_without_repositioning(const sdk::PlanningInputs& inputs);

// Aircraft present at each cut c in [0, S) (between step c-1 and step c) when the plan runs
// periodically: idle at the start of step c plus flights and charges spanning it. For a valid
// plan every entry equals plan.fleet_size.
std::vector<int> aircraft_at_cuts(const sdk::PlanningInputs& inputs, const sdk::Plan& plan);

// Checks the plan itself: indices and levels in range, no departure at level 0 or below κ
// (landing under the reserve), demand met, aircraft conserved at every (i, k, t), the periodic
// day closes (idle at the end of step S-1 = initial_idle), the same number of aircraft at every
// cut and equal to fleet_size, charger capacity respected. Returns one line per problem
// (at most `max_problems`), empty when the plan is valid.
std::vector<std::string> verify_plan(const sdk::PlanningInputs& inputs, const sdk::Plan& plan,
                                     std::size_t max_problems = 50);

}  // namespace vertisim::plugins::planner
