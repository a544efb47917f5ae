#pragma once
// The solve driver of docs/optimizer.md §4 as a class: the search state (incumbent, bound,
// proof, deadline, report) and one method per stage. solve_fleet_milp_report() runs them in
// order:
//
//   validate -> coarse_pass -> build -> root_lp -+-> fleet_bounds -> use_coarse_schedule
//                                               |     -> search_at_fleet(F_lo), (F_lo + 1), ...
//                                               +-> branch_and_cut            (plain form)
//   -> finalise
//
// A stage returning false has given the plan its final status (error, infeasible or
// time_limit_no_solution, with a message); finalise() then returns the report as it stands.
// Each stage may also be called alone (tests do), after the stages before it in the order
// above. build() takes cbc_mutex() and holds it until the FleetSolve is destroyed: on that
// thread, nothing else that takes it (energy_free_fleet_bound(), another solve) may run
// meanwhile.
//
// Units: seconds of wall clock; fleet in aircraft; flights in departures (Σ count); the
// objective is fleet + α · flights (α = MilpOptions::flight_weight).

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "cbc_driver.hpp"
#include "cbc_log.hpp"
#include "deadline.hpp"
#include "fleet_milp.hpp"
#include "plan_check.hpp"
#include "solver_deadline.hpp"
#include "vertisim/sdk/fleet_planner.hpp"
#include "vertisim/sdk/log.hpp"

namespace vertisim::plugins::planner {

class FleetSolve {
 public:
  // The deadline is options.time_limit_s from now on options.clock (the steady clock when
  // empty). `inputs` and `options` must outlive the FleetSolve.
  FleetSolve(const sdk::PlanningInputs& inputs, const MilpOptions& options,
             const sdk::Log& log = {});
  FleetSolve(const FleetSolve&) = delete;
  FleetSolve& operator=(const FleetSolve&) = delete;

  // Checks the inputs (status error, "invalid planning inputs: ..."), the options (error,
  // "invalid options: ...") and structural_infeasibilities() (infeasible, "infeasible: ...").
  bool validate();
  // Strengthened form, coarse_first, both fixes, K >= 24 and even: solves the day on K/2 levels
  // with 40 % of the time limit and keeps its schedule lifted to K levels for
  // use_coarse_schedule(). Otherwise does nothing.
  void coarse_pass();
  // Takes cbc_mutex(), computes the energy-free bound (strengthened form), builds and loads the
  // model, writes MilpOptions::model_file (error when it cannot) and scales the plain form's
  // objective by 1/α.
  bool build();
  // Root LP relaxation of the combined objective (build() first if not done): report().lp_bound
  // and the bound. Infeasible LP: status infeasible with diagnose_infeasibility()'s reason;
  // LP not solved in time: time_limit_no_solution.
  bool root_lp();
  // Which limits make the LP infeasible: re-solves without the parking rows, then also without
  // the charger rows, and returns what it found ("; without the parking limits it is feasible:
  // ..." / "; without the charger limits ... feasible: ..."), or "" when neither helps. The
  // limits stay lifted: call it only when the solve ends infeasible.
  std::string diagnose_infeasibility();
  // Strengthened form, after root_lp(): the fleet LP (F_lo = ceil(its value), at least the
  // energy-free bound; its reduced costs for reduced-cost fixing) and the flights LP at F_lo
  // (the least flights at that fleet). Leaves the unit flight costs as the objective.
  void fleet_bounds();
  // Takes the coarse pass's lifted schedule as the first incumbent when it passes verify_plan().
  void use_coarse_schedule();
  // Strengthened form, after fleet_bounds(): looks for a schedule with `fleet` aircraft (fix the
  // fleet, reduced-cost fixing, LP, fractional dive, fallback dives at fleet + 1..3 while no
  // schedule exists, branch and cut). Returns true when fleet + 1 is to be searched next (this
  // fleet proven infeasible), false when the search is over (proven, time limit, or a
  // schedule found by branch and cut).
  bool search_at_fleet(int fleet);
  // Plain form, after root_lp(): branch and cut on the combined objective.
  bool branch_and_cut();
  // The final status (optimal, feasible with its gap, time_limit_no_solution without a
  // schedule), the message, verify_plan() of the plan and the solve time.
  MilpReport finalise();

  // State.
  bool strengthened() const { return strong_; }
  bool finished() const { return finished_; }      // a stage gave the final status
  bool has_incumbent() const { return have_; }     // report().plan holds a schedule
  bool proven() const { return proven_; }          // the incumbent is optimal
  const std::string& how() const { return how_; }  // how it was proven
  double bound() const { return bound_; }          // on the objective
  int fleet_lower_bound() const { return fleet_lo_; }
  long long flights_lower_bound() const { return flights_lo_; }
  double remaining() const;  // seconds to the deadline (< 0: passed)
  bool searching() const { return !proven_ && remaining() > 0.0; }
  MilpReport report() const;  // as it stands, the deadline stops counted so far included

 private:
  bool stop();  // the plan's status is final: records the solve time, returns false
  bool fail(sdk::PlanStatus status, std::string message);
  // The deadline has passed: fails with "time limit ... reached before <before>".
  bool out_of_time(const std::string& before);
  std::string time_message(const std::string& when) const;
  // Keeps the schedule when it has a lower objective than the incumbent (or there is none).
  void take(Schedule s);
  // Fixes the fleet at f, fixes the columns reduced-cost fixing excludes at f and re-optimises
  // the LP. Returns the number of columns fixed.
  std::int64_t fix_fleet(int f);
  // The least number of flights of a schedule at the fixed fleet f (the LP just solved).
  long long flights_bound(int f) const;
  // The fractional dive at the fixed fleet f for a schedule with at most flights_here flights;
  // a schedule found becomes the incumbent (take). Returns whether it found one.
  bool dive(int f, long long flights_here);
  // No schedule yet: dives at fleet + 1..3 (within half the remaining time), then fleet again.
  void fallback_dives(int fleet);
  // Branch and cut at the fixed fleet (search_at_fleet's last step), same return value.
  bool branch_and_cut_at(int fleet, long long flights_here);
  // No schedule has `fleet` aircraft: the fleet bound becomes fleet + 1.
  void fleet_infeasible(int fleet);
  const char* at_the_lp_bounds(int fleet) const;

  const sdk::PlanningInputs& in_;
  const MilpOptions& opt_;
  sdk::Log log_;
  Clock::time_point t0_;  // for the solve time (always the steady clock)
  Deadline deadline_;
  double alpha_;
  bool strong_;
  double spacing_;  // objective values of different integer solutions differ by at least this
  MilpReport rep_;

  std::optional<Schedule> lifted_;  // the coarse pass's schedule on K levels
  std::unique_lock<std::mutex> lock_;
  CbcLogHandler handler_;
  std::unique_ptr<ArcModel> arc_;             // after build()
  std::shared_ptr<DeadlineStops> arc_stops_;  // the stops of arc_'s deadline handler
  double objective_scale_ = 1.0;              // the plain form's objective is scaled by 1/α
  Clock::time_point lp0_{};                   // start of the root LP

  // The incumbent schedule (rep_.plan) and what is proven about it.
  bool finished_ = false;
  bool have_ = false;
  bool proven_ = false;
  double bound_ = -std::numeric_limits<double>::infinity();
  std::string how_;
  int fleet_lo_ = 0;
  long long flights_lo_ = 0;
  std::vector<double> fleet_rc_;  // reduced costs of the fleet LP
  std::map<int, bool> dived_;     // fleets the dive has run at
};

}  // namespace vertisim::plugins::planner
