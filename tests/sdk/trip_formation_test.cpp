// sdk::TripRule and sdk::form_trips: the project's one trip-formation rule, online (due) and over
// a day's demand (form_trips), and that both agree on when a trip forms.

#include "vertisim/sdk/trip_formation.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vertisim::sdk {
namespace {

TEST(TripRule, ATripIsDueWhenFullOrWhenItsFirstPassengerHasWaitedMaxWait) {
  const TripRule rule{4, 300.0};
  EXPECT_FALSE(rule.due(0, 0.0, 1e9));  // nobody waits
  EXPECT_TRUE(rule.due(4, 100.0, 100.0));
  EXPECT_TRUE(rule.due(5, 100.0, 100.0));
  EXPECT_FALSE(rule.due(3, 100.0, 399.0));
  EXPECT_TRUE(rule.due(3, 100.0, 400.0));
  // Within the tolerance below the host's tick, the deadline is reached.
  EXPECT_TRUE(rule.due(1, 100.0, 400.0 - 0.5 * kTripDueToleranceS));
  EXPECT_FALSE(rule.due(1, 100.0, 400.0 - 0.001));
  EXPECT_DOUBLE_EQ(rule.deadline_s(100.0), 400.0);
  EXPECT_EQ(rule.trips(0), 0);
  EXPECT_EQ(rule.trips(1), 1);
  EXPECT_EQ(rule.trips(4), 1);
  EXPECT_EQ(rule.trips(9), 3);
}

TEST(TripRule, FormTripsGroupsByPairUpToTheSeatsWithinTheWait) {
  // A -> B at 0, 10, 20, 30, 40 (the fifth opens a second group), B -> A at 5 alone.
  const std::vector<PassengerRequest> demand = {{0.0, 0, 1},  {5.0, 1, 0},  {10.0, 0, 1},
                                                {20.0, 0, 1}, {30.0, 0, 1}, {40.0, 0, 1},
                                                {400.0, 0, 0}};  // origin == destination: skipped
  int skipped = -1;
  const auto trips = form_trips(demand, 2, TripRule{4, 300.0}, &skipped);
  EXPECT_EQ(skipped, 1);
  ASSERT_EQ(trips.size(), 3u);
  EXPECT_EQ(trips[0].origin, 0);  // full at the fourth arrival
  EXPECT_DOUBLE_EQ(trips[0].formed_s, 30.0);
  EXPECT_EQ(trips[0].members, (std::vector<int>{0, 2, 3, 4}));
  EXPECT_EQ(trips[1].origin, 1);  // alone, at its deadline
  EXPECT_DOUBLE_EQ(trips[1].formed_s, 305.0);
  EXPECT_EQ(trips[2].passengers, 1);
  EXPECT_DOUBLE_EQ(trips[2].formed_s, 340.0);
  // Online, each trip is due exactly when form_trips says it forms, and not before.
  const TripRule rule{4, 300.0};
  for (const auto& t : trips) {
    EXPECT_TRUE(rule.due(t.passengers, t.first_arrival_s, t.formed_s));
    if (t.passengers < 4) EXPECT_FALSE(rule.due(t.passengers, t.first_arrival_s, t.formed_s - 1));
  }
}

TEST(TripRule, AnArrivalAtTheDeadlineJoinsAndBadRulesAreRefused) {
  const auto trips = form_trips({{0.0, 0, 1}, {300.0, 0, 1}}, 2, TripRule{4, 300.0});
  ASSERT_EQ(trips.size(), 1u);
  EXPECT_EQ(trips[0].passengers, 2);
  EXPECT_THROW(form_trips({}, 2, TripRule{0, 300.0}), std::invalid_argument);
  EXPECT_THROW(form_trips({}, 2, TripRule{4, -1.0}), std::invalid_argument);
  EXPECT_THROW(form_trips({}, 0, TripRule{4, 300.0}), std::invalid_argument);
}

}  // namespace
}  // namespace vertisim::sdk
