#pragma once
// dispatch.optimized: the system manager of the paper's simulation-optimization loop (§IV-C;
// docs/plugins.md). It asks the host for a fleet plan (needs_plan(): the host solves it with the
// planner plugin, or reads `planning.plan`, and places the plan's fleet), then flies it.
//
// Tasks. Every planned flight (origin, destination, step t, level k) and charge session
// (vertiport, step t, level x -> y) of the periodic day is a task due at t * step_s. Tasks of
// the same count are separate tasks.
//
// Rotations. Before the first event the manager walks the plan step by step with one token per
// aircraft (its plan state: vertiport, level, step from which it is available; the fleet starts
// in sdk::fleet_at_start(), which is how the host placed it). Each task of step t at vertiport i
// and level k takes a token at (i, k) available by t (the lowest aircraft id among several; the
// lowest level above k when none has exactly k). For a plan whose flows balance (every plan of
// planner.fleet_milp is verified so) one always exists, and every aircraft gets its own rotation:
// the flights and charges it flies, in order. A flight moves its token to (j, k - kappa, t + tau),
// a charge to (i, y, t + d). Real aircraft are never worse off than their tokens while the day runs
// to plan: tau, kappa and d are rounded up, a flight uses at most kappa levels and a charge stops
// at exactly level y's SoC.
//
// Assignment. At a task's due time (a wake_at per step with tasks) and whenever an aircraft
// becomes idle, every due task whose aircraft is idle at the task's vertiport is commanded. A
// flight boards up to every seat of the passengers waiting for its destination (0 waiting: it
// repositions). A charge goes to level y's SoC; when the aircraft already holds that SoC the
// session is not needed and is skipped (counted). A task without a token (a plan whose flows
// do not balance) goes to the idle aircraft at its vertiport with the least charge that has
// the level's SoC.
//
// Holding. An aircraft that is ready early waits: nothing is commanded before its due time.
// FATO queues and separation delay the lift-off on their own (the simulation models them).
//
// Behind the plan. A task whose aircraft is not idle at its vertiport at the due time (FATO
// queues, holding or a late predecessor) waits for it and is commanded the moment it is idle
// there; it is never dropped within the day, and its delay (command time - due time) is
// measured. Tasks are not handed to another aircraft: that would break the rotations of both.
// A command the host refuses (e.g. the wind at the real departure time needs more energy than
// the plan's rounded-up kappa) is counted and retried at the next event.
//
// After the horizon (the drain period: no new passengers), only the next day's planned flights
// that find passengers waiting are flown: a periodic plan carries the last flights of the day
// over into step 0 of the next one.
//
// Metrics (appended to the run summary): plan.fleet, plan.flights.planned / flown / pending_at_end
// / after_horizon, plan.charges.planned / started / skipped / pending_at_end,
// plan.flight_delay_s.mean / p95 / max, plan.charge_delay_s.mean / max, plan.late_flights
// (delay > late_after), plan.rejected_commands, plan.tasks_without_rotation.
//
// Parameters:
//   late_after: 1 min   a flight commanded later than this after its due time counts as late

#include <cstdint>
#include <vector>

#include "vertisim/sdk/dispatch_policy.hpp"

namespace vertisim::plugins {

class OptimizedDispatch final : public sdk::DispatchPolicy {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  void configure(const sdk::PluginContext& context) override;
  bool needs_plan() const override { return true; }
  void on_event(const sdk::NetworkEvent& event, const sdk::NetworkView& view,
                sdk::CommandSink& commands) override;
  std::vector<sdk::Metric> metrics() const override;

  struct Task {
    bool flight = true;
    double due_s = 0.0;
    int vertiport = 0;      // origin of a flight
    int destination = -1;   // flights only
    int level = 0;          // flight: level at departure; charge: level at the start
    int to_level = 0;       // charges only
    bool next_day = false;  // a flight of the following day, flown in the drain period
    bool done = false;
    bool skipped = false;
    double commanded_s = 0.0;
    int aircraft = -1;  // from the rotations; -1: any eligible aircraft
  };
  const std::vector<Task>& tasks() const { return tasks_; }

 private:
  void build_tasks(const sdk::RunPlan& plan);
  void assign_rotations(const sdk::RunPlan& plan, const sdk::NetworkView& view);
  void serve(const sdk::NetworkView& view, sdk::CommandSink& commands);

  double late_after_s_ = 60.0;
  double horizon_s_ = 0.0;
  sdk::Log log_;
  bool started_ = false;
  int fleet_ = 0;
  sdk::PlanningInputs grid_;    // the plan's grid: levels and their SoC
  std::vector<Task> tasks_;     // sorted by (due, flight first, level descending)
  std::size_t first_open_ = 0;  // tasks before it are all done or skipped
  std::int64_t rejected_ = 0;
  std::int64_t unassigned_ = 0;  // tasks the rotations could not give an aircraft
};

}  // namespace vertisim::plugins
