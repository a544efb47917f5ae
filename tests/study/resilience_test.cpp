// What the study's evaluation counts (core/study/resilience): a day with spill, a day with a
// safety event and a failed run are told apart, a resilient fleet needs days with none of them,
// and where no plan is resilient the cause says why.
#include "study/resilience.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace {

using vertisim::sdk::RunSummary;
using namespace vertisim::study;

RunSummary summary(const std::map<std::string, double>& metrics) {
  RunSummary s;
  for (const auto& [name, value] : metrics) {
    vertisim::sdk::Metric m;
    m.name = name;
    m.value = value;
    s.metrics.push_back(m);
  }
  return s;
}

DayOutcome day(int spill, int exhausted = 0, int intrusions = 0) {
  return day_outcome(summary({{"passengers.arrived", 100},
                              {"passengers.unserved", static_cast<double>(spill)},
                              {"safety.energy_exhausted", static_cast<double>(exhausted)},
                              {"safety.reserve_intrusions", static_cast<double>(intrusions)}}));
}

TEST(Resilience, MetricsAbsentFromAnOlderRunCountAsZero) {
  const DayOutcome r =
      day_outcome(summary({{"passengers.arrived", 1006}, {"passengers.unserved", 0}}));
  EXPECT_FALSE(r.failed());
  EXPECT_EQ(r.passengers, 1006);
  EXPECT_EQ(r.spill, 0);
  EXPECT_EQ(r.energy_exhausted, 0);
  EXPECT_EQ(r.reserve_intrusions, 0);
  EXPECT_EQ(r.diversions, 0);
  EXPECT_EQ(r.ground_delays, 0);
  EXPECT_EQ(r.ground_delay_s, 0.0);
  EXPECT_TRUE(std::isnan(r.min_landing_soc));
  EXPECT_TRUE(r.clean());
}

TEST(Resilience, ReadsTheSafetyAndOperationsMetrics) {
  const DayOutcome r = day_outcome(summary({{"passengers.arrived", 900},
                                            {"passengers.unserved", 3},
                                            {"safety.energy_exhausted", 1},
                                            {"safety.reserve_intrusions", 4},
                                            {"safety.min_landing_soc", 0.12},
                                            {"operations.diversions", 2},
                                            {"operations.ground_delays", 5},
                                            {"operations.ground_delay_s", 1800},
                                            {"operations.min_energy_priorities", 6}}));
  EXPECT_EQ(r.spill, 3);
  EXPECT_EQ(r.energy_exhausted, 1);
  EXPECT_EQ(r.reserve_intrusions, 4);
  EXPECT_DOUBLE_EQ(r.min_landing_soc, 0.12);
  EXPECT_EQ(r.diversions, 2);
  EXPECT_EQ(r.ground_delays, 5);
  EXPECT_DOUBLE_EQ(r.ground_delay_s, 1800);
  EXPECT_EQ(r.min_energy_priorities, 6);
  EXPECT_TRUE(r.has_spill());
  EXPECT_TRUE(r.safety_event());
  EXPECT_FALSE(r.clean());
}

TEST(Resilience, ASafetyEventWithoutSpillIsNotACleanDay) {
  EXPECT_TRUE(day(0).clean());
  EXPECT_FALSE(day(0, 1).clean());
  EXPECT_TRUE(day(0, 1).safety_event());
  EXPECT_FALSE(day(0, 0, 1).clean());
  EXPECT_TRUE(day(0, 0, 1).safety_event());
  EXPECT_FALSE(day(2).clean());
  EXPECT_FALSE(day(2).safety_event());
}

TEST(Resilience, AFailedRunIsNeitherSpillNorZeroSpill) {
  const DayOutcome f = failed_day("audit: SoC fell below zero", 1006);
  EXPECT_TRUE(f.failed());
  EXPECT_FALSE(f.clean());
  EXPECT_FALSE(f.has_spill());
  EXPECT_FALSE(f.safety_event());
  EXPECT_EQ(f.error, "audit: SoC fell below zero");
  // A summary without the spill count is not a day with zero spill.
  const DayOutcome none = day_outcome(summary({{"passengers.arrived", 10}}));
  EXPECT_TRUE(none.failed());
  EXPECT_NE(none.error.find("passengers.unserved"), std::string::npos);
}

TEST(Resilience, CountsEachKindOfDayApart) {
  ResilienceCount c;
  for (const DayOutcome& d :
       {day(0), day(0), day(3), day(0, 1), day(2, 0, 1), day(0, 0, 2), failed_day("boom", 10)})
    c.add(d);
  EXPECT_EQ(c.days, 7);
  EXPECT_EQ(c.zero_spill, 4);
  EXPECT_EQ(c.spill, 2);
  EXPECT_EQ(c.failed, 1);
  EXPECT_EQ(c.zero_spill + c.spill + c.failed, c.days);
  EXPECT_EQ(c.safety, 3);
  EXPECT_EQ(c.exhausted, 1);
  EXPECT_EQ(c.reserve, 2);
  EXPECT_EQ(c.clean, 2);
  EXPECT_DOUBLE_EQ(c.share(), 2.0 / 7.0);
}

PlanResilience plan(int cluster, int fleet, int clean, int spill, int safety, int failed) {
  PlanResilience p{cluster, fleet, {}};
  for (int i = 0; i < clean; ++i) p.count.add(day(0));
  for (int i = 0; i < spill; ++i) p.count.add(day(5));
  for (int i = 0; i < safety; ++i) p.count.add(day(0, 1));
  for (int i = 0; i < failed; ++i) p.count.add(failed_day("boom", 10));
  return p;
}

TEST(Resilience, TheResilientFleetIsTheSmallestWithEnoughCleanDays) {
  // 19 of 20 clean = 95 %: enough; the smaller fleet of cluster 2 has a safety event too many.
  const std::vector<PlanResilience> plans = {plan(0, 30, 20, 0, 0, 0), plan(1, 26, 19, 1, 0, 0),
                                             plan(2, 24, 18, 1, 1, 0), plan(3, 26, 20, 0, 0, 0)};
  const ResilientFleet r = resilient_fleet(plans, 0.95, {});
  EXPECT_EQ(r.fleet, 26);
  EXPECT_EQ(r.cluster, 1);  // the first of the equal fleets
  EXPECT_DOUBLE_EQ(r.share, 0.95);
  EXPECT_EQ(r.cause, "");
  // Safety events and failed runs count against a plan like spill does.
  EXPECT_EQ(resilient_fleet({plan(0, 20, 18, 0, 2, 0)}, 0.95, {}).fleet, -1);
  EXPECT_EQ(resilient_fleet({plan(0, 20, 18, 0, 0, 2)}, 0.95, {}).fleet, -1);
}

TEST(Resilience, TheCauseComesFromTheBestCandidate) {
  // Best: cluster 1 (17 of 20 clean) over cluster 0 (10 of 20).
  const ResilientFleet r =
      resilient_fleet({plan(0, 20, 10, 10, 0, 0), plan(1, 25, 17, 1, 1, 1)}, 0.95, {});
  EXPECT_EQ(r.fleet, -1);
  EXPECT_EQ(r.cluster, -1);
  EXPECT_TRUE(std::isnan(r.share));
  EXPECT_EQ(r.cause, "spill on 1 of 20 days; safety events on 1 day; failed runs on 1 day");
  EXPECT_EQ(resilient_fleet({plan(0, 20, 10, 0, 0, 10)}, 0.95, {}).cause,
            "failed runs on 10 of 20 days");
  EXPECT_EQ(resilient_fleet({plan(0, 20, 17, 0, 3, 0)}, 0.95, {}).cause,
            "safety events on 3 of 20 days");
  // Of equal shares, the smaller fleet is the best candidate.
  EXPECT_EQ(resilient_fleet({plan(0, 30, 10, 0, 0, 10), plan(1, 20, 10, 10, 0, 0)}, 0.95, {}).cause,
            "spill on 10 of 20 days");
}

TEST(Resilience, WithoutAnyPlanTheCauseNamesTheCells) {
  EXPECT_EQ(resilient_fleet({}, 0.95, {"infeasible", "infeasible"}).cause,
            "no plan (2 infeasible cells)");
  EXPECT_EQ(resilient_fleet({}, 0.95, {"failed", "infeasible", "time_limit", "infeasible"}).cause,
            "no plan (2 infeasible, 1 time limit, 1 failed cells)");
  EXPECT_EQ(resilient_fleet({}, 0.95, {}).cause, "no plan");
  EXPECT_EQ(resilient_fleet({PlanResilience{0, 10, {}}}, 0.95, {}).cause, "no sample days");
}

TEST(Resilience, RowsMatchTheirTablesAndAFailedRunHasNullCounts) {
  EvaluationRows rows;
  const DayOutcome f = failed_day("audit: SoC fell below zero", 1006);
  rows.validations.push_back(validation_row(80, 1, "2015-01-02", 30, f));
  rows.validations.push_back(validation_row(80, 2, "2015-01-03", 31, day(0, 1)));
  rows.cross.push_back(cross_row(80, 1, 0, "2015-01-01", f));
  rows.samples.push_back(sample_row(80, 1, "2015-01-04", f));
  const PlanResilience p = plan(1, 30, 3, 1, 1, 1);
  rows.resilience.push_back(resilience_row(80, p));
  rows.resilient.push_back(resilient_row(80, resilient_fleet({p}, 0.95, {}), 6));
  rows.replays.push_back(replay_row(80, 1, 30, f));
  const std::vector<StudyTable> tables = evaluation_tables(rows);
  std::map<std::string, std::vector<std::string>> columns;
  for (const StudyTable& t : tables) {
    for (const Column& c : t.columns) columns[t.name].push_back(c.name);
    std::vector<Cell> cells;
    for (std::size_t i = 0; i < t.rows; ++i) {
      t.row(i, cells);
      EXPECT_EQ(cells.size(), t.columns.size()) << t.name << " row " << i;
    }
  }
  ASSERT_EQ(columns.size(), 6u);
  EXPECT_EQ(rows.replays[0].size(), columns["replays"].size());
  EXPECT_EQ(rows.validations[0].size(), columns["validations"].size());
  EXPECT_EQ(rows.cross[0].size(), columns["cross"].size());
  EXPECT_EQ(rows.samples[0].size(), columns["sample_runs"].size());
  EXPECT_EQ(rows.resilience[0].size(), columns["resilience"].size());
  EXPECT_EQ(rows.resilient[0].size(), columns["resilient_fleet"].size());
  const auto at = [&](const std::string& table, const std::vector<Cell>& row,
                      const std::string& column) {
    const auto& names = columns[table];
    const auto i =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), column) - names.begin());
    EXPECT_LT(i, names.size()) << table << "." << column;
    return i < row.size() ? row[i] : Cell{};
  };
  for (const char* c : {"spill", "energy_exhausted", "reserve_intrusions"}) {
    EXPECT_TRUE(std::holds_alternative<std::monostate>(at("validations", rows.validations[0], c)))
        << c;
    EXPECT_TRUE(std::holds_alternative<std::monostate>(at("cross", rows.cross[0], c))) << c;
    EXPECT_TRUE(std::holds_alternative<std::monostate>(at("sample_runs", rows.samples[0], c))) << c;
  }
  EXPECT_EQ(at("sample_runs", rows.samples[0], "error"), Cell{std::string(f.error)});
  EXPECT_EQ(at("validations", rows.validations[1], "energy_exhausted"), Cell{std::int64_t{1}});
  EXPECT_EQ(at("validations", rows.validations[1], "reserve_intrusions"), Cell{std::int64_t{0}});
  const auto& r = rows.resilience[0];
  EXPECT_EQ(at("resilience", r, "days"), Cell{std::int64_t{6}});
  EXPECT_EQ(at("resilience", r, "spill_days"), Cell{std::int64_t{1}});
  EXPECT_EQ(at("resilience", r, "safety_days"), Cell{std::int64_t{1}});
  EXPECT_EQ(at("resilience", r, "failed_days"), Cell{std::int64_t{1}});
  EXPECT_EQ(at("resilience", r, "clean_days"), Cell{std::int64_t{3}});
  EXPECT_EQ(at("resilience", r, "zero_spill_days"), Cell{std::int64_t{4}});
  EXPECT_EQ(at("resilience", r, "share"), Cell{0.5});
  EXPECT_EQ(at("resilient_fleet", rows.resilient[0], "fleet"), Cell{});
  EXPECT_EQ(
      at("resilient_fleet", rows.resilient[0], "cause"),
      Cell{std::string("spill on 1 of 6 days; safety events on 1 day; failed runs on 1 day")});
}

}  // namespace

namespace {

// A replay counts as flown as planned only when every planned flight was flown in its step by
// its own aircraft with no recovery, no spill and no safety event; a plan-less run never is.
TEST(Resilience, AReplayIsFlownAsPlannedOnlyWithEveryFlightOnStepAndNoRecovery) {
  const auto replay = [](double flown, double off_step, double swaps, double longer) {
    return day_outcome(summary({{"passengers.arrived", 100},
                                {"passengers.unserved", 0},
                                {"plan.flights.planned", 40},
                                {"plan.flights.flown", flown},
                                {"plan.flights.off_step", off_step},
                                {"plan.recovery.swaps", swaps},
                                {"plan.recovery.extra_charges", 0},
                                {"plan.recovery.longer_charges", longer},
                                {"plan.tasks_without_rotation", 0}}));
  };
  EXPECT_TRUE(replay(40, 0, 0, 0).flown_as_planned());
  EXPECT_FALSE(replay(39, 0, 0, 0).flown_as_planned());
  EXPECT_FALSE(replay(40, 1, 0, 0).flown_as_planned());
  EXPECT_FALSE(replay(40, 0, 1, 0).flown_as_planned());
  EXPECT_FALSE(replay(40, 0, 0, 2).flown_as_planned());
  EXPECT_FALSE(day(0).flown_as_planned());  // no plan metrics: not a replay
  const std::vector<Cell> row = replay_row(80, 1, 30, replay(40, 0, 0, 0));
  EXPECT_EQ(std::get<std::int64_t>(row[10]), 1);  // exact
}

}  // namespace
