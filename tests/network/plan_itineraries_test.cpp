// The exact decomposition of a plan's flow into aircraft itineraries
// (plugins/dispatch/optimized/plan_itineraries.hpp): every planned arc used exactly its count,
// each itinerary continuous from its starting state, the tie rules, an unbalanced plan named at
// its node; and random balanced plans flown by dispatch.optimized in the day simulation with
// the plan's own times and energy: every task on time, by the aircraft the decomposition names.

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "network/day_simulation.hpp"
#include "network_test_support.hpp"
#include "optimized.hpp"
#include "plan_itineraries.hpp"
#include "plugin_test_support.hpp"

namespace vertisim::plugins {
namespace {

// A grid of `steps` steps of 300 s, `levels` levels; every flight takes `tau` steps and
// `kappa` levels, every level 300 s of charging (one step per level).
sdk::RunPlan grid(int vertiports, int steps, int levels, int tau = 2, int kappa = 1) {
  sdk::RunPlan run;
  sdk::PlanningInputs& in = run.inputs;
  in.vertiports = vertiports;
  in.steps = steps;
  in.step_s = 300.0;
  in.soc_levels = levels;
  in.reserve_soc = 0.2;
  in.level_soc = 0.8 / levels;
  const auto cells = static_cast<std::size_t>(vertiports * vertiports * steps);
  in.flight_demand.assign(cells, 0);
  in.flight_steps.assign(cells, tau);
  in.flight_levels.assign(cells, kappa);
  in.charge_time_s.assign(static_cast<std::size_t>(levels), 300.0);
  in.chargers.assign(static_cast<std::size_t>(vertiports), -1);
  run.plan.status = sdk::PlanStatus::optimal;
  run.plan.initial_idle.assign(static_cast<std::size_t>(vertiports * (levels + 1)), 0);
  return run;
}

void idle_at(sdk::RunPlan& run, int vertiport, int level) {
  ++run.plan
        .initial_idle[static_cast<std::size_t>(vertiport * (run.inputs.soc_levels + 1) + level)];
  ++run.plan.fleet_size;
}

// Adds to `run` a balanced schedule made by walking `aircraft` aircraft at random over the day
// (idle, a flight where the level allows κ, or a session up to a random level) and counting
// their arcs; the fleet is the aircraft idle at step 0 plus the arcs crossing the day's end.
void add_random_schedule(sdk::RunPlan& run, std::mt19937_64& rng, int aircraft) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
  const sdk::PlanningInputs& in = run.inputs;
  const int V = in.vertiports, S = in.steps, K = in.soc_levels;
  std::map<std::tuple<int, int, int, int>, int> flights;  // (o, d, t, k)
  std::map<std::tuple<int, int, int, int>, int> charges;  // (i, t, x, y)
  for (int a = 0; a < aircraft; ++a) {
    int i = pick(V), k = pick(K + 1), t = 0;
    idle_at(run, i, k);
    while (t < S) {
      const int move = pick(4);
      const int j = (i + 1 + pick(V - 1)) % V;
      if (move == 0 && k >= std::max(1, in.flight_levels[in.index(i, j, t)])) {
        const sdk::ArcEnd e = sdk::arc_end(in, sdk::PlannedFlight{i, j, t, k, 1});
        ++flights[{i, j, t, k}];
        i = j, k = e.soc_level, t = e.end_step;
      } else if (move == 1 && k < K) {
        const int y = k + 1 + pick(K - k);
        const sdk::ArcEnd e = sdk::arc_end(in, sdk::PlannedCharge{i, t, k, y, 1});
        ++charges[{i, t, k, y}];
        k = y, t = e.end_step;
      } else {
        ++t;
      }
    }
  }
  for (const auto& [key, n] : flights) {
    const auto [o, d, t, k] = key;
    run.plan.flights.push_back({o, d, t, k, n});
  }
  for (const auto& [key, n] : charges) {
    const auto [i, t, x, y] = key;
    run.plan.charges.push_back({i, t, x, y, n});
  }
  for (const auto& f : run.plan.flights)
    if (sdk::arc_end(in, f).crosses_day_end) run.plan.fleet_size += f.count;
  for (const auto& c : run.plan.charges)
    if (sdk::arc_end(in, c).crosses_day_end) run.plan.fleet_size += c.count;
}

// Three vertiports, 48 steps, 8 levels, random τ, κ and charging times.
sdk::RunPlan random_plan(std::uint64_t seed, int aircraft) {
  std::mt19937_64 rng(seed);
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };
  sdk::RunPlan run = grid(3, 48, 8);
  for (int& tau : run.inputs.flight_steps) tau = 1 + pick(6);
  for (int& kappa : run.inputs.flight_levels) kappa = 1 + pick(3);
  for (double& g : run.inputs.charge_time_s) g = 100.0 + pick(600);
  add_random_schedule(run, rng, aircraft);
  return run;
}

TEST(OptimizedItineraries, UseEveryPlannedArcExactlyItsCountAndFollowOnFromEachOther) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const sdk::RunPlan run = random_plan(seed, 6);
    ASSERT_FALSE(run.plan.flights.empty());
    const PlanItineraries d = decompose_plan(run);
    ASSERT_EQ(static_cast<int>(d.start.size()), run.plan.fleet_size);
    ASSERT_EQ(d.itineraries.size(), d.start.size());
    // Each arc is in exactly one itinerary, the one it names.
    std::vector<int> seen(d.arcs.size(), 0);
    std::vector<int> flights(run.plan.flights.size(), 0), charges(run.plan.charges.size(), 0);
    for (std::size_t a = 0; a < d.itineraries.size(); ++a) {
      int vertiport = d.start[a].vertiport, level = d.start[a].soc_level;
      int free_from = d.start[a].available_step;
      for (int q : d.itineraries[a]) {
        const PlanArc& arc = d.arcs[static_cast<std::size_t>(q)];
        ++seen[static_cast<std::size_t>(q)];
        EXPECT_EQ(arc.aircraft, static_cast<int>(a));
        // It starts exactly where and at the level the aircraft is, once it is free.
        EXPECT_EQ(arc.vertiport, vertiport);
        EXPECT_EQ(arc.level, level);
        EXPECT_GE(arc.step, free_from);
        ++(arc.flight ? flights : charges)[static_cast<std::size_t>(arc.record)];
        vertiport = arc.end.vertiport, level = arc.end.soc_level, free_from = arc.end.end_step;
      }
    }
    for (std::size_t q = 0; q < seen.size(); ++q) EXPECT_EQ(seen[q], 1) << "arc " << q;
    for (std::size_t q = 0; q < flights.size(); ++q)
      EXPECT_EQ(flights[q], run.plan.flights[q].count) << "flight record " << q;
    for (std::size_t q = 0; q < charges.size(); ++q)
      EXPECT_EQ(charges[q], run.plan.charges[q].count) << "charge record " << q;
  }
}

TEST(OptimizedItineraries, TheAircraftThatArrivedFirstLeavesFirstThenTheLowestIndex) {
  sdk::RunPlan run = grid(2, 12, 4);
  idle_at(run, 0, 1);  // aircraft 0 (sdk::fleet_at_start() lists (A, 1) first): charges 1 -> 2
  idle_at(run, 0, 2);  // aircraft 1: at (A, 2) from step 0
  idle_at(run, 0, 2);  // aircraft 2: the same
  run.plan.charges = {{0, 0, 1, 2, 1}};  // one step: aircraft 0 is at (A, 2) from step 1
  run.plan.flights = {{0, 1, 5, 2, 2}, {0, 1, 6, 2, 1}};
  const PlanItineraries d = decompose_plan(run);
  std::vector<int> who;
  for (const PlanArc& a : d.arcs) who.push_back(a.aircraft);
  // The session by aircraft 0; the two flights of step 5 by 1 and 2 (there since step 0, the
  // lower index first), not by 0, which arrived at step 1; step 6 by aircraft 0.
  EXPECT_EQ(who, (std::vector<int>{0, 1, 2, 0}));
  EXPECT_EQ(d.itineraries, (std::vector<std::vector<int>>{{0, 3}, {1}, {2}}));
  // Exactly level k, not "the lowest level >= k": an aircraft at level 3 does not take a
  // level-2 flight.
  sdk::RunPlan other = grid(2, 12, 4);
  idle_at(other, 0, 3);
  other.plan.flights = {{0, 1, 1, 2, 1}};
  EXPECT_THROW(decompose_plan(other), std::runtime_error);
}

TEST(OptimizedItineraries, AnUnbalancedPlanIsNamedAtItsNode) {
  sdk::RunPlan run = grid(2, 12, 4);
  idle_at(run, 0, 4);
  run.plan.flights = {{0, 1, 1, 4, 2}};
  try {
    decompose_plan(run);
    FAIL() << "decomposed an unbalanced plan";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the plan's flow does not balance at vertiport 0, "
                                         "level 4, step 1: 2 departures and sessions, 1 aircraft"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("vertisim plan"), std::string::npos) << e.what();
  }
  // Later in the day: the flight lands at (B, 3) at step 3, the session leaves (B, 2) there.
  run.plan.flights = {{0, 1, 1, 4, 1}};
  run.plan.charges = {{1, 3, 2, 4, 1}};
  EXPECT_THROW(
      {
        try {
          decompose_plan(run);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("at vertiport 1, level 2, step 3: 1 departures and "
                                               "sessions, 0 aircraft"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      std::runtime_error);
  // A record outside the grid.
  run.plan.charges = {{1, 3, 2, 9, 1}};
  EXPECT_THROW(decompose_plan(run), std::runtime_error);
}

// The day replays the plan when the plan's τ, κ and session lengths cover the real ones (the
// test flight takes 1930 s gate to gate, τ = 4 steps of 600 s; it uses 40.6 % SoC, κ = 3 levels
// of 20 %; a level charges in 366 s at 315 kW, γ = 366 s): no recovery rule is needed, every
// flight leaves on time with its named aircraft, every session starts or is skipped (the
// aircraft holds more than the plan's level after a flight that used less than κ).
TEST(OptimizedItineraries, ARandomPlanFlownWithItsOwnTimesAndEnergyFliesEveryTaskAsPlanned) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937_64 rng(seed);
    auto run = std::make_shared<sdk::RunPlan>(grid(2, 18, 4, 4, 3));
    run->inputs.step_s = 600.0;
    run->inputs.level_soc = 0.2;
    run->inputs.charge_time_s.assign(4, 366.0);
    add_random_schedule(*run, rng, 4);
    network::DayInputs in = network::two_vertiports(0, 0);
    for (auto& v : in.network.vertiports) v.parking_pads = v.chargers = 8;
    in.fleet.aircraft.emplace();
    for (const sdk::StartingAircraft& a : sdk::fleet_at_start(*run))
      in.fleet.aircraft->push_back({a.vertiport, run->inputs.soc_of_level(a.soc_level),
                                    a.available_step * run->inputs.step_s});
    in.plan = run;
    OptimizedDispatch policy;
    test::configure(policy, test::params_map(), 1, sdk::ScenarioInfo{"t", "", 1, 0, in.horizon_s});
    network::FlatCharger charger(315e3);
    network::DaySimulation day(std::move(in), policy, charger,
                               network::PhasedFlight{}.calculator());
    const network::DayResult r = day.run();
    EXPECT_TRUE(r.audit.passed) << r.audit.failures.front();
    ASSERT_GT(network::metric(r, "plan.flights.planned"), 0.0);
    EXPECT_EQ(network::metric(r, "plan.flights.flown"), network::metric(r, "plan.flights.planned"));
    EXPECT_EQ(network::metric(r, "plan.flight_delay_s.max"), 0.0);
    EXPECT_EQ(network::metric(r, "plan.charges.pending_at_end"), 0.0);
    EXPECT_EQ(network::metric(r, "plan.charge_delay_s.max"), 0.0);
    EXPECT_EQ(network::metric(r, "plan.recovery.swaps"), 0.0);
    EXPECT_EQ(network::metric(r, "plan.recovery.extra_charges"), 0.0);
    EXPECT_EQ(network::metric(r, "plan.recovery.longer_charges"), 0.0);
    EXPECT_EQ(network::metric(r, "plan.rejected_commands"), 0.0);
    EXPECT_EQ(network::metric(r, "plan.tasks_without_rotation"), 0.0);
    for (const auto& t : policy.tasks()) {
      EXPECT_EQ(t.aircraft, t.itinerary);  // the host's order
      if (t.done) {
        EXPECT_EQ(t.flown_by, t.aircraft) << t.due_s;
      }
    }
  }
}

}  // namespace
}  // namespace vertisim::plugins
