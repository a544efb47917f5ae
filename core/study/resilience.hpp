#pragma once
// What the study's evaluation counts (docs/study.md, "Evaluation"): each day a plan is flown on
// is a day simulation whose run summary says what happened — spill, safety events (an aircraft
// whose battery ran empty, a landing below the reserve), diversions and ground delays — or a run
// that failed (an exception, e.g. an audit). The resilience of a plan counts its sample days by
// what happened, and the resilient fleet of a distance is the smallest fleet whose plan flies
// enough sample days with zero spill, no safety event and no failure; when no plan does, the
// cause says why. The tables these go into (validations, cross, sample_runs, resilience,
// resilient_fleet) are made here too, so that columns and rows are defined side by side.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "study/study_database.hpp"
#include "vertisim/sdk/output_sink.hpp"

namespace vertisim::study {

// A run-summary metric by name; NaN when the summary does not have it.
double metric(const sdk::RunSummary& summary, const std::string& name);

// One day simulation of a plan. Counts are -1 (NULL in the tables) for a run that failed.
struct DayOutcome {
  int passengers = 0;  // passengers.arrived; every passenger of the day for a failed run
  int spill = -1;      // passengers.unserved
  int planned = 0, flown = 0;
  double delay_mean_s = NAN, delay_p95_s = NAN, delay_max_s = NAN, energy_kwh = NAN;
  // Safety and operations (a metric the summary does not have, e.g. of an older simulator,
  // counts as 0; min_landing_soc is NaN then).
  int energy_exhausted = -1, reserve_intrusions = -1;
  double min_landing_soc = NAN;
  int diversions = -1, ground_delays = -1, min_energy_priorities = -1;
  double ground_delay_s = NAN;
  // Plan adherence (dispatch.optimized's plan.* metrics; -1 when absent).
  int off_step = -1, swaps = -1, recharges = -1, unassigned = -1;
  std::string error;  // not empty: the run failed

  bool failed() const { return !error.empty(); }
  bool has_spill() const { return !failed() && spill != 0; }
  // An aircraft's battery ran empty, or an aircraft landed below the reserve.
  bool safety_event() const {
    return !failed() && (energy_exhausted > 0 || reserve_intrusions > 0);
  }
  // What the resilience rule asks of a day: zero spill, no safety event, no failure.
  bool clean() const { return !failed() && spill == 0 && !safety_event(); }
  // What a replay of a verified plan must give (docs/study.md, "Replay"): every planned flight
  // flown in its planned step by the aircraft the plan's decomposition names, no recovery, no
  // spill, no safety event.
  bool flown_as_planned() const {
    return clean() && planned > 0 && flown == planned && off_step == 0 && swaps == 0 &&
           recharges == 0 && unassigned == 0;
  }
};

// The outcome of a day whose run finished, from its summary.
DayOutcome day_outcome(const sdk::RunSummary& summary);
// The outcome of a day whose run failed with `error`, for `passengers` passengers.
DayOutcome failed_day(std::string error, int passengers);

// A plan's sample days counted by what happened. A day can have spill and a safety event; a
// failed day has neither (its run has no summary): zero_spill + spill + failed = days.
struct ResilienceCount {
  int days = 0;
  int zero_spill = 0;  // runs that finished with no spill (safety events or not)
  int spill = 0;       // runs that finished with spill
  int safety = 0;      // runs that finished with energy exhausted or a reserve intrusion
  int exhausted = 0;   // ... of which with an aircraft's battery empty
  int reserve = 0;     // ... of which with a landing below the reserve
  int failed = 0;      // runs that failed
  int clean = 0;       // zero spill, no safety event, no failure
  void add(const DayOutcome& day);
  double share() const { return days > 0 ? static_cast<double>(clean) / days : 0.0; }
};

struct PlanResilience {
  int cluster = 0, fleet = 0;
  ResilienceCount count;
};

struct ResilientFleet {
  int fleet = -1, cluster = -1;  // -1: no plan reaches the share
  double share = NAN;
  std::string cause;  // why no plan reaches it; empty when one does
};

// The smallest fleet among `plans` (in cluster order; the first of equal fleets) whose clean
// share reaches `required`. Otherwise the cause, from the counts of the best candidate (highest
// clean share, then smallest fleet): "spill on 12 of 100 days; safety events on 3 days; failed
// runs on 2 days", or "no plan (6 infeasible, 2 failed cells)" from `unplanned_statuses` (the
// statuses of the distance's cells without a plan) when `plans` is empty.
ResilientFleet resilient_fleet(const std::vector<PlanResilience>& plans, double required,
                               const std::vector<std::string>& unplanned_statuses);

// ---- The evaluation's tables (docs/study.md lists their columns) ----

Cell opt(double v);                      // NULL unless finite
Cell opt_int(int v);                     // NULL when negative
Cell opt_text(const std::string& text);  // NULL when empty

struct EvaluationRows {
  std::vector<std::vector<Cell>> validations, cross, samples, resilience, resilient, replays;
};

// A plan replayed in its own world (planning.replay) on its cluster's medoid day.
std::vector<Cell> replay_row(double distance_mi, int cluster, int fleet, const DayOutcome& r);

// A plan flown on its own cluster's medoid day.
std::vector<Cell> validation_row(double distance_mi, int cluster, const std::string& day, int fleet,
                                 const DayOutcome& r);
// A plan flown on the medoid day of cluster `day_cluster`.
std::vector<Cell> cross_row(double distance_mi, int plan_cluster, int day_cluster,
                            const std::string& day, const DayOutcome& r);
// A plan flown on a sample day.
std::vector<Cell> sample_row(double distance_mi, int plan_cluster, const std::string& day,
                             const DayOutcome& r);
std::vector<Cell> resilience_row(double distance_mi, const PlanResilience& p);
std::vector<Cell> resilient_row(double distance_mi, const ResilientFleet& r,
                                std::int64_t sample_days);

// validations, cross, sample_runs, resilience, resilient_fleet, replays.
std::vector<StudyTable> evaluation_tables(EvaluationRows rows);

}  // namespace vertisim::study
