#include "study/resilience.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace vertisim::study {
namespace {

// A count metric: 0 when absent (a simulator that does not record it has not seen it).
int count_of(const sdk::RunSummary& s, const std::string& name) {
  const double v = metric(s, name);
  return std::isfinite(v) ? static_cast<int>(std::lround(v)) : 0;
}

std::string days_text(int n) {
  return std::to_string(n) + (n == 1 ? " day" : " days");
}

}  // namespace

double metric(const sdk::RunSummary& s, const std::string& name) {
  for (const auto& m : s.metrics)
    if (m.name == name) return m.value;
  return NAN;
}

DayOutcome day_outcome(const sdk::RunSummary& s) {
  DayOutcome r;
  r.passengers = count_of(s, "passengers.arrived");
  const double unserved = metric(s, "passengers.unserved");
  if (!std::isfinite(unserved)) {
    // Spill is what the study counts: a run that does not say it is not a day with zero spill.
    return failed_day("the run summary has no passengers.unserved", r.passengers);
  }
  r.spill = static_cast<int>(std::lround(unserved));
  r.planned = count_of(s, "plan.flights.planned");
  r.flown = count_of(s, "plan.flights.flown");
  r.delay_mean_s = metric(s, "plan.flight_delay_s.mean");
  r.delay_p95_s = metric(s, "plan.flight_delay_s.p95");
  r.delay_max_s = metric(s, "plan.flight_delay_s.max");
  r.energy_kwh = metric(s, "energy.flight_kwh");
  r.energy_exhausted = count_of(s, "safety.energy_exhausted");
  r.reserve_intrusions = count_of(s, "safety.reserve_intrusions");
  r.min_landing_soc = metric(s, "safety.min_landing_soc");
  r.diversions = count_of(s, "operations.diversions");
  r.ground_delays = count_of(s, "operations.ground_delays");
  const double delay = metric(s, "operations.ground_delay_s");
  r.ground_delay_s = std::isfinite(delay) ? delay : 0.0;
  r.min_energy_priorities = count_of(s, "operations.min_energy_priorities");
  const auto plan_count = [&](const char* name) {
    const double v = metric(s, name);
    return std::isfinite(v) ? static_cast<int>(std::lround(v)) : -1;
  };
  r.off_step = plan_count("plan.flights.off_step");
  r.swaps = plan_count("plan.recovery.swaps");
  const int extra = plan_count("plan.recovery.extra_charges");
  const int longer = plan_count("plan.recovery.longer_charges");
  r.recharges = extra < 0 || longer < 0 ? -1 : extra + longer;
  r.unassigned = plan_count("plan.tasks_without_rotation");
  return r;
}

std::vector<Cell> replay_row(double distance_mi, int cluster, int fleet, const DayOutcome& r) {
  return {distance_mi,
          static_cast<std::int64_t>(cluster),
          static_cast<std::int64_t>(fleet),
          static_cast<std::int64_t>(r.planned),
          r.failed() ? Cell{} : Cell{static_cast<std::int64_t>(r.flown)},
          r.failed() ? Cell{} : opt_int(r.off_step),
          r.failed() ? Cell{} : opt_int(r.spill),
          r.failed() ? Cell{} : opt_int(r.swaps),
          r.failed() ? Cell{} : opt_int(r.recharges),
          r.failed() ? Cell{} : opt_int(r.energy_exhausted),
          static_cast<std::int64_t>(r.flown_as_planned() ? 1 : 0),
          opt_text(r.error)};
}

DayOutcome failed_day(std::string error, int passengers) {
  DayOutcome r;
  r.error = error.empty() ? std::string("the run failed") : std::move(error);
  r.passengers = passengers;
  return r;
}

void ResilienceCount::add(const DayOutcome& day) {
  ++days;
  if (day.failed()) {
    ++failed;
    return;
  }
  if (day.spill == 0)
    ++zero_spill;
  else
    ++spill;
  if (day.safety_event()) ++safety;
  if (day.energy_exhausted > 0) ++exhausted;
  if (day.reserve_intrusions > 0) ++reserve;
  if (day.clean()) ++clean;
}

ResilientFleet resilient_fleet(const std::vector<PlanResilience>& plans, double required,
                               const std::vector<std::string>& unplanned_statuses) {
  ResilientFleet out;
  const PlanResilience* best = nullptr;  // the best candidate: highest share, then fleet
  for (const PlanResilience& p : plans) {
    const double share = p.count.share();
    if (p.count.days > 0 && share >= required - 1e-12 && (out.fleet < 0 || p.fleet < out.fleet)) {
      out.fleet = p.fleet;
      out.cluster = p.cluster;
      out.share = share;
    }
    if (best == nullptr || share > best->count.share() + 1e-12 ||
        (std::abs(share - best->count.share()) <= 1e-12 && p.fleet < best->fleet))
      best = &p;
  }
  if (out.fleet >= 0) return out;
  if (best == nullptr) {
    // Which statuses kept every cell of the distance from a plan, in a fixed order.
    std::map<std::string, int> n;
    for (const std::string& s : unplanned_statuses) ++n[s];
    std::string parts;
    const auto part = [&](const std::string& status, const std::string& text) {
      const auto it = n.find(status);
      if (it == n.end()) return;
      parts += (parts.empty() ? "" : ", ") + std::to_string(it->second) + " " + text;
      n.erase(it);
    };
    part("infeasible", "infeasible");
    part("time_limit", "time limit");
    part("failed", "failed");
    for (const auto& [status, count] : std::map<std::string, int>(n)) part(status, status);
    out.cause = parts.empty() ? "no plan" : "no plan (" + parts + " cells)";
    return out;
  }
  const ResilienceCount& c = best->count;
  if (c.days == 0) {
    out.cause = "no sample days";
    return out;
  }
  std::string cause;
  const auto add = [&](int n, const std::string& what) {
    if (n <= 0) return;
    cause += (cause.empty() ? what + " on " + std::to_string(n) + " of " + days_text(c.days)
                            : "; " + what + " on " + days_text(n));
  };
  add(c.spill, "spill");
  add(c.safety, "safety events");
  add(c.failed, "failed runs");
  // Every day clean but the share still short cannot happen (clean = days then); say so.
  out.cause = cause.empty() ? "share below the required" : cause;
  return out;
}

Cell opt(double v) {
  return std::isfinite(v) ? Cell{v} : Cell{};
}
Cell opt_int(int v) {
  return v >= 0 ? Cell{static_cast<std::int64_t>(v)} : Cell{};
}
Cell opt_text(const std::string& text) {
  return text.empty() ? Cell{} : Cell{text};
}

namespace {
// A run's measure, NULL for a run that failed.
Cell ran(const DayOutcome& r, double v) {
  return r.failed() ? Cell{} : opt(v);
}
Cell ran_int(const DayOutcome& r, int v) {
  return r.failed() ? Cell{} : opt_int(v);
}
}  // namespace

std::vector<Cell> validation_row(double distance_mi, int cluster, const std::string& day, int fleet,
                                 const DayOutcome& r) {
  return {distance_mi,
          static_cast<std::int64_t>(cluster),
          day,
          static_cast<std::int64_t>(fleet),
          static_cast<std::int64_t>(r.passengers),
          ran_int(r, r.spill),
          ran_int(r, r.energy_exhausted),
          ran_int(r, r.reserve_intrusions),
          static_cast<std::int64_t>(r.planned),
          static_cast<std::int64_t>(r.flown),
          ran(r, r.delay_mean_s),
          ran(r, r.delay_p95_s),
          ran(r, r.delay_max_s),
          ran(r, r.energy_kwh),
          ran(r, r.min_landing_soc),
          ran_int(r, r.diversions),
          ran_int(r, r.ground_delays),
          ran(r, r.ground_delay_s),
          ran_int(r, r.min_energy_priorities),
          opt_text(r.error)};
}

std::vector<Cell> cross_row(double distance_mi, int plan_cluster, int day_cluster,
                            const std::string& day, const DayOutcome& r) {
  return {distance_mi,
          static_cast<std::int64_t>(plan_cluster),
          static_cast<std::int64_t>(day_cluster),
          day,
          static_cast<std::int64_t>(r.passengers),
          ran_int(r, r.spill),
          ran_int(r, r.energy_exhausted),
          ran_int(r, r.reserve_intrusions),
          opt_text(r.error)};
}

std::vector<Cell> sample_row(double distance_mi, int plan_cluster, const std::string& day,
                             const DayOutcome& r) {
  return {distance_mi,
          static_cast<std::int64_t>(plan_cluster),
          day,
          static_cast<std::int64_t>(r.passengers),
          ran_int(r, r.spill),
          ran_int(r, r.energy_exhausted),
          ran_int(r, r.reserve_intrusions),
          ran(r, r.min_landing_soc),
          ran_int(r, r.diversions),
          ran_int(r, r.ground_delays),
          opt_text(r.error)};
}

std::vector<Cell> resilience_row(double distance_mi, const PlanResilience& p) {
  const ResilienceCount& c = p.count;
  const auto i = [](int v) { return Cell{static_cast<std::int64_t>(v)}; };
  return {distance_mi, i(p.cluster), i(p.fleet),  i(c.days),      i(c.zero_spill), c.share(),
          i(c.failed), i(c.spill),   i(c.safety), i(c.exhausted), i(c.reserve),    i(c.clean)};
}

std::vector<Cell> resilient_row(double distance_mi, const ResilientFleet& r,
                                std::int64_t sample_days) {
  return {distance_mi,
          opt_int(r.fleet),
          r.cluster >= 0 ? Cell{static_cast<std::int64_t>(r.cluster)} : Cell{},
          opt(r.share),
          sample_days,
          opt_text(r.cause)};
}

std::vector<StudyTable> evaluation_tables(EvaluationRows rows) {
  std::vector<StudyTable> tables;
  tables.push_back(table_of("validations",
                            {{"distance_mi", "REAL"},
                             {"cluster", "INTEGER"},
                             {"day", "TEXT"},
                             {"fleet", "INTEGER"},
                             {"passengers", "INTEGER"},
                             {"spill", "INTEGER"},
                             {"energy_exhausted", "INTEGER"},
                             {"reserve_intrusions", "INTEGER"},
                             {"flights_planned", "INTEGER"},
                             {"flights_flown", "INTEGER"},
                             {"delay_mean_s", "REAL"},
                             {"delay_p95_s", "REAL"},
                             {"delay_max_s", "REAL"},
                             {"energy_kwh", "REAL"},
                             {"min_landing_soc", "REAL"},
                             {"diversions", "INTEGER"},
                             {"ground_delays", "INTEGER"},
                             {"ground_delay_s", "REAL"},
                             {"min_energy_priorities", "INTEGER"},
                             {"error", "TEXT"}},
                            std::move(rows.validations)));
  tables.push_back(table_of("cross",
                            {{"distance_mi", "REAL"},
                             {"plan_cluster", "INTEGER"},
                             {"day_cluster", "INTEGER"},
                             {"day", "TEXT"},
                             {"passengers", "INTEGER"},
                             {"spill", "INTEGER"},
                             {"energy_exhausted", "INTEGER"},
                             {"reserve_intrusions", "INTEGER"},
                             {"error", "TEXT"}},
                            std::move(rows.cross)));
  tables.push_back(table_of("sample_runs",
                            {{"distance_mi", "REAL"},
                             {"plan_cluster", "INTEGER"},
                             {"day", "TEXT"},
                             {"passengers", "INTEGER"},
                             {"spill", "INTEGER"},
                             {"energy_exhausted", "INTEGER"},
                             {"reserve_intrusions", "INTEGER"},
                             {"min_landing_soc", "REAL"},
                             {"diversions", "INTEGER"},
                             {"ground_delays", "INTEGER"},
                             {"error", "TEXT"}},
                            std::move(rows.samples)));
  tables.push_back(table_of("resilience",
                            {{"distance_mi", "REAL"},
                             {"plan_cluster", "INTEGER"},
                             {"fleet", "INTEGER"},
                             {"days", "INTEGER"},
                             {"zero_spill_days", "INTEGER"},
                             {"share", "REAL"},
                             {"failed_days", "INTEGER"},
                             {"spill_days", "INTEGER"},
                             {"safety_days", "INTEGER"},
                             {"exhausted_days", "INTEGER"},
                             {"reserve_days", "INTEGER"},
                             {"clean_days", "INTEGER"}},
                            std::move(rows.resilience)));
  tables.push_back(table_of("resilient_fleet",
                            {{"distance_mi", "REAL"},
                             {"fleet", "INTEGER"},
                             {"plan_cluster", "INTEGER"},
                             {"share", "REAL"},
                             {"sample_days", "INTEGER"},
                             {"cause", "TEXT"}},
                            std::move(rows.resilient)));
  tables.push_back(table_of("replays",
                            {{"distance_mi", "REAL"},
                             {"cluster", "INTEGER"},
                             {"fleet", "INTEGER"},
                             {"flights_planned", "INTEGER"},
                             {"flights_flown", "INTEGER"},
                             {"off_step", "INTEGER"},
                             {"spill", "INTEGER"},
                             {"swaps", "INTEGER"},
                             {"recharges", "INTEGER"},
                             {"energy_exhausted", "INTEGER"},
                             {"exact", "INTEGER"},
                             {"error", "TEXT"}},
                            std::move(rows.replays)));
  return tables;
}

}  // namespace vertisim::study
