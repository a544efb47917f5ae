#pragma once
// dispatch.optimized: the system manager of the paper's simulation-optimization loop (§IV-C;
// DESIGN.md §5). It asks the host for a fleet plan (needs_plan(): the host solves it with the
// planner plugin, or reads `planning.plan`, and places the plan's fleet), then flies it.
//
// Tasks. Every planned flight (origin, destination, step t, level k) and charge session
// (vertiport, step t, level x -> y) of the periodic day is a task due at t * step_s. Tasks of
// the same count are separate tasks.
//
// Assignment. At a task's due time (a wake_at per step with tasks) and whenever an aircraft
// becomes idle, the due tasks of each vertiport are served in order (due time, then flights
// before charges, then the higher required level first). A flight needs an idle aircraft at its
// origin with SoC >= the level's SoC (reserve + k · level_soc); a charge needs one with
// SoC >= level x's. Among the eligible the one with the least charge takes it (best fit: the
// fuller ones stay for the flights that need them; assigning the highest requirement first
// makes this greedy match as many tasks as any assignment could). A flight boards up to every
// seat of the passengers waiting for its destination (0 waiting: it repositions). A charge
// goes to level y's SoC; when no idle aircraft there is below that SoC the session is not
// needed and is skipped (counted).
//
// Holding. An aircraft that is ready early waits: nothing is commanded before its due time.
// FATO queues and separation delay the lift-off on their own (the simulation models them).
//
// Behind the plan. A task that finds no eligible aircraft at its due time stays pending and is
// served first-come (by due time) as soon as an eligible aircraft is idle there; it is never
// dropped within the day. Its delay (command time - due time) is measured. A flight whose
// command the host refuses (e.g. the wind at the real departure time needs more energy than the
// plan's rounded-up κ) is retried with the next eligible aircraft, else stays pending.
//
// After the horizon (the drain period: no new passengers), only the next day's planned flights
// that find passengers waiting are flown: a periodic plan carries the last flights of the day
// over into step 0 of the next one.
//
// Metrics (appended to the run summary): plan.fleet, plan.flights.planned / flown / pending_at_end
// / after_horizon, plan.charges.planned / started / skipped / pending_at_end,
// plan.flight_delay_s.mean / p95 / max, plan.charge_delay_s.mean / max, plan.late_flights
// (delay > late_after), plan.rejected_commands.
//
// Parameters:
//   late_after: 1 min   a flight commanded later than this after its due time counts as late

#include <cstdint>
#include <vector>

#include "vertisim/sdk/dispatch_policy.hpp"

namespace vertisim::plugins {

class OptimizedDispatch final : public sdk::DispatchPolicy {
 public:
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
  };
  const std::vector<Task>& tasks() const { return tasks_; }

 private:
  void build_tasks(const sdk::RunPlan& plan);
  void serve(const sdk::NetworkView& view, sdk::CommandSink& commands);

  double late_after_s_ = 60.0;
  double horizon_s_ = 0.0;
  sdk::Log log_;
  bool started_ = false;
  int fleet_ = 0;
  double reserve_soc_ = 0.0;
  double level_soc_ = 0.0;
  std::vector<Task> tasks_;     // sorted by (due, flight first, level descending)
  std::size_t first_open_ = 0;  // tasks before it are all done or skipped
  std::int64_t rejected_ = 0;
};

}  // namespace vertisim::plugins
