// Flight-demand aggregation (4 passengers or 5 minutes) and the airspace reservation rule.

#include "network/flight_demand.hpp"

#include <gtest/gtest.h>

#include "network/airspace.hpp"
#include "network_test_support.hpp"
#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::network {
namespace {

std::vector<sdk::PassengerRequest> at(std::initializer_list<double> times, int o = 0, int d = 1) {
  std::vector<sdk::PassengerRequest> r;
  for (double t : times) r.push_back({t, o, d});
  return r;
}

TEST(FlightDemand, SeatsFillAFlightAtTheLastArrival) {
  const auto f = form_flights(at({0, 10, 20, 30, 40}), 2, 4, 300);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_DOUBLE_EQ(f[0].formed_s, 30.0);
  EXPECT_EQ(f[0].passengers, 4);
  EXPECT_EQ(f[0].members, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(f[1].formed_s, 340.0);  // alone: leaves at its maximum wait
  EXPECT_EQ(f[1].passengers, 1);
  EXPECT_DOUBLE_EQ(f[1].first_arrival_s, 40.0);
}

TEST(FlightDemand, MaximumWaitFormsAFlightAtTheDeadlineAndArrivalsAtItJoin) {
  const auto f = form_flights(at({100, 200, 400, 401}), 2, 4, 300);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_DOUBLE_EQ(f[0].formed_s, 400.0);
  EXPECT_EQ(f[0].passengers, 3);  // 100, 200 and the one arriving exactly at the deadline
  EXPECT_DOUBLE_EQ(f[1].formed_s, 701.0);
  EXPECT_EQ(f[1].passengers, 1);
}

TEST(FlightDemand, PairsFormSeparatelyAndZeroWaitFliesEachArrival) {
  auto r = at({0, 5}, 0, 1);
  const auto back = at({1, 2}, 1, 0);
  r.insert(r.end(), back.begin(), back.end());
  const auto f = form_flights(r, 2, 4, 60);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].origin, 0);  // formed at 60 (0 -> 1) and 61 (1 -> 0)
  EXPECT_DOUBLE_EQ(f[0].formed_s, 60.0);
  EXPECT_EQ(f[1].origin, 1);
  EXPECT_DOUBLE_EQ(f[1].formed_s, 61.0);
  const auto each = form_flights(at({0, 0, 3}), 2, 4, 0);
  ASSERT_EQ(each.size(), 2u);  // the two simultaneous arrivals share one
  EXPECT_EQ(each[0].passengers, 2);
  EXPECT_EQ(each[1].passengers, 1);
}

TEST(FlightDemand, SkipsBadRequestsAndRejectsBadArguments) {
  int skipped = -1;
  const std::vector<sdk::PassengerRequest> r = {{0, 0, 0}, {0, 0, 7}, {1, 0, 1}};
  EXPECT_EQ(form_flights(r, 2, 4, 300, &skipped).size(), 1u);
  EXPECT_EQ(skipped, 2);
  EXPECT_THROW(form_flights(r, 2, 0, 300), std::invalid_argument);
  EXPECT_THROW(form_flights(r, 2, 4, -1), std::invalid_argument);
  EXPECT_THROW(aggregate_flight_demand(r, 2, 0, 300, 4, 300), std::invalid_argument);
  EXPECT_THROW(aggregate_flight_demand(r, 2, 288, 0, 4, 300), std::invalid_argument);
}

TEST(FlightDemand, AggregatesFlightsPerPairAndStep) {
  // Steps of 300 s over one hour (12 steps); a flight counts in the first step that starts at
  // or after it forms.
  auto r = at({0, 10, 20, 30,                // full at 30 -> boards at 300: step 1
               600,                          // alone: 900 -> exactly step 3
               3500});                       // alone: 3800, after the day -> next day's step 1
  const auto back = at({1000, 1100}, 1, 0);  // 1300 -> step 5
  r.insert(r.end(), back.begin(), back.end());
  r.push_back({-5, 0, 1});    // before the day: ignored
  r.push_back({3600, 0, 1});  // after the day: ignored
  std::vector<FormedFlight> flights;
  const auto f = aggregate_flight_demand(r, 2, 12, 300, 4, 300, flights);
  ASSERT_EQ(f.size(), 2u * 2u * 12u);
  sdk::PlanningInputs idx;
  idx.vertiports = 2;
  idx.steps = 12;
  EXPECT_EQ(f[idx.index(0, 1, 0)], 0);
  EXPECT_EQ(f[idx.index(0, 1, 1)], 2);
  EXPECT_EQ(f[idx.index(0, 1, 3)], 1);
  EXPECT_EQ(f[idx.index(0, 1, 11)], 0);
  EXPECT_EQ(f[idx.index(1, 0, 4)], 0);
  EXPECT_EQ(f[idx.index(1, 0, 5)], 1);
  int total = 0;
  for (int x : f) total += x;
  EXPECT_EQ(total, 4);
  ASSERT_EQ(flights.size(), 4u);
  EXPECT_DOUBLE_EQ(flights.back().formed_s, 3800.0);         // the real time
  EXPECT_EQ(flights.back().members, (std::vector<int>{5}));  // index into the request list
  EXPECT_EQ(f, aggregate_flight_demand(r, 2, 12, 300, 4, 300));
}

TEST(FlightDemand, FiveHundredPerDirectionFormsPlausibleFlights) {
  const auto r = poisson_two_way(500, 86400, 11);
  const auto flights = form_flights(r, 2, 4, 300);
  int passengers = 0;
  for (const auto& f : flights) {
    passengers += f.passengers;
    EXPECT_LE(f.formed_s - f.first_arrival_s, 300.0 + 1e-9);
    EXPECT_GE(f.passengers, 1);
    EXPECT_LE(f.passengers, 4);
  }
  EXPECT_EQ(passengers, static_cast<int>(r.size()));
  // λ·5 min ≈ 1.7 passengers: most flights leave at their maximum wait, with 2–3 on board.
  const double mean = static_cast<double>(passengers) / static_cast<double>(flights.size());
  EXPECT_GT(mean, 1.8);
  EXPECT_LT(mean, 3.0);
}

// ---------------------------------------------------------------- airspace

FlightLeg cruise_leg(double cruise_m, double cruise_s, double climb_m = 7500.0) {
  FlightLeg l;
  const auto c = flight::phase_index(flight::FlightPhase::cruise);
  l.phase_distance_m[flight::phase_index(flight::FlightPhase::climb)] = climb_m;
  l.phase_distance_m[c] = cruise_m;
  l.phase_duration_s[c] = cruise_s;
  return l;
}

TEST(Airspace, FollowerStaysOneSegmentBehind) {
  Airspace air(2, AirspaceSpec{true, 1000.0, 1});
  const FlightLeg leg = cruise_leg(10000.0, 100.0, 500.0);  // 100 m/s; first piece 500 m
  EXPECT_DOUBLE_EQ(air.reserve(0, 1, 0, leg, 0.0), 0.0);
  EXPECT_NEAR(air.reserve(0, 1, 1, leg, 0.0), 10.0, 1e-12);  // one full segment: 1000 m
  EXPECT_NEAR(air.reserve(0, 1, 2, leg, 0.0), 20.0, 1e-12);
  EXPECT_DOUBLE_EQ(air.reserve(1, 0, 3, leg, 0.0), 0.0);    // the other direction is free
  EXPECT_DOUBLE_EQ(air.reserve(0, 1, 4, leg, 100.0), 0.0);  // well behind
  EXPECT_EQ(air.segments(0, 1), 11);                        // 500 m + 9 × 1000 m + 500 m
  EXPECT_EQ(air.delayed_flights(), 2u);
  int held = 0;
  air.held(50.0, [&](int o, int d, int, int aircraft, double) {
    EXPECT_EQ(o * 2 + d, aircraft == 3 ? 2 : 1);
    ++held;
  });
  EXPECT_GT(held, 0);
}

TEST(Airspace, CapacityTwoLetsTwoFlyTogetherAndNobodyOvertakes) {
  Airspace air(2, AirspaceSpec{true, 1000.0, 2});
  const FlightLeg leg = cruise_leg(10000.0, 100.0, 0.0);
  EXPECT_DOUBLE_EQ(air.reserve(0, 1, 0, leg, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(air.reserve(0, 1, 1, leg, 0.0), 0.0);
  EXPECT_NEAR(air.reserve(0, 1, 2, leg, 0.0), 10.0, 1e-12);
  // A faster follower (200 m/s) starting 1 s behind must not leave any segment before the one
  // ahead of it: it ends up leaving each segment as the leader does.
  Airspace solo(2, AirspaceSpec{true, 1000.0, 2});
  EXPECT_DOUBLE_EQ(solo.reserve(0, 1, 0, leg, 0.0), 0.0);
  const double delay = solo.reserve(0, 1, 1, cruise_leg(10000.0, 50.0, 0.0), 1.0);
  EXPECT_NEAR(1.0 + 50.0 + delay, 100.0, 1e-9);
}

TEST(Airspace, DisabledOrWithoutCruiseGeometryNeverDelays) {
  Airspace off(2, AirspaceSpec{false, 1000.0, 1});
  const FlightLeg leg = cruise_leg(10000.0, 100.0);
  EXPECT_DOUBLE_EQ(off.reserve(0, 1, 0, leg, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(off.reserve(0, 1, 1, leg, 0.0), 0.0);
  Airspace on(2, AirspaceSpec{});
  const FlightLeg plain = FlightLeg::cruise_only({1800.0, 1.0, 0.3});
  EXPECT_DOUBLE_EQ(on.reserve(0, 1, 0, plain, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(on.reserve(0, 1, 1, plain, 0.0), 0.0);
  EXPECT_THROW(Airspace(2, AirspaceSpec{true, 0.0, 1}), std::invalid_argument);
  EXPECT_THROW(Airspace(2, AirspaceSpec{true, 1.0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace vertisim::network
