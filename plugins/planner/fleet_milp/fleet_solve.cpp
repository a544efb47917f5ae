#include "fleet_solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "coarse_pass.hpp"
#include "fleet_bounds.hpp"
#include "fractional_dive.hpp"
#include "solver_deadline.hpp"
#include "text.hpp"

namespace vertisim::plugins::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

FleetSolve::FleetSolve(const sdk::PlanningInputs& inputs, const MilpOptions& options,
                       const sdk::Log& log)
    : in_(inputs),
      opt_(options),
      log_(log),
      t0_(Clock::now()),
      deadline_(std::max(0.0, options.time_limit_s), options.clock),
      alpha_(options.flight_weight),
      strong_(options.formulation == Formulation::strengthened),
      // Fleet and flights are integers and α · flights < 1.
      spacing_(alpha_ > 0.0 ? alpha_ * (1.0 - 1e-3) : 1e-9),
      handler_(log) {
  handler_.setLogLevel(std::clamp(options.log_level, 0, 4));
}

double FleetSolve::remaining() const {
  return deadline_.remaining();
}

MilpReport FleetSolve::report() const {
  MilpReport r = rep_;
  if (arc_stops_) r.lp_deadline_stops += arc_stops_->lp.load();
  return r;
}

bool FleetSolve::out_of_time(const std::string& before) {
  if (!deadline_.passed()) return false;
  fail(sdk::PlanStatus::time_limit_no_solution, time_message("before " + before));
  return true;
}

bool FleetSolve::stop() {
  rep_.plan.solve_s = seconds_since(t0_);
  finished_ = true;
  return false;
}

bool FleetSolve::fail(sdk::PlanStatus status, std::string message) {
  sdk::Plan& plan = rep_.plan;
  plan.status = status;
  plan.message = std::move(message);
  plan.best_bound = bound_;
  log_.warn("planner: " + plan.message);
  return stop();
}

std::string FleetSolve::time_message(const std::string& when) const {
  return "time limit (" + fmt("%g s", opt_.time_limit_s) + ") reached " + when + "; bound " +
         fmt("%.6f", bound_);
}

void FleetSolve::take(Schedule s) {
  sdk::Plan& plan = rep_.plan;
  sdk::Plan candidate;
  assemble_plan(in_, opt_, std::move(s), candidate);
  if (!have_ || candidate.objective < plan.objective - 1e-9) {
    plan.flights = std::move(candidate.flights);
    plan.charges = std::move(candidate.charges);
    plan.initial_idle = std::move(candidate.initial_idle);
    plan.fleet_size = candidate.fleet_size;
    plan.objective = candidate.objective;
    have_ = true;
  }
}

bool FleetSolve::validate() {
  sdk::Plan& plan = rep_.plan;
  if (std::vector<std::string> bad = check_inputs(in_); !bad.empty()) {
    plan.status = sdk::PlanStatus::error;
    plan.message = "invalid planning inputs: " + bad.front();
    for (std::size_t q = 1; q < bad.size() && q < 5; ++q) plan.message += "; " + bad[q];
    log_.error("planner: " + plan.message);
    return stop();
  }
  if (log_.enabled(sdk::LogLevel::debug) && in_.soc_levels <= opt_.max_soc_levels) {
    const ModelSize z = estimate_model_size(in_, opt_);
    log_.debug("planner: model estimate " + std::to_string(z.rows) + " rows, " +
               std::to_string(z.columns) + " columns, " + std::to_string(z.nonzeros) + " nonzeros");
  }
  if (std::string too_big = model_size_problem(in_, opt_); !too_big.empty()) {
    plan.status = sdk::PlanStatus::error;
    plan.message = "model too large: " + too_big;
    log_.error("planner: " + plan.message);
    return stop();
  }
  if (!(opt_.flight_weight >= 0.0) || !std::isfinite(opt_.flight_weight) ||
      !(opt_.time_limit_s > 0.0) || opt_.end_game_nodes < 0) {
    plan.status = sdk::PlanStatus::error;
    plan.message =
        "invalid options: flight_weight must be >= 0, time_limit > 0 and end_game_nodes >= 0";
    return stop();
  }
  if (std::vector<std::string> why = structural_infeasibilities(in_, opt_.forbid_below_reserve);
      !why.empty()) {
    plan.status = sdk::PlanStatus::infeasible;
    plan.message = "infeasible: " + why.front();
    for (std::size_t q = 1; q < why.size(); ++q) plan.message += "; " + why[q];
    log_.warn("planner: " + plan.message);
    return stop();
  }
  return true;
}

void FleetSolve::coarse_pass() {
  if (!(strong_ && opt_.coarse_first && opt_.count_boundary_aircraft && opt_.forbid_below_reserve &&
        in_.soc_levels >= 24 && in_.soc_levels % 2 == 0))
    return;
  if (deadline_.passed()) {
    log_.info("planner: no time left for the coarse pass");
    return;
  }
  // A solve of its own (before this solve takes the solver lock), on the same clock.
  const Clock::time_point c0 = Clock::now();
  const sdk::PlanningInputs coarse = coarse_inputs(in_);
  MilpOptions copt = opt_;
  copt.time_limit_s = 0.4 * opt_.time_limit_s;
  copt.model_file.clear();
  log_.info("planner: coarse pass on " + std::to_string(coarse.soc_levels) + " levels first");
  const MilpReport cr = solve_fleet_milp_report(coarse, copt, log_);
  rep_.lp_solves += cr.lp_solves;
  rep_.lp_stopped += cr.lp_stopped;
  rep_.cbc_runs += cr.cbc_runs;
  rep_.cbc_stopped += cr.cbc_stopped;
  rep_.lp_deadline_stops += cr.lp_deadline_stops;
  rep_.cbc_deadline_stops += cr.cbc_deadline_stops;
  if (cr.plan.status == sdk::PlanStatus::optimal || cr.plan.status == sdk::PlanStatus::feasible)
    if (std::optional<LiftedSchedule> l = lift_schedule(in_, coarse, cr.plan))
      lifted_ = Schedule{std::move(l->flights), std::move(l->charges)};
  rep_.coarse_s = seconds_since(c0);
  log_.info("planner: coarse pass: " + std::string(sdk::to_string(cr.plan.status)) +
            (lifted_ ? ", fleet " + std::to_string(cr.plan.fleet_size) + " lifted to " +
                           std::to_string(in_.soc_levels) + " levels"
                     : std::string(", nothing to lift")) +
            " in " + fmt("%.3f s", rep_.coarse_s));
}

bool FleetSolve::build() {
  if (out_of_time("building the model")) return false;
  lock_ = std::unique_lock<std::mutex>(cbc_mutex());
  if (strong_ && opt_.count_boundary_aircraft) {
    const double ef = energy_free_lp(in_, deadline_, &rep_);
    rep_.energy_free_bound = ef < 0.0 ? 0 : static_cast<int>(std::ceil(ef - 1e-6));
  }
  if (out_of_time("building the model")) return false;
  arc_ = std::make_unique<ArcModel>();
  if (!load_arc_model(in_, opt_, handler_, *arc_, rep_, log_, deadline_)) {
    arc_.reset();
    bound_ = std::max(bound_, static_cast<double>(rep_.energy_free_bound));
    return fail(sdk::PlanStatus::time_limit_no_solution, time_message("while building the model"));
  }
  OsiClpSolverInterface& solver = arc_->solver;
  arc_stops_ = watch_deadline(solver, deadline_);
  const ColumnModel& m = arc_->bm.m;
  if (!opt_.model_file.empty()) {
    if (!write_model(solver, m.integers, opt_.model_file)) {
      rep_.plan.status = sdk::PlanStatus::error;
      rep_.plan.message =
          "could not write the model to '" + opt_.model_file +
          "' (its folder must exist and be writable, and it must not be a folder itself)";
      log_.error("planner: " + rep_.plan.message);
      return stop();
    }
    log_.info("planner: model written to '" + opt_.model_file + "' (MPS, " +
              to_string(opt_.formulation) + " formulation)");
  }
  // The plain form solves fleet + α · flights scaled by 1/α: integer costs (1/α per aircraft,
  // 1 per flight) that CLP's tolerances and CBC's bounds resolve reliably, where α-sized costs
  // (100 x CLP's dual tolerance) can leave a solution one flight above the optimum.
  objective_scale_ = !strong_ && alpha_ > 0.0 ? alpha_ : 1.0;
  if (objective_scale_ != 1.0)
    for (int c = 0; c < m.columns(); ++c)
      solver.setObjCoeff(c, m.obj[static_cast<std::size_t>(c)] / objective_scale_);
  return true;
}

bool FleetSolve::root_lp() {
  if (!arc_ && !build()) return false;
  if (out_of_time("the root LP")) return false;
  OsiClpSolverInterface& solver = arc_->solver;
  lp0_ = Clock::now();
  initial_lp(solver, deadline_, rep_);
  if (solver.isProvenPrimalInfeasible()) {
    const std::string why = "the LP relaxation is infeasible" + diagnose_infeasibility();
    rep_.lp_s += seconds_since(lp0_);
    bound_ = kInf;
    return fail(sdk::PlanStatus::infeasible, "infeasible: " + why);
  }
  rep_.lp_s += seconds_since(lp0_);
  if (!solver.isProvenOptimal())
    return fail(sdk::PlanStatus::time_limit_no_solution, time_message("while solving the root LP"));
  rep_.lp_bound = solver.getObjValue() * objective_scale_;
  bound_ = rep_.lp_bound;
  if (log_.enabled(sdk::LogLevel::debug))
    log_.debug("planner: root LP " + fmt("%.6f", rep_.lp_bound) + " in " +
               fmt("%.3f s", seconds_since(lp0_)) + ", " +
               std::to_string(solver.getIterationCount()) + " iterations");
  return true;
}

std::string FleetSolve::diagnose_infeasibility() {
  OsiClpSolverInterface& solver = arc_->solver;
  const BuiltModel& bm = arc_->bm;
  std::string why;
  // Which limits are the cause: lift the parking limits, then the charger limits as well.
  if (!bm.pad_rows.empty()) {
    for (int r : bm.pad_rows) solver.setRowUpper(r, kInf);
    resolve_lp(solver, deadline_, rep_);
    if (solver.isProvenOptimal())
      why +=
          "; without the parking limits it is feasible: the vertiports have too few parking "
          "pads for the aircraft this demand needs on the ground";
  }
  if (!bm.cap_rows.empty() && !solver.isProvenOptimal()) {
    for (int r : bm.cap_rows) solver.setRowUpper(r, kInf);
    resolve_lp(solver, deadline_, rep_);
    if (solver.isProvenOptimal())
      why += std::string("; without the charger limits") +
             (bm.pad_rows.empty() ? "" : " (and the parking limits)") +
             " it is feasible: the chargers cannot supply the energy the demand needs";
  }
  if (why.empty() && deadline_.passed())
    why = "; the time limit was reached before its cause was found";
  return why;
}

void FleetSolve::fleet_bounds() {
  OsiClpSolverInterface& solver = arc_->solver;
  const ColumnModel& m = arc_->bm.m;
  const int F = arc_->bm.fleet_col;
  const Clock::time_point f0 = Clock::now();
  std::unique_ptr<CoinWarmStart> basis1(solver.getWarmStart());
  // Fleet-only LP: ceil(min F) bounds every integer solution's fleet. The tolerances below
  // absorb CLP's (primal-feasible, dual-within-1e-7) optimality: they can only weaken a bound.
  for (int c = 0; c < m.columns(); ++c) solver.setObjCoeff(c, c == F ? 1.0 : 0.0);
  resolve_lp(solver, deadline_, rep_);
  fleet_rc_.clear();
  if (solver.isProvenOptimal()) {
    rep_.fleet_lp_bound = solver.getObjValue();
    fleet_lo_ = static_cast<int>(std::ceil(rep_.fleet_lp_bound - 1e-3));
    fleet_rc_.assign(solver.getReducedCost(), solver.getReducedCost() + m.columns());
  }
  fleet_lo_ = std::max(fleet_lo_, rep_.energy_free_bound);
  rep_.fleet_lower_bound = fleet_lo_;
  if (log_.enabled(sdk::LogLevel::debug))
    log_.debug("planner: fleet LP " + fmt("%.6f", rep_.fleet_lp_bound) + " after " +
               fmt("%.3f s", seconds_since(lp0_)) + ", " +
               std::to_string(solver.getIterationCount()) + " iterations");
  // From here on the fleet is fixed and the objective is the number of flights, with unit
  // costs: minimising it is minimising fleet + α · flights, and unlike α-sized costs (100 x
  // CLP's dual tolerance) unit costs give LP optima and CBC cutoffs that can be trusted.
  for (int c = 0; c < m.columns(); ++c)
    solver.setObjCoeff(c, m.info[static_cast<std::size_t>(c)].kind == ColKind::flight ? 1.0 : 0.0);
  solver.setWarmStart(basis1.get());
  // Flights LP at the fleet bound: with fleet = fleet_lo, at least ceil(N_LP) flights.
  solver.setColBounds(F, fleet_lo_, fleet_lo_);
  resolve_lp(solver, deadline_, rep_);
  flights_lo_ = 0;
  if (solver.isProvenOptimal()) {
    const double n = solver.getObjValue();
    flights_lo_ = flights_at_least(in_, n);
    rep_.flights_lp = n;
  }
  flights_lo_ =
      std::max(flights_lo_, flights_at_least(in_, static_cast<double>(arc_->bm.demanded_flights)));
  rep_.flights_lower_bound = flights_lo_;
  bound_ = std::max(bound_, fleet_lo_ + alpha_ * static_cast<double>(flights_lo_));
  rep_.lp_s += seconds_since(f0);
  if (log_.enabled(sdk::LogLevel::info))
    log_.info("planner: root LP " + fmt("%.6f", rep_.lp_bound) + ", fleet LP " +
              fmt("%.4f", rep_.fleet_lp_bound) + " (energy-free " +
              std::to_string(rep_.energy_free_bound) + "): fleet >= " + std::to_string(fleet_lo_) +
              ", flights >= " + std::to_string(flights_lo_) + " at that fleet; LPs " +
              fmt("%.3f s", rep_.lp_s));
}

void FleetSolve::use_coarse_schedule() {
  if (!lifted_) return;
  sdk::Plan candidate;
  assemble_plan(in_, opt_, *lifted_, candidate);
  if (verify_plan(in_, candidate, 1).empty()) {
    rep_.coarse_fleet = candidate.fleet_size;
    take(std::move(*lifted_));
    log_.info("planner: lifted coarse schedule: fleet " + std::to_string(rep_.plan.fleet_size) +
              ", " + std::to_string(flight_count(rep_.plan)) + " flights");
  } else {
    log_.warn("planner: the lifted coarse schedule failed verification; not used");
  }
}

// Branch and cut at a fixed fleet: fleet_lo first, then fleet_lo + 1, ... while CBC proves each
// infeasible; the first fleet with a schedule is the optimal fleet. At a fixed fleet the
// objective is the number of flights, an integer: CBC's increment is 1 (any better solution has
// at least one flight fewer). Reduced-cost fixing (exact) shrinks each run: with the fleet LP
// optimum F0 and its reduced costs d, every LP solution x has fleet >= F0 + Σ d_j x_j, so at
// fleet F an integer column with d_j > F - F0 is 0.
std::int64_t FleetSolve::fix_fleet(int f) {
  // The LP is re-optimised with primal simplex (CBC's own initial solve would use the dual
  // simplex, which is far slower on this model); CBC starts from this basis.
  OsiClpSolverInterface& solver = arc_->solver;
  const ColumnModel& m = arc_->bm.m;
  const int F = arc_->bm.fleet_col;
  for (int c : m.integers) solver.setColUpper(c, kInf);
  solver.setColBounds(F, f, f);
  std::int64_t fixed = 0;
  const double slack = f - rep_.fleet_lp_bound + 1e-3;
  for (int c : m.integers)
    if (c != F && !fleet_rc_.empty() && fleet_rc_[static_cast<std::size_t>(c)] > slack) {
      solver.setColUpper(c, 0.0);
      ++fixed;
    }
  rep_.columns_fixed = fixed;
  const Clock::time_point r0 = Clock::now();
  resolve_lp(solver, deadline_, rep_);
  rep_.lp_s += seconds_since(r0);
  return fixed;
}

long long FleetSolve::flights_bound(int f) const {
  const OsiClpSolverInterface& solver = arc_->solver;
  long long n = flights_at_least(in_, static_cast<double>(arc_->bm.demanded_flights));
  if (solver.isProvenOptimal()) n = std::max(n, flights_at_least(in_, solver.getObjValue()));
  return f == fleet_lo_ ? std::max(n, flights_lo_) : n;
}

bool FleetSolve::dive(int f, long long flights_here) {
  OsiClpSolverInterface& solver = arc_->solver;
  const ColumnModel& m = arc_->bm.m;
  const int F = arc_->bm.fleet_col;
  dived_[f] = true;
  // The dive looks for a schedule with at most flights_here flights. With N_F and d the
  // flights LP optimum and its reduced costs, every such schedule has Σ d_j x_j <=
  // flights_here - N_F, so an integer column with d_j above that is 0 in it: the dive runs
  // with those columns fixed (its LPs get smaller); CBC gets them back.
  std::vector<int> dive_fixed;
  const double* d = solver.getReducedCost();
  const double* ub = solver.getColUpper();
  const double room =
      std::max(0.0, static_cast<double>(flights_here) - solver.getObjValue()) + 1e-6;
  for (int c : m.integers)
    if (c != F && ub[c] > 0.0 && d[c] > room) dive_fixed.push_back(c);
  for (int c : dive_fixed) solver.setColUpper(c, 0.0);
  if (log_.enabled(sdk::LogLevel::info))
    log_.info("planner: dive at fleet " + std::to_string(f) + ": flights LP " +
              fmt("%.4f", solver.getObjValue()) + ", reduced costs above " + fmt("%.4f", room) +
              " fix " + std::to_string(dive_fixed.size()) + " more integer columns");
  const Clock::time_point d0 = Clock::now();
  const double budget = std::min(remaining(), 0.3 * remaining() + 1.0);
  int rounds = 0;
  const NeighbourhoodSearch search = [&](const Deadline& until) {
    CbcOutcome r =
        run_cbc(solver, handler_, opt_, until, rep_, 1.0 - 1e-3, kInf, opt_.end_game_nodes);
    ++rep_.end_game_runs;
    rep_.end_game_nodes += r.nodes;
    if (r.node_limit) ++rep_.end_game_node_stops;
    if (log_.enabled(sdk::LogLevel::debug))
      log_.debug("planner: dive: end game: " + std::to_string(r.nodes) + " nodes" +
                 (r.node_limit ? " (the node limit)" : ""));
    return r.has_solution ? std::move(r.solution) : std::vector<double>{};
  };
  std::vector<double> x =
      fractional_dive(solver, m.integers, deadline_.within(budget), rounds, search, rep_, log_);
  rep_.dive_s += seconds_since(d0);
  rep_.dive_rounds += rounds;
  for (int c : dive_fixed) solver.setColUpper(c, kInf);
  if (!x.empty()) take(arc_schedule(m, x));
  if (log_.enabled(sdk::LogLevel::info))
    log_.info("planner: fractional dive at fleet " + std::to_string(f) + ", " +
              std::to_string(rounds) + " rounds in " + fmt("%.3f s", seconds_since(d0)) + ": " +
              (x.empty() ? std::string("no schedule")
                         : std::to_string(flight_count(rep_.plan)) + " flights (bound " +
                               std::to_string(flights_here) + ")"));
  return !x.empty();
}

const char* FleetSolve::at_the_lp_bounds(int fleet) const {
  return fleet == fleet_lo_ ? "meets the LP bounds on fleet and flights"
                            : "lower fleets proven infeasible, flights at the LP bound";
}

void FleetSolve::fleet_infeasible(int fleet) {
  rep_.fleet_lower_bound = fleet + 1;
  bound_ = std::max(bound_, fleet + 1 + alpha_ * static_cast<double>(arc_->bm.demanded_flights));
}

bool FleetSolve::search_at_fleet(int fleet) {
  if (deadline_.passed()) return false;  // the incumbent, if any, stays
  OsiClpSolverInterface& solver = arc_->solver;
  const sdk::Plan& plan = rep_.plan;
  const std::int64_t fixed = fix_fleet(fleet);
  if (log_.enabled(sdk::LogLevel::info))
    log_.info("planner: fleet " + std::to_string(fleet) + ": reduced-cost fixing removed " +
              std::to_string(fixed) + " of " + std::to_string(arc_->bm.m.integers.size()) +
              " integer columns");
  if (solver.isProvenPrimalInfeasible()) {
    fleet_infeasible(fleet);
    return true;
  }
  // The flights LP at this fleet bounds the flights of every schedule with this fleet.
  const long long flights_here = flights_bound(fleet);
  // An incumbent at this fleet (found while looking at a smaller one) may meet it already.
  if (have_ && plan.fleet_size == fleet && flight_count(plan) <= flights_here) {
    proven_ = true;
    how_ = at_the_lp_bounds(fleet);
    return false;
  }
  // Primal heuristic: a schedule meeting the flights bound is optimal without branching.
  if (solver.isProvenOptimal() && remaining() > 0.0 && !dived_[fleet]) {
    if (dive(fleet, flights_here) && plan.fleet_size <= fleet &&
        flight_count(plan) <= flights_here) {
      proven_ = true;
      how_ = at_the_lp_bounds(fleet);
      return false;
    }
    resolve_lp(solver, deadline_, rep_);
  }
  if (!have_) fallback_dives(fleet);
  return branch_and_cut_at(fleet, flights_here);
}

void FleetSolve::fallback_dives(int fleet) {
  // No schedule at all yet: dive at the next fleets for one to fall back on (with its gap)
  // should branch and cut not settle this fleet in time, then come back to this fleet.
  // They may use half of the remaining time; branch and cut keeps the other half.
  const double keep = 0.5 * remaining();
  for (int more = fleet + 1; more <= fleet + 3 && !have_ && remaining() > keep; ++more) {
    fix_fleet(more);
    if (arc_->solver.isProvenOptimal()) dive(more, flights_bound(more));
  }
  fix_fleet(fleet);
}

bool FleetSolve::branch_and_cut_at(int fleet, long long flights_here) {
  const sdk::Plan& plan = rep_.plan;
  const bool improve = have_ && plan.fleet_size == fleet;
  const double cutoff = improve ? static_cast<double>(flight_count(plan)) - 0.5 : kInf;
  Stage s = run_arc_cbc(*arc_, opt_, handler_, deadline_, 1.0 - 1e-3, cutoff, rep_);
  if (improve && s.kind == Stage::infeasible) {
    proven_ = true;  // nothing with fewer flights exists at this fleet
    how_ = "branch and cut proved that no schedule with fewer flights exists";
    return false;
  }
  if (improve && s.kind != Stage::solution) {
    if (s.bound > -1e30)
      bound_ = std::max(
          bound_, std::min(plan.objective,
                           fleet + alpha_ * static_cast<double>(std::max(
                                                flights_at_least(in_, s.bound), flights_here))));
    return false;  // time limit with the dive's incumbent
  }
  if (s.kind == Stage::solution) {
    take(std::move(s.schedule));
    const auto nb = static_cast<double>(flights_at_least(in_, s.bound));
    bound_ = std::max(
        bound_, std::min(fleet + alpha_ * std::max<double>(nb, static_cast<double>(flights_here)),
                         plan.objective));
    if (s.finished && nb >= static_cast<double>(flight_count(plan))) {
      proven_ = true;
      how_ = fleet == fleet_lo_ ? "fleet at its LP bound, flights by branch and cut"
                                : "lower fleets proven infeasible, flights by branch and cut";
    }
    return false;
  }
  if (s.kind != Stage::infeasible) {
    if (s.bound > -1e30)
      bound_ =
          std::max(bound_, fleet + alpha_ * static_cast<double>(std::max(
                                                flights_at_least(in_, s.bound), flights_here)));
    return false;  // time limit (or CBC gave up)
  }
  fleet_infeasible(fleet);  // proven: no schedule with this fleet
  return true;
}

bool FleetSolve::branch_and_cut() {
  if (remaining() <= 0.0) return true;
  const sdk::Plan& plan = rep_.plan;
  // Scaled objective values of integer solutions are integers when 1/α is one.
  const double per_aircraft = 1.0 / objective_scale_;
  const bool integral =
      objective_scale_ != 1.0 && std::abs(per_aircraft - std::round(per_aircraft)) < 1e-6;
  Stage s = run_arc_cbc(*arc_, opt_, handler_, deadline_, integral ? 1.0 - 1e-3 : 0.0, kInf, rep_);
  if (s.bound > -1e30) s.bound *= objective_scale_;
  if (s.kind == Stage::solution) {
    take(std::move(s.schedule));
    bound_ = std::max(bound_, std::min(s.bound, plan.objective));
    if (s.finished && s.bound >= plan.objective - spacing_) {
      proven_ = true;
      how_ = "branch and cut";
    }
  } else if (s.kind == Stage::infeasible) {
    bound_ = kInf;
    return fail(sdk::PlanStatus::infeasible,
                "infeasible: CBC proved that no integer schedule exists (the LP relaxation is "
                "feasible; check "
                "charger limits and the charge times against the demand)");
  } else {
    bound_ = std::max(bound_, s.bound);
  }
  return true;
}

MilpReport FleetSolve::finalise() {
  if (finished_) return report();
  if (!have_) {
    fail(sdk::PlanStatus::time_limit_no_solution, time_message("without an integer solution"));
    return report();
  }
  sdk::Plan& plan = rep_.plan;
  const long long flights = flight_count(plan);
  if (proven_) bound_ = plan.objective;
  plan.best_bound = std::min(plan.objective, bound_);
  const double gap_abs = plan.objective - plan.best_bound;
  plan.relative_gap = plan.objective > 0.0 ? std::max(0.0, gap_abs / plan.objective) : 0.0;
  if (gap_abs < spacing_) {
    plan.status = sdk::PlanStatus::optimal;
    plan.best_bound = plan.objective;
    plan.relative_gap = 0.0;
    plan.message = "optimal (" + (how_.empty() ? std::string("bounds met") : how_) + "): fleet " +
                   std::to_string(plan.fleet_size) + ", " + std::to_string(flights) + " flights";
  } else {
    plan.status = sdk::PlanStatus::feasible;
    plan.message =
        std::string(remaining() <= 0.0 ? "time limit reached" : "stopped at the relative gap") +
        ": fleet " + std::to_string(plan.fleet_size) + ", objective " +
        fmt("%.6f", plan.objective) + ", bound " + fmt("%.6f", plan.best_bound) + ", gap " +
        fmt("%.3g %%", 100.0 * plan.relative_gap);
  }
  if (alpha_ * static_cast<double>(flights) >= 0.5)
    log_.warn(
        "planner: flight_weight x flights = " + fmt("%.3f", alpha_ * static_cast<double>(flights)) +
        " is not small against 1: the objective may trade aircraft for flights");
  plan.message += "; rows " + std::to_string(plan.rows) + ", columns " +
                  std::to_string(plan.columns) + ", LP bound " + fmt("%.6f", rep_.lp_bound);
  rep_.verification = verify_plan(in_, plan);
  if (!rep_.verification.empty() && opt_.count_boundary_aircraft && opt_.forbid_below_reserve) {
    plan.status = sdk::PlanStatus::error;
    plan.message = "the solver's plan failed verification: " + rep_.verification.front();
    log_.error("planner: " + plan.message);
  }
  stop();
  if (log_.enabled(sdk::LogLevel::info))
    log_.info("planner: " + std::string(sdk::to_string(plan.status)) + ", " + plan.message +
              "; total " + fmt("%.3f s", plan.solve_s) + " (build " + fmt("%.3f", rep_.build_s) +
              ", LP " + fmt("%.3f", rep_.lp_s) + ", branch and cut " + fmt("%.3f", rep_.mip_s) +
              ")");
  return report();
}

}  // namespace vertisim::plugins::planner
