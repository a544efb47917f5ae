#pragma once
// dispatch.optimized: the system manager of the paper's simulation-optimization loop (§IV-C;
// docs/plugins.md). It asks the host for a fleet plan (needs_plan(): the host solves it with the
// planner plugin, or reads `planning.plan`, and places the plan's fleet), then flies it.
//
// Tasks. Every planned flight (origin, destination, step t, level k) and charge session
// (vertiport, step t, level x -> y) of the periodic day is a task due at t * step_s. Tasks of
// the same count are separate tasks.
//
// Itineraries. Before the first event the plan's flow is decomposed exactly into one itinerary
// per aircraft of sdk::fleet_at_start() (plan_itineraries.hpp): walking the steps, every task
// starting at (vertiport i, level k, step t) takes an aircraft present at exactly (i, k) at t —
// idle there since an earlier step, arriving there at t, or starting there — the one that
// arrived first, then the lowest index. A node with fewer aircraft than tasks means the plan's
// flows do not balance: the first on_event throws a std::runtime_error naming the vertiport
// index, level, step and both counts. So the itineraries use every planned arc exactly as often
// as the plan does. Real aircraft are matched to the itineraries' starting aircraft: the host
// places the fleet in sdk::fleet_at_start() order, so aircraft id a takes itinerary a when it is
// at (or, airborne at the start, bound for) that vertiport with that level's SoC; the others
// take the remaining itineraries at their vertiport, nearest SoC first. An itinerary that finds
// no aircraft is flown only through swaps (below); its tasks are counted in
// plan.tasks_without_rotation (0 whenever the host placed the plan's fleet).
//
// Flying to plan. At a task's due time (a wake_at per step with tasks) and whenever an aircraft
// becomes idle, every due task that is the next open task of its itinerary is served by the
// aircraft holding that itinerary when it is idle at the task's vertiport; a task waits for the
// earlier tasks of its itinerary. A flight boards up to every seat of the passengers waiting for
// its destination (0 waiting: it repositions). A charge goes to its target (below); when the
// aircraft already holds it the session is not needed and is skipped (counted). Nothing is
// commanded before its due time (an aircraft ready early holds); FATO queues and separation
// delay the lift-off on their own. A day like the plan's (its τ, κ and session lengths, no
// queues) flies every planned task on time, each by the aircraft the decomposition names.
//
// Recovery, for a day that deviates from the plan (the real wind is not the plan's, queues):
//  - late: a task whose aircraft is not idle at its vertiport at the due time waits for it and is
//    commanded the moment it is (unless a swap takes it); it is never dropped within the day.
//    Its delay (command time - due time) is measured; a flight commanded at or after the end of
//    its planned step (due + step_s) is counted in plan.flights.off_step.
//  - swap (plan.recovery.swaps): a due flight whose own aircraft is not idle at the origin (once
//    every state change of the due tick is done: from the due time's wakeup on; one already
//    down there — landing, taxiing in, deboarding — is waited for), or is
//    idle there without the energy for it (SoC - estimate_flight(origin, destination, boarding,
//    now).soc_used below the reserve, the host's rule, or the host refuses the command: it may
//    count more, e.g. an expected hold), goes to another aircraft idle there that can fly it
//    and whose own next task is not yet due (the one whose next task is latest, none counting
//    as latest, then the lowest id). The two aircraft exchange the rest of their itineraries
//    from that moment, so both rotations stay whole.
//  - longer charge (plan.recovery.longer_charges): a planned session targets its target
//    level's SoC, unless that would not carry the itinerary's next task, when it is a flight,
//    above the reserve (estimate_flight at that flight's due time with every seat taken): then
//    it targets that flight's need plus the reserve plus energy_margin, at most 1 (counted).
//  - extra charge (plan.recovery.extra_charges): a due flight whose aircraft lacks the energy and
//    finds no swap charges, where the vertiport has chargers, to what the flight needs (every
//    seat, at now and at the end of that charge, plus the reserve and energy_margin, at most 1)
//    and flies when idle again. Without a charger (or already full) the flight is commanded and
//    the host's refusal is counted (plan.rejected_commands) and retried at the next event, as is
//    any refused command.
//
// After the horizon (the drain period: no new passengers) the plan goes on into the next day,
// which is the same periodic day: the aircraft that ends the day on itinerary a stands where
// itinerary b starts (the plan's state at the cut; next_day_itineraries() pairs equal nodes) and
// flies b's tasks one day later, by the same rules. Its flights carry whoever still waits — the
// last passengers of the day ride the next day's first flights — and free the pads the plan's
// arrivals after midnight need (a day that stopped at the horizon would fill them with parked
// aircraft and keep those arrivals holding).
//
// Metrics (appended to the run summary): plan.fleet, plan.flights.planned / flown / pending_at_end
// / after_horizon, plan.late_flights (delay > late_after), plan.flight_delay_s.mean / p95 / max,
// plan.charges.planned / started / skipped / pending_at_end, plan.charge_delay_s.mean / max,
// plan.rejected_commands, plan.tasks_without_rotation, plan.flights.off_step,
// plan.recovery.swaps / extra_charges / longer_charges.
//
// Parameters:
//   late_after: 1 min       a flight commanded later than this after its due time counts as late
//   energy_margin: 0.5 %    SoC kept above flight + reserve when a charge is sized for a flight

#include <cstdint>
#include <vector>

#include "plan_itineraries.hpp"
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
    bool next_day = false;  // a task of the following day, flown in the drain period
    bool done = false;
    bool skipped = false;
    double commanded_s = 0.0;
    int itinerary = -1;        // the itinerary it belongs to (the next day: continued)
    int aircraft = -1;         // the aircraft the decomposition names (its itinerary's at start)
    int flown_by = -1;         // the aircraft commanded
    double target_soc = 0.0;   // charges: the SoC commanded
    std::size_t position = 0;  // index in its itinerary
  };
  // After the first event: the tasks (sorted by due time, flights first, level descending) and
  // the decomposition they come from (task.itinerary indexes its itineraries).
  const std::vector<Task>& tasks() const { return tasks_; }
  const PlanItineraries& decomposition() const { return decomposition_; }

 private:
  void build_tasks(const sdk::RunPlan& plan);
  void match_aircraft(const sdk::NetworkView& view);
  void serve(const sdk::NetworkView& view, sdk::CommandSink& commands, bool tick_settled);
  std::vector<int> next_day_itineraries(const sdk::PlanningInputs& in) const;
  // The itinerary's next open task (index into tasks_), or -1 when it has none.
  int open_task(int itinerary);
  // True when `aircraft` holds an itinerary whose next open task is due by `now`.
  bool own_task_due(int aircraft, double now);
  double charge_target(const sdk::NetworkView& view, const Task& charge) const;
  // `taker` flies `itinerary` from now on; its own itinerary goes to the aircraft that held it.
  void exchange(int itinerary, int taker);

  double late_after_s_ = 60.0;
  double energy_margin_ = 0.005;
  double horizon_s_ = 0.0;
  sdk::Log log_;
  bool started_ = false;
  int fleet_ = 0;
  sdk::PlanningInputs grid_;  // the plan's grid: levels and their SoC
  PlanItineraries decomposition_;
  std::vector<Task> tasks_;                 // sorted by (due, flight first, level descending)
  std::vector<std::vector<int>> rotation_;  // per itinerary: its tasks, in order
  std::vector<std::size_t> next_;           // per itinerary: position of its next open task
  std::vector<int> holder_;                 // per itinerary: the aircraft flying it, or -1
  std::vector<int> itinerary_of_;           // per aircraft: its itinerary, or -1
  std::size_t first_open_ = 0;              // tasks before it are all done or skipped
  std::int64_t rejected_ = 0;
  std::int64_t unassigned_ = 0;  // tasks of itineraries no aircraft was matched to
  std::int64_t swaps_ = 0;
  std::int64_t extra_charges_ = 0;
  std::int64_t longer_charges_ = 0;
};

}  // namespace vertisim::plugins
