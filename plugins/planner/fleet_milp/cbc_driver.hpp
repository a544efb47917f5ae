#pragma once
// Everything that talks to CLP and CBC for the arc model: loading it, LP solves with a time
// limit, one branch-and-cut run through CbcMain1 and the translation of its outcome.
//
// Thread safety: CBC 2.10 keeps global state in its solver driver; every caller holds
// cbc_mutex() around the calls below.

#include <cstdint>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "OsiClpSolverInterface.hpp"
#include "cbc_log.hpp"
#include "deadline.hpp"
#include "fleet_milp.hpp"
#include "fleet_model.hpp"
#include "plan_check.hpp"
#include "vertisim/sdk/fleet_planner.hpp"
#include "vertisim/sdk/log.hpp"

namespace vertisim::plugins::planner {

// The process-wide lock around CBC/CLP.
std::mutex& cbc_mutex();

// LP solves within `deadline` (wall clock; see solver_deadline.hpp). A solve the deadline has
// passed before does not start and leaves the LP marked "stopped on time" (CLP status 3,
// secondary 9), so that no earlier status is read; one that starts is counted in
// rep.lp_solves, and in rep.lp_stopped when the limit or the deadline stopped it.
//
// Solves the loaded LP from scratch (primal simplex after presolve: on this model it is much
// faster than CLP's default dual; see docs/performance.md).
void initial_lp(OsiClpSolverInterface& solver, const Deadline& deadline, MilpReport& rep);
// Re-solves from the current basis: primal simplex (after objective changes), or dual (after
// bound changes) when `dual`.
void resolve_lp(OsiClpSolverInterface& solver, const Deadline& deadline, MilpReport& rep,
                bool dual = false);

// What one CbcMain1 run found, in the objective of the solver handed to it.
struct CbcOutcome {
  bool has_solution = false;
  bool proven_infeasible = false;
  bool time_limit = false;       // stopped by the deadline (or never started: it had passed)
  bool finished = false;         // search completed (optimal, or stopped by the gap setting)
  std::vector<double> solution;  // per column, when has_solution
  double objective = std::numeric_limits<double>::infinity();
  double bound = -std::numeric_limits<double>::infinity();  // CBC's best possible objective
  long search_stops = 0;    // stop decisions of the deadline's event handler
  long nodes = 0;           // branch-and-bound nodes CBC explored
  bool node_limit = false;  // stopped at max_nodes
};

// Branch and cut (CbcMain1, default strategy) on the MILP loaded in `solver`, starting from its
// current LP basis, until `deadline` (wall clock: -sec, an event handler that stops the search,
// and the LPs' limits; not started when it has passed). `increment`: the least improvement of a
// new solution (exact when objective values of integer solutions are spaced by more than that;
// 0: CBC's default); `cutoff`: only solutions below it count; `max_nodes` >= 0: stop after that
// many nodes (a budget in work, not time; -1: none). Options used: relative_gap,
// threads, seed, log_level. Messages go to `handler`. Counted in rep.cbc_runs, rep.cbc_stopped
// and rep.cbc_deadline_stops.
CbcOutcome run_cbc(OsiClpSolverInterface& solver, CbcLogHandler& handler, const MilpOptions& opt,
                   const Deadline& deadline, MilpReport& rep, double increment,
                   double cutoff = std::numeric_limits<double>::infinity(), long max_nodes = -1);

// Outcome of one CBC run on the arc model, as the solve driver reads it.
struct Stage {
  enum Kind { solution, infeasible, no_solution_time, no_solution_other } kind = no_solution_other;
  Schedule schedule;                                        // when kind == solution
  bool finished = false;                                    // CBC completed its search
  double bound = -std::numeric_limits<double>::infinity();  // CBC's best possible objective
};

// `plausible`: the largest believable bound. CBC stopped inside its root LP reports values of
// the size of CLP's infeasibility weights (1e10 and up) as its best bound; those are no bound
// (-inf in the Stage).
Stage stage_of(const CbcOutcome& r, double plausible);

// Writes the MILP loaded in `solver` (the columns `integers` marked integer) as MPS to `file`,
// under a temporary name first and then renamed: a reader never sees a half-written file.
// Returns false when the file could not be written.
bool write_model(OsiClpSolverInterface& solver, const std::vector<int>& integers,
                 const std::string& file);

// The arc model and the CLP instance it is loaded in (column c of the solver is bm.m's c).
struct ArcModel {
  BuiltModel bm;
  OsiClpSolverInterface solver;
};

// Builds the model for `in` and `opt` and loads it into a.solver, integer columns marked and
// messages routed to `handler`. Fills rep.charge_columns_removed, rep.plan.rows / columns /
// integer_columns and adds the time to rep.build_s. Returns false (nothing loaded) when the
// deadline passed while building.
bool load_arc_model(const sdk::PlanningInputs& in, const MilpOptions& opt, CbcLogHandler& handler,
                    ArcModel& a, MilpReport& rep, const sdk::Log& log,
                    const Deadline& deadline = Deadline::never());

// The flights and sessions of the column values x (rounded to the nearest integer; columns
// with a value <= 0 left out).
Schedule arc_schedule(const ColumnModel& m, const std::vector<double>& x);

// run_cbc on a.solver, its outcome as a Stage with the schedule of its best solution; the time
// is added to rep.mip_s. A deadline that has passed gives no_solution_time without a run.
Stage run_arc_cbc(ArcModel& a, const MilpOptions& opt, CbcLogHandler& handler,
                  const Deadline& deadline, double increment, double cutoff, MilpReport& rep);

}  // namespace vertisim::plugins::planner
