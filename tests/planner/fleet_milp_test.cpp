// Tests of the fleet-size MILP (plugins/planner/fleet_milp): instances solved by hand, the two
// fixes of the paper's statement, infeasibility reasons, verification of every solved plan,
// solver limits, the energy-free bound and plain vs strengthened on random instances.

#include "fleet_milp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fake_clock.hpp"
#include "planner_instances.hpp"
#include "planner_test_support.hpp"

namespace vertisim::plugins::planner {
namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += "\n  " + l;
  return s;
}

// Every solved plan is checked itself, not only its status.
void expect_valid(const sdk::PlanningInputs& in, const sdk::Plan& plan) {
  const std::vector<std::string> problems = verify_plan(in, plan);
  EXPECT_TRUE(problems.empty()) << join(problems);
  for (int c : aircraft_at_cuts(in, plan)) EXPECT_EQ(c, plan.fleet_size);
}

// K = 2 levels, κ = 1, 1800 s per level: a full charge 0 -> 2 takes exactly one step.
//
// By hand: every step an aircraft either flies, charges or idles. 48 flights need 48 flying
// steps and 48 levels; a one-step session restores at most 2 levels, so at least 24 charging
// steps: 72 aircraft-steps in a 24-step day, fleet >= 3. Three aircraft suffice: each repeats
// "A->B, B->A, charge at A" (3 steps), offset by one step from the next, so every step has one
// departure each way; 24 is a multiple of 3, so the day closes. Fleet 3, 48 flights.
TEST(FleetMilp, OneFlightPerHourEachWayNeedsThreeAircraft) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  for (Formulation f : {Formulation::strengthened, Formulation::plain}) {
    const MilpReport r = solve_fleet_milp_report(in, options(f));
    const sdk::Plan& plan = r.plan;
    ASSERT_EQ(plan.status, sdk::PlanStatus::optimal) << to_string(f) << ": " << plan.message;
    EXPECT_EQ(plan.fleet_size, 3) << to_string(f);
    EXPECT_EQ(flights_of(plan), 48) << to_string(f);
    EXPECT_NEAR(plan.objective, 3 + 48e-5, 1e-9);
    EXPECT_DOUBLE_EQ(plan.best_bound, plan.objective);
    EXPECT_EQ(plan.relative_gap, 0.0);
    EXPECT_GT(plan.rows, 0);
    EXPECT_GT(plan.columns, 0);
    EXPECT_GT(plan.integer_columns, 0);
    EXPECT_LE(r.lp_bound, plan.objective + 1e-9);
    EXPECT_GE(r.lp_bound, 2.5 - 1e-6);  // the counting argument holds for the LP too
    EXPECT_TRUE(r.verification.empty()) << join(r.verification);
    expect_valid(in, plan);
    // No departure at the reserve, none landing below it.
    for (const sdk::PlannedFlight& fl : plan.flights) EXPECT_GE(fl.soc_level, 1);
  }
}

// Energy ignored, two aircraft shuttle without ever charging; nobody waits at either end, so the
// deficit count is 0 + the 2 aircraft in the air at the cut.
TEST(FleetMilp, EnergyFreeBoundIsBelowTheOptimum) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  EXPECT_EQ(energy_free_fleet_bound(in), 2);
  EXPECT_EQ(deficit_fleet_without_repositioning(in), 2);
  EXPECT_LE(energy_free_fleet_bound(in), solve_fleet_milp(in, options()).fleet_size);
}

// K = 3, κ = 2, 1200 s per level (any session of up to 3 levels takes one step).
//
// With fix #1 a flight needs level >= 2 and lands at level <= 1, so every flight is followed by
// a charging step before the aircraft can fly again: 2 steps per flight, 96 aircraft-steps,
// fleet 4 (four aircraft on "A->B, charge at B, B->A, charge at A", offset by one step).
// Without the fix (the paper's eq. 3-5 only forbid level 0) an aircraft at level 1 may fly and
// "land at level -1", clamped to 0: "fly 3->1, fly 1->0, charge 0->3" gives 3 steps per 2
// flights, 72 aircraft-steps, fleet 3, a plan that flies below the reserve.
TEST(FleetMilp, ForbiddingLowSocDeparturesChangesTheFleet) {
  const sdk::PlanningInputs in = shuttle(3, 2, {1200.0, 1200.0, 1200.0});
  const sdk::Plan fixed = solve_fleet_milp(in, options());
  ASSERT_EQ(fixed.status, sdk::PlanStatus::optimal) << fixed.message;
  EXPECT_EQ(fixed.fleet_size, 4);
  expect_valid(in, fixed);

  MilpOptions paper = options();
  paper.forbid_below_reserve = false;
  const MilpReport loose = solve_fleet_milp_report(in, paper);
  ASSERT_EQ(loose.plan.status, sdk::PlanStatus::optimal) << loose.plan.message;
  EXPECT_EQ(loose.plan.fleet_size, 3);
  const std::vector<std::string> problems = verify_plan(in, loose.plan);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(join(problems).find("below the reserve"), std::string::npos) << join(problems);
  bool low = false;
  for (const sdk::PlannedFlight& f : loose.plan.flights) low = low || f.soc_level < 2;
  EXPECT_TRUE(low);
}

// The instance of the first test. The paper's count, eq. 2, is "idle in step 0 + sessions
// starting in step 0". An optimiser of that count keeps aircraft in the air during step 0 (it
// even adds aircraft that fly then), so the count can fall to 0 while at least 3 aircraft exist;
// counting every aircraft at the cut (fix #2) gives 3.
TEST(FleetMilp, CountingAircraftAcrossTheBoundaryChangesTheFleet) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  MilpOptions paper = options();
  paper.count_boundary_aircraft = false;
  const sdk::Plan naive = solve_fleet_milp(in, paper);
  ASSERT_EQ(naive.status, sdk::PlanStatus::optimal) << naive.message;
  EXPECT_LT(naive.fleet_size, 3);  // what the naive count reports
  const std::vector<int> cuts = aircraft_at_cuts(in, naive);
  ASSERT_FALSE(cuts.empty());
  EXPECT_GE(cuts.front(), 3);  // what actually exists
  EXPECT_TRUE(std::all_of(cuts.begin(), cuts.end(), [&](int c) { return c == cuts.front(); }));
  const std::vector<std::string> problems = verify_plan(in, naive);
  EXPECT_NE(join(problems).find("fleet_size is"), std::string::npos) << join(problems);

  const sdk::Plan counted = solve_fleet_milp(in, options());
  EXPECT_EQ(counted.fleet_size, 3);
  EXPECT_GT(cuts.front(), naive.fleet_size);
}

// K = 4, κ = 1, γ = 1200, 2400, 3600, 7200 s (the taper: higher levels charge slower).
// Sessions: 0->2 takes 3600 s = 1 step (2 levels per step); 0->3 takes 2 steps (1.5 per step);
// 0->4 takes 4 steps (1 per step); everything else is slower per level.
//
// By hand: with 3 aircraft there are 72 aircraft-steps, 48 of them flying, so 24 charging steps
// must restore 48 levels: every session must be a one-step 0->2 top-up. Charging to full
// (0->4) would cost 2 steps per flight, 96 aircraft-steps, a fleet of 4.
TEST(FleetMilp, NonlinearChargingTopsUpInShortSessions) {
  const sdk::PlanningInputs in = shuttle(4, 1, {1200.0, 2400.0, 3600.0, 7200.0});
  EXPECT_EQ(in.charge_steps(0, 2), 1);
  EXPECT_EQ(in.charge_steps(0, 3), 2);
  EXPECT_EQ(in.charge_steps(0, 4), 4);
  const sdk::Plan plan = solve_fleet_milp(in, options());
  ASSERT_EQ(plan.status, sdk::PlanStatus::optimal) << plan.message;
  EXPECT_EQ(plan.fleet_size, 3);
  ASSERT_FALSE(plan.charges.empty());
  int sessions = 0;
  for (const sdk::PlannedCharge& c : plan.charges) {
    EXPECT_EQ(c.from_level, 0);
    EXPECT_EQ(c.to_level, 2);  // a top-up to half of the usable range, never to full
    sessions += c.count;
  }
  EXPECT_EQ(sessions, 24);
  expect_valid(in, plan);
}

TEST(FleetMilp, DemandNoLevelCanServeIsInfeasibleWithItsCause) {
  sdk::PlanningInputs in = shuttle(4, 1, {900.0, 900.0, 900.0, 900.0});
  in.flight_levels[in.index(0, 1, 5)] = 5;  // κ = 5 > K = 4 for the flight 0 -> 1 in step 5
  const sdk::Plan plan = solve_fleet_milp(in, options());
  EXPECT_EQ(plan.status, sdk::PlanStatus::infeasible);
  EXPECT_NE(plan.message.find("0->1"), std::string::npos) << plan.message;
  EXPECT_NE(plan.message.find("step 5"), std::string::npos) << plan.message;
  EXPECT_NE(plan.message.find("kappa = 5"), std::string::npos) << plan.message;
  EXPECT_NE(plan.message.find("below the"), std::string::npos) << plan.message;
  EXPECT_TRUE(plan.flights.empty());
  // The same reason without solving.
  const std::vector<std::string> why = structural_infeasibilities(in);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_NE(why.front().find("step 5"), std::string::npos);
}

TEST(FleetMilp, NoChargerAnywhereIsInfeasible) {
  sdk::PlanningInputs in = shuttle(4, 1, {900.0, 900.0, 900.0, 900.0});
  in.chargers = {0, 0};
  const sdk::Plan plan = solve_fleet_milp(in, options());
  EXPECT_EQ(plan.status, sdk::PlanStatus::infeasible);
  EXPECT_NE(plan.message.find("no vertiport has a charger"), std::string::npos) << plan.message;
}

// κ = K = 2: every flight needs a full 0 -> 2 session (one step). 96 flights a day need 96
// sessions; one charger per vertiport gives 2 x 24 = 48 session-steps: infeasible because of the
// chargers (without the limits it is feasible).
TEST(FleetMilp, ChargerLimitsMakeItInfeasibleAndSaySo) {
  sdk::PlanningInputs in = shuttle(2, 2, {1800.0, 1800.0}, 2);
  in.chargers = {1, 1};
  for (Formulation f : {Formulation::strengthened, Formulation::plain}) {
    const sdk::Plan plan = solve_fleet_milp(in, options(f));
    EXPECT_EQ(plan.status, sdk::PlanStatus::infeasible) << to_string(f) << ": " << plan.message;
    EXPECT_NE(plan.message.find("charger"), std::string::npos) << plan.message;
  }
  in.chargers = {-1, -1};
  const sdk::Plan unlimited = solve_fleet_milp(in, options());
  ASSERT_EQ(unlimited.status, sdk::PlanStatus::optimal) << unlimited.message;
  expect_valid(in, unlimited);
}

// With enough chargers the limit is respected by the plan, and a tighter one costs aircraft.
TEST(FleetMilp, ChargerLimitsAreRespected) {
  sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  const int free_fleet = solve_fleet_milp(in, options()).fleet_size;
  in.chargers = {1, 1};
  const sdk::Plan plan = solve_fleet_milp(in, options());
  ASSERT_EQ(plan.status, sdk::PlanStatus::optimal) << plan.message;
  EXPECT_GE(plan.fleet_size, free_fleet);
  expect_valid(in, plan);  // includes "sessions in progress <= chargers" at every step
}

// Two vertiports, 24 one-hour steps, τ = 1, K = 2, κ = 1, a level per half hour. Demand: one
// flight A -> B in each of steps 0, 1, 2 and one B -> A in each of steps 12, 13, 14.
//
// By hand: three aircraft fly out in the morning and back in the evening (6 flights) and spend
// the night at A, three on the ground there. With 2 parking pads at A one of them must spend the
// night at B: a repositioning flight A -> B after its evening landing and one B -> A before its
// morning departure (2 more flights, never fewer: with two vertiports flights come in pairs). A
// fourth aircraft would not help (the three morning departures need three aircraft at A).
sdk::PlanningInputs morning_and_evening_banks() {
  sdk::PlanningInputs in = test::blank_instance(2, 24, 2, 1, 1, 3600.0);
  for (int t : {0, 1, 2}) in.flight_demand[in.index(0, 1, t)] = 1;
  for (int t : {12, 13, 14}) in.flight_demand[in.index(1, 0, t)] = 1;
  in.charge_time_s = {1800.0, 1800.0};
  return in;
}

TEST(FleetMilp, ParkingLimitsAreRespectedAndCostRepositioningFlights) {
  sdk::PlanningInputs in = morning_and_evening_banks();
  for (Formulation f : {Formulation::strengthened, Formulation::plain}) {
    in.parking_pads.clear();
    const sdk::Plan free = solve_fleet_milp(in, options(f));
    ASSERT_EQ(free.status, sdk::PlanStatus::optimal) << to_string(f) << ": " << free.message;
    EXPECT_EQ(free.fleet_size, 3) << to_string(f);
    EXPECT_EQ(flights_of(free), 6) << to_string(f);
    expect_valid(in, free);

    in.parking_pads = {2, -1};
    EXPECT_FALSE(verify_plan(in, free).empty()) << "3 aircraft parked at A for the night";
    const sdk::Plan capped = solve_fleet_milp(in, options(f));
    ASSERT_EQ(capped.status, sdk::PlanStatus::optimal) << to_string(f) << ": " << capped.message;
    EXPECT_EQ(capped.fleet_size, 3) << to_string(f);
    EXPECT_EQ(flights_of(capped), 8) << to_string(f);
    expect_valid(in, capped);  // includes "on the ground <= parking pads" at every step
  }
}

// One pad at A: an aircraft boarding there in step 0 and the one landing for the departure in
// step 1 would need two. No schedule exists; without the limit one does.
TEST(FleetMilp, ParkingLimitsMakeItInfeasible) {
  sdk::PlanningInputs in = morning_and_evening_banks();
  in.parking_pads = {1, -1};
  for (Formulation f : {Formulation::strengthened, Formulation::plain}) {
    const sdk::Plan plan = solve_fleet_milp(in, options(f));
    EXPECT_EQ(plan.status, sdk::PlanStatus::infeasible) << to_string(f) << ": " << plan.message;
  }
  in.parking_pads = {0, -1};
  const sdk::Plan none = solve_fleet_milp(in, options());
  EXPECT_EQ(none.status, sdk::PlanStatus::infeasible) << none.message;
  EXPECT_NE(none.message.find("no parking pad"), std::string::npos) << none.message;
}

// The model goes to an MPS file (integer columns as UI bounds) before the solve; a folder that does
// not exist is an error, not a silent skip.
TEST(FleetMilp, ModelFileIsWrittenAsMps) {
  namespace fs = std::filesystem;
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  MilpOptions opt = options();
  opt.model_file = (fs::temp_directory_path() / "vertisim-fleet-milp-model.mps").string();
  fs::remove(opt.model_file);
  const MilpReport r = solve_fleet_milp_report(in, opt);
  ASSERT_EQ(r.plan.status, sdk::PlanStatus::optimal) << r.plan.message;
  std::ifstream file(opt.model_file);
  ASSERT_TRUE(file.good());
  std::stringstream text;
  text << file.rdbuf();
  for (const char* section : {"ROWS", "COLUMNS", "RHS", "BOUNDS", " UI BOUND ", "ENDATA"})
    EXPECT_NE(text.str().find(section), std::string::npos) << section;
  EXPECT_FALSE(fs::exists(opt.model_file + ".part"));
  fs::remove(opt.model_file);

  opt.model_file = "/nonexistent-folder/model.mps";
  const sdk::Plan bad = solve_fleet_milp(in, opt);
  EXPECT_EQ(bad.status, sdk::PlanStatus::error);
  EXPECT_NE(bad.message.find("/nonexistent-folder/model.mps"), std::string::npos) << bad.message;

  // A folder: the rename fails, and the cleanup after it must not turn that into success.
  const fs::path folder = fs::temp_directory_path() / "vertisim-fleet-milp-model-folder";
  fs::create_directories(folder);
  opt.model_file = folder.string();
  const sdk::Plan into_folder = solve_fleet_milp(in, opt);
  EXPECT_EQ(into_folder.status, sdk::PlanStatus::error);
  EXPECT_NE(into_folder.message.find("could not write the model"), std::string::npos)
      << into_folder.message;
  EXPECT_TRUE(fs::is_empty(folder));
  EXPECT_FALSE(fs::exists(folder.string() + ".part"));
  fs::remove_all(folder);
}

// The coarse pass (K/2 levels, lifted to K) only supplies a first schedule: with and without it
// the solver proves the same optimum, and the lifted schedule is a valid K-level plan.
TEST(FleetMilp, CoarsePassGivesTheSameOptimum) {
  int lifted = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const sdk::PlanningInputs in = test::random_instance(seed, 2, 12, 24, seed % 3 == 0);
    MilpOptions with = options();
    MilpOptions without = options();
    without.coarse_first = false;
    const MilpReport a = solve_fleet_milp_report(in, with);
    const MilpReport b = solve_fleet_milp_report(in, without);
    ASSERT_EQ(a.plan.status, b.plan.status) << "seed " << seed << ": " << a.plan.message;
    EXPECT_EQ(b.coarse_fleet, -1);
    if (a.plan.status != sdk::PlanStatus::optimal) continue;
    EXPECT_EQ(a.plan.fleet_size, b.plan.fleet_size) << "seed " << seed;
    EXPECT_EQ(flights_of(a.plan), flights_of(b.plan)) << "seed " << seed;
    expect_valid(in, a.plan);
    if (a.coarse_fleet < 0) continue;
    ++lifted;  // a coarse schedule is never better than the fine optimum
    EXPECT_GE(a.coarse_fleet, a.plan.fleet_size) << "seed " << seed;
  }
  EXPECT_GE(lifted, 4);
}

TEST(FleetMilp, PeriodicDayClosesAndFlowsAreConserved) {
  const sdk::PlanningInputs in = test::random_instance(11, 3, 16, 5, true);
  const sdk::Plan plan = solve_fleet_milp(in, options());
  ASSERT_EQ(plan.status, sdk::PlanStatus::optimal) << plan.message;
  expect_valid(in, plan);
  // Replaying the day from initial_idle returns to initial_idle (verify_plan checks each
  // (i, k, t) on the way); the same number of aircraft is present at every one of the S cuts.
  const std::vector<int> cuts = aircraft_at_cuts(in, plan);
  ASSERT_EQ(cuts.size(), static_cast<std::size_t>(in.steps));
  for (int c : cuts) EXPECT_EQ(c, plan.fleet_size);
  int idle = 0;
  for (int v : plan.initial_idle) idle += v;
  EXPECT_LE(idle, plan.fleet_size);
}

TEST(FleetMilp, VerifyPlanCatchesBrokenPlans) {
  const sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  const sdk::Plan good = solve_fleet_milp(in, options());
  ASSERT_EQ(good.status, sdk::PlanStatus::optimal);
  ASSERT_TRUE(verify_plan(in, good).empty());

  sdk::Plan missing = good;
  missing.flights.erase(missing.flights.begin());
  const std::string m = join(verify_plan(in, missing));
  EXPECT_NE(m.find("demanded"), std::string::npos) << m;

  sdk::Plan reserve = good;
  reserve.flights.front().soc_level = 0;
  EXPECT_NE(join(verify_plan(in, reserve)).find("level 0"), std::string::npos);

  sdk::Plan more = good;
  more.fleet_size += 1;
  EXPECT_NE(join(verify_plan(in, more)).find("fleet_size is"), std::string::npos);

  // A departure at a level no aircraft has there: conservation fails at that (i, k, t), and the
  // aircraft that should have left stays, so the day no longer closes either.
  sdk::Plan wrong_level = good;
  auto it = std::find_if(wrong_level.flights.begin(), wrong_level.flights.end(),
                         [&](const sdk::PlannedFlight& f) { return f.soc_level < in.soc_levels; });
  ASSERT_NE(it, wrong_level.flights.end());
  ++it->soc_level;
  const std::string s = join(verify_plan(in, wrong_level));
  EXPECT_NE(s.find("only"), std::string::npos) << s;
  EXPECT_NE(s.find("does not close"), std::string::npos) << s;

  sdk::Plan extra = good;
  extra.charges.push_back({0, 3, 0, 2, 1});  // a session from nowhere: flows no longer balance
  EXPECT_FALSE(verify_plan(in, extra).empty());
}

TEST(FleetMilp, PlainAndStrengthenedAgreeOnRandomInstances) {
  int optimal = 0, optimal_with_binding_parking = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const int vertiports = 2 + static_cast<int>(seed % 2);
    sdk::PlanningInputs in = test::random_instance(seed, vertiports, 12, 4, seed % 3 == 0);
    if (seed % 4 == 1) {
      // A parking limit one below what the unlimited optimum parks at its fullest vertiport.
      const sdk::Plan free = solve_fleet_milp(in, options());
      for (int cap = free.fleet_size; cap >= 1; --cap) {
        in.parking_pads.assign(static_cast<std::size_t>(vertiports), cap);
        if (!verify_plan(in, free).empty()) break;
      }
      EXPECT_FALSE(verify_plan(in, free).empty()) << "seed " << seed << ": the limit binds";
    }
    const sdk::Plan strong = solve_fleet_milp(in, options(Formulation::strengthened));
    const sdk::Plan plain = solve_fleet_milp(in, options(Formulation::plain));
    ASSERT_EQ(strong.status, plain.status)
        << "seed " << seed << ": " << strong.message << " | " << plain.message;
    if (strong.status != sdk::PlanStatus::optimal) continue;
    ++optimal;
    optimal_with_binding_parking += !in.parking_pads.empty();
    EXPECT_EQ(strong.fleet_size, plain.fleet_size) << "seed " << seed;
    EXPECT_EQ(flights_of(strong), flights_of(plain)) << "seed " << seed;
    EXPECT_NEAR(strong.objective, plain.objective, 1e-9) << "seed " << seed;
    EXPECT_LT(strong.columns, plain.columns);  // dominated sessions removed
    expect_valid(in, strong);
    expect_valid(in, plain);
    EXPECT_LE(energy_free_fleet_bound(in), strong.fleet_size) << "seed " << seed;
  }
  EXPECT_GE(optimal, 10);
  EXPECT_GE(optimal_with_binding_parking, 1);
}

// The same rule on five-vertiport instances where both limits bind: at the vertiport whose
// chargers the unlimited optimum uses most, one charger fewer than that peak; at the one where it
// parks most aircraft, one pad fewer than that peak. Plain and strengthened must agree on status,
// fleet, flights and objective.
TEST(FleetMilp, PlainAndStrengthenedAgreeOnFiveVertiportInstancesWithBindingLimits) {
  int optimal = 0;
  for (std::uint64_t seed = 101; seed <= 106; ++seed) {
    sdk::PlanningInputs in = test::random_instance(seed, 5, 8, 3, false);
    const sdk::Plan free = solve_fleet_milp(in, options());
    ASSERT_EQ(free.status, sdk::PlanStatus::optimal) << "seed " << seed << ": " << free.message;
    const sdk::PlanOccupancy use = sdk::plan_occupancy(in, free);
    auto busiest = [&](const std::vector<int>& counts) {
      std::pair<int, int> best{0, 0};  // (peak, vertiport)
      for (int i = 0; i < 5; ++i)
        for (int t = 0; t < in.steps; ++t)
          best = std::max(best, {counts[static_cast<std::size_t>(i * in.steps + t)], i});
      return best;
    };
    const auto [charging, at_charger] = busiest(use.charging);
    const auto [parked, at_pads] = busiest(use.ground);
    in.chargers.assign(5, -1);
    in.parking_pads.assign(5, -1);
    in.chargers[static_cast<std::size_t>(at_charger)] = charging - 1;
    in.parking_pads[static_cast<std::size_t>(at_pads)] = parked - 1;
    EXPECT_FALSE(verify_plan(in, free).empty()) << "seed " << seed << ": the limits bind";
    const sdk::Plan strong = solve_fleet_milp(in, options(Formulation::strengthened));
    const sdk::Plan plain = solve_fleet_milp(in, options(Formulation::plain));
    ASSERT_EQ(strong.status, plain.status)
        << "seed " << seed << ": " << strong.message << " | " << plain.message;
    if (strong.status != sdk::PlanStatus::optimal) continue;
    ++optimal;
    EXPECT_EQ(strong.fleet_size, plain.fleet_size) << "seed " << seed;
    EXPECT_EQ(flights_of(strong), flights_of(plain)) << "seed " << seed;
    EXPECT_NEAR(strong.objective, plain.objective, 1e-9) << "seed " << seed;
    EXPECT_GE(flights_of(strong) + 100000 * strong.fleet_size,
              flights_of(free) + 100000 * free.fleet_size)
        << "seed " << seed << ": a limit cannot make the plan cheaper";
    expect_valid(in, strong);
    expect_valid(in, plain);
  }
  EXPECT_GE(optimal, 3);
}

// The synthetic paper instance (288 steps, 2 vertiports) at K = 4: the fractional dive at the
// fleet LP bound finds a schedule with the LP's least number of flights, which is optimal
// without branching. Both bounds are checked against the returned plan.
TEST(FleetMilp, PaperInstanceAtFourLevelsIsProvenOptimalAtTheLpBounds) {
  test::PaperInstanceOptions o;
  o.levels = 4;
  const sdk::PlanningInputs in = test::paper_instance(o);
  const MilpReport r = solve_fleet_milp_report(in, options());
  ASSERT_EQ(r.plan.status, sdk::PlanStatus::optimal) << r.plan.message;
  expect_valid(in, r.plan);
  EXPECT_TRUE(r.verification.empty());
  EXPECT_EQ(r.plan.fleet_size, r.fleet_lower_bound);
  EXPECT_GE(static_cast<double>(r.plan.fleet_size), r.fleet_lp_bound);
  EXPECT_GE(flights_of(r.plan), r.flights_lower_bound);
  EXPECT_LE(r.energy_free_bound, r.plan.fleet_size);
}

// The fractional dive's end game is bounded by a node count, not by seconds (docs/optimizer.md
// §4): as long as the time limit is not reached, the solve takes the same path and returns the
// same plan on any clock. Solved on the steady clock and on one that advances 10 ms at every
// reading (the end game's old 20 s limit then came after 2 000 readings): the same plan, flight
// by flight. With no nodes allowed, the end game stops at its root.
TEST(FleetMilp, TheDivesEndGameIsBoundedInNodesSoThePlanDoesNotDependOnTheClock) {
  test::PaperInstanceOptions o;
  o.levels = 8;
  const sdk::PlanningInputs in = test::paper_instance(o);
  const MilpReport steady = solve_fleet_milp_report(in, options());
  ASSERT_EQ(steady.plan.status, sdk::PlanStatus::optimal) << steady.plan.message;
  ASSERT_GE(steady.end_game_runs, 1) << "the instance must reach the end game";
  EXPECT_LE(steady.end_game_nodes, steady.end_game_runs * kEndGameNodes);

  test::FakeClock clock;
  clock.tick(1e-2);
  MilpOptions slow = options();
  slow.clock = clock.function();
  const MilpReport ticked = solve_fleet_milp_report(in, slow);
  ASSERT_EQ(ticked.plan.status, sdk::PlanStatus::optimal) << ticked.plan.message;
  EXPECT_GT(clock.now(), 20.0);
  EXPECT_EQ(ticked.end_game_runs, steady.end_game_runs);
  EXPECT_EQ(ticked.end_game_nodes, steady.end_game_nodes);
  EXPECT_EQ(ticked.plan.fleet_size, steady.plan.fleet_size);
  ASSERT_EQ(ticked.plan.flights.size(), steady.plan.flights.size());
  for (std::size_t k = 0; k < steady.plan.flights.size(); ++k) {
    const sdk::PlannedFlight &a = steady.plan.flights[k], &b = ticked.plan.flights[k];
    EXPECT_TRUE(a.origin == b.origin && a.destination == b.destination &&
                a.departure_step == b.departure_step && a.soc_level == b.soc_level &&
                a.count == b.count)
        << "flight " << k;
  }

  MilpOptions root_only = options();
  root_only.end_game_nodes = 0;
  const MilpReport r = solve_fleet_milp_report(in, root_only);
  EXPECT_GE(r.end_game_runs, 1);
  EXPECT_EQ(r.end_game_nodes, 0);
  if (r.plan.status == sdk::PlanStatus::optimal || r.plan.status == sdk::PlanStatus::feasible)
    expect_valid(in, r.plan);
  MilpOptions negative = options();
  negative.end_game_nodes = -1;
  const sdk::Plan refused = solve_fleet_milp(in, negative);
  EXPECT_EQ(refused.status, sdk::PlanStatus::error);
  EXPECT_NE(refused.message.find("end_game_nodes >= 0"), std::string::npos) << refused.message;
}

// With two vertiports the solver rounds its flights bound up to an even number: over a periodic
// day each vertiport sees as many departures as arrivals. On the synthetic paper instance at
// K = 4 and 200 passengers per vertiport the flights LP at the fleet bound is 202.67, so the
// bound goes from 203 to 204. The plain formulation, which does not use the rounding, must find
// no schedule with fewer flights (branch and cut proves 204 there).
TEST(FleetMilp, TwoVertiportsFlyAsManyFlightsEachWay) {
  test::PaperInstanceOptions o;
  o.levels = 4;
  o.add = 200.0;
  const sdk::PlanningInputs in = test::paper_instance(o);
  const MilpReport r = solve_fleet_milp_report(in, options());
  ASSERT_EQ(r.plan.status, sdk::PlanStatus::optimal) << r.plan.message;
  expect_valid(in, r.plan);
  const auto ceiling = static_cast<long long>(std::ceil(r.flights_lp - 1e-6));
  ASSERT_EQ(ceiling % 2, 1) << "flights LP " << r.flights_lp << ": the rounding would not matter";
  EXPECT_EQ(r.flights_lower_bound, ceiling + 1);
  EXPECT_EQ(flights_of(r.plan), r.flights_lower_bound);
  long long each_way[2] = {0, 0};
  for (const sdk::PlannedFlight& f : r.plan.flights) each_way[f.origin] += f.count;
  EXPECT_EQ(each_way[0], each_way[1]);

  const sdk::Plan plain = solve_fleet_milp(in, options(Formulation::plain));
  ASSERT_EQ(plain.status, sdk::PlanStatus::optimal) << plain.message;
  EXPECT_EQ(plain.fleet_size, r.plan.fleet_size);
  EXPECT_EQ(flights_of(plain), flights_of(r.plan));
}

// Energy-free, repositioning allowed. A peak of 2 departures at A in step 2 (back in step 4)
// and one at B in step 8 (back in step 10): without repositioning A and B each need 2 aircraft
// of their own (deficit count 4); two aircraft serve both peaks by repositioning in between.
TEST(FleetMilp, DeficitCountWithoutRepositioningIsNotALowerBound) {
  sdk::PlanningInputs in = test::blank_instance(2, 12, 1, 1, 0, 3600.0);
  in.flight_demand[in.index(0, 1, 2)] = 2;
  in.flight_demand[in.index(1, 0, 3)] = 2;
  in.flight_demand[in.index(1, 0, 8)] = 2;
  in.flight_demand[in.index(0, 1, 9)] = 2;
  EXPECT_EQ(deficit_fleet_without_repositioning(in), 4);
  EXPECT_EQ(energy_free_fleet_bound(in), 2);
  const sdk::Plan plan = solve_fleet_milp(in, options());
  ASSERT_EQ(plan.status, sdk::PlanStatus::optimal) << plan.message;
  EXPECT_EQ(plan.fleet_size, 2);
  EXPECT_EQ(flights_of(plan), 12);  // 8 demanded + 4 repositioning
  expect_valid(in, plan);
}

// The time limit on an instance whose root LP takes tens of thousands of simplex iterations. The
// limit is measured on a clock that advances 0.1 s at every reading (the solver reads it at every
// iteration), so it passes about 2 000 iterations in, whatever the machine's load: the LP is
// stopped there and the solve returns with the reason. CLP's own limit counts real seconds (as
// many as the fake clock has left): 200 s, far beyond the 0.25 s the readings take at load 9.
TEST(FleetMilp, TimeLimitOnAHardInstanceIsRespected) {
  test::PaperInstanceOptions o;
  o.levels = 16;
  const sdk::PlanningInputs in = test::paper_instance(o);
  test::FakeClock clock;
  clock.tick(0.1);
  MilpOptions opt = options();
  opt.time_limit_s = 200.0;
  opt.clock = clock.function();
  const MilpReport r = solve_fleet_milp_report(in, opt);
  const sdk::Plan& plan = r.plan;
  EXPECT_EQ(plan.status, sdk::PlanStatus::time_limit_no_solution) << plan.message;
  EXPECT_NE(plan.message.find("time limit (200 s) reached while solving the root LP"),
            std::string::npos)
      << plan.message;
  EXPECT_GE(r.lp_stopped, 1);
  EXPECT_GE(r.lp_deadline_stops, 1);
  EXPECT_EQ(r.cbc_runs, 0);
  EXPECT_LT(clock.now(), opt.time_limit_s + 10.0);  // the fake clock: readings, not seconds
}

TEST(FleetMilp, ChargeStepsRoundUpOnce) {
  sdk::PlanningInputs in = test::blank_instance(2, 4, 3, 1, 1, 300.0);
  in.charge_time_s = {200.0, 400.0, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(in.charge_steps(0, 1), 1);   // 200 s: at least one step
  EXPECT_EQ(in.charge_steps(0, 2), 2);   // 600 s on 300 s steps: exactly 2, not 3
  EXPECT_EQ(in.charge_steps(1, 2), 2);   // 400 s
  EXPECT_EQ(in.charge_steps(2, 3), -1);  // unreachable
  EXPECT_EQ(in.charge_steps(2, 2), -1);
}

TEST(FleetMilp, MalformedInputsAreReportedNotSolved) {
  sdk::PlanningInputs in = shuttle(2, 1, {1800.0, 1800.0});
  in.flight_steps.pop_back();
  const sdk::Plan plan = solve_fleet_milp(in, options());
  EXPECT_EQ(plan.status, sdk::PlanStatus::error);
  EXPECT_NE(plan.message.find("flight_steps"), std::string::npos) << plan.message;
  sdk::PlanningInputs neg = shuttle(2, 1, {1800.0, -1.0});
  EXPECT_EQ(solve_fleet_milp(neg, options()).status, sdk::PlanStatus::error);
}

TEST(FleetMilp, ThreadsAndSeedDoNotChangeTheOptimum) {
  const sdk::PlanningInputs in = test::random_instance(4, 2, 12, 4);
  MilpOptions opt = options();
  const sdk::Plan one = solve_fleet_milp(in, opt);
  opt.threads = 2;
  opt.seed = 12345;
  const sdk::Plan two = solve_fleet_milp(in, opt);
  ASSERT_EQ(one.status, sdk::PlanStatus::optimal) << one.message;
  ASSERT_EQ(two.status, sdk::PlanStatus::optimal) << two.message;
  EXPECT_NEAR(one.objective, two.objective, 1e-9);
  expect_valid(in, two);
}

TEST(FleetMilp, SolverMessagesGoToTheLog) {
  struct Sink {
    std::vector<std::string> lines;
  } sink;
  const sdk::Log log([](void* ctx, sdk::LogLevel,
                        std::string_view m) { static_cast<Sink*>(ctx)->lines.emplace_back(m); },
                     &sink, sdk::LogLevel::trace);
  MilpOptions opt = options();
  opt.log_level = 1;
  const sdk::Plan plan = solve_fleet_milp(shuttle(2, 1, {1800.0, 1800.0}), opt, log);
  ASSERT_EQ(plan.status, sdk::PlanStatus::optimal);
  const auto cbc = std::count_if(sink.lines.begin(), sink.lines.end(),
                                 [](const std::string& l) { return l.rfind("cbc: ", 0) == 0; });
  const auto ours = std::count_if(sink.lines.begin(), sink.lines.end(), [](const std::string& l) {
    return l.rfind("planner: ", 0) == 0;
  });
  EXPECT_GT(cbc, 0);
  EXPECT_GT(ours, 0);
}

}  // namespace
}  // namespace vertisim::plugins::planner
