#include "flight/flight_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include "basic_wind.hpp"
#include "lift_cruise.hpp"
#include "synthetic_wind.hpp"
#include "test_support.hpp"

namespace vertisim::flight {
namespace {

using test::kDeg;
using test::kMph;

ProfileSpec default_profile() {
  ProfileSpec p;
  p.close_altitude_budget();
  return p;
}

FlightTableSpec two_routes(unsigned threads, std::size_t hours) {
  FlightTableSpec s;
  s.routes.push_back({{"A", test::kMonterey, 0.0}, {"B80", test::study_b(80), 0.0}});
  s.routes.push_back({{"A", test::kMonterey, 0.0}, {"B30", test::study_b(30), 5.0}});
  s.departure_times_s = hourly_departures(0.0, hours * 3600.0);
  s.threads = threads;
  return s;
}

const plugins::SyntheticWind& synthetic() {
  static const plugins::SyntheticWind wind([] {
    plugins::SyntheticWindParams p;
    p.years = 30.0 / 365.25;
    p.seed = 11;
    return p;
  }());
  return wind;
}

TEST(FlightTable, HourlyDepartures) {
  const auto t = hourly_departures(0.0, 3 * 3600.0);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[2], 7200.0);
  EXPECT_TRUE(hourly_departures(10.0, 10.0).empty());
  EXPECT_EQ(hourly_departures(0.0, 3601.0).size(), 2u);
}

TEST(FlightTable, RowsInFixedOrderWhateverTheThreads) {
  const plugins::LiftCruiseAircraft aircraft;
  const ProfileSpec p = default_profile();
  const FlightTable one = compute_flight_table(two_routes(1, 200), synthetic(), aircraft, p);
  const FlightTable two = compute_flight_table(two_routes(2, 200), synthetic(), aircraft, p);
  const FlightTable five = compute_flight_table(two_routes(5, 200), synthetic(), aircraft, p);
  ASSERT_EQ(one.routes.size(), 4u);
  EXPECT_EQ(one.routes[0].origin, "A");
  EXPECT_EQ(one.routes[0].destination, "B80");
  EXPECT_EQ(one.routes[1].origin, "B80");
  EXPECT_EQ(one.routes[1].destination, "A");
  ASSERT_EQ(one.rows.size(), 4u * 200u);
  std::ostringstream a, b, c;
  write_flight_table_csv(one, a);
  write_flight_table_csv(two, b);
  write_flight_table_csv(five, c);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(a.str(), c.str());
  for (std::size_t k = 0; k < one.rows.size(); ++k) {
    EXPECT_EQ(one.rows[k].route, k / 200);
    EXPECT_EQ(one.rows[k].departure_time_s, 3600.0 * (k % 200));
  }
  // Each row equals a flight flown on its own.
  const FlightPlan plan(Route(test::study_b(80), test::kMonterey), p);
  FlightConditions cond;
  cond.departure_time_s = 3600.0 * 17;
  const FlightResult r = fly(plan, cond, synthetic(), aircraft);
  EXPECT_EQ(one.rows[200 + 17].energy_j, r.energy_j);
  EXPECT_EQ(one.rows[200 + 17].duration_s, r.duration_s);
  EXPECT_NEAR(one.rows[200 + 17].soc_used, r.energy_j / (160 * 3.6e6), 1e-15);
  // Wind varies by the hour: so do the rows.
  EXPECT_NE(one.rows[0].duration_s, one.rows[5].duration_s);
}

TEST(FlightTable, ProgressReachesTheTotalOnTheCallingThread) {
  const plugins::LiftCruiseAircraft aircraft;
  for (unsigned threads : {1u, 2u}) {
    std::size_t last = 0, calls = 0, total_seen = 0;
    const auto caller = std::this_thread::get_id();
    const FlightTable t =
        compute_flight_table(two_routes(threads, 300), synthetic(), aircraft, default_profile(),
                             [&](std::size_t done, std::size_t total) {
                               EXPECT_EQ(std::this_thread::get_id(), caller);
                               EXPECT_GE(done, last);
                               last = done;
                               total_seen = total;
                               ++calls;
                             });
    EXPECT_EQ(last, 1200u);
    EXPECT_EQ(total_seen, 1200u);
    EXPECT_GE(calls, 1u);
    EXPECT_EQ(t.rows.size(), 1200u);
  }
}

TEST(FlightTable, OneDirectionAndErrors) {
  const plugins::LiftCruiseAircraft aircraft;
  FlightTableSpec s = two_routes(2, 10);
  s.both_directions = false;
  const FlightTable t = compute_flight_table(s, plugins::CalmWind(), aircraft, default_profile());
  EXPECT_EQ(t.routes.size(), 2u);
  EXPECT_EQ(t.rows.size(), 20u);
  // Calm: every hour alike.
  EXPECT_EQ(t.rows[0].energy_j, t.rows[9].energy_j);

  // Shorter than even the truncated profile (1.86 mi).
  s.routes.push_back({{"A", test::kMonterey, 0.0}, {"near", test::study_b(1.5), 0.0}});
  try {
    compute_flight_table(s, plugins::CalmWind(), aircraft, default_profile());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("A -> near"), std::string::npos) << e.what();
  }
  // A worker's exception reaches the caller.
  FlightTableSpec bad = two_routes(2, 500);
  bad.passengers = 9;
  EXPECT_THROW(compute_flight_table(bad, plugins::CalmWind(), aircraft, default_profile()),
               std::invalid_argument);
}

TEST(FlightTable, CsvAndJsonWriters) {
  const plugins::LiftCruiseAircraft aircraft;
  FlightTableSpec s = two_routes(1, 2);
  s.routes.resize(1);
  const FlightTable t =
      compute_flight_table(s, plugins::ConstantWind(10, 200 * kDeg), aircraft, default_profile());
  std::ostringstream csv;
  write_flight_table_csv(t, csv);
  std::istringstream lines(csv.str());
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(header,
            "origin,destination,distance_m,departure_time_s,duration_s,energy_j,soc_used,"
            "rta_fallbacks");
  EXPECT_EQ(first.substr(0, 6), "A,B80,");
  // Numbers read back bit-identically.
  std::vector<std::string> fields;
  std::stringstream ss(first);
  for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
  ASSERT_EQ(fields.size(), 8u);
  EXPECT_EQ(std::stod(fields[5]), t.rows[0].energy_j);
  EXPECT_EQ(fields[7], "0");

  FlightRequest req;
  req.origin = test::kMonterey;
  req.destination = test::study_b(80);
  req.want_trajectory = true;
  const FlightResult r = fly(req, plugins::CalmWind(), aircraft, default_profile());
  std::ostringstream phases;
  write_phase_table_csv(r, phases);
  const std::string pt = phases.str();
  EXPECT_EQ(pt.substr(0, pt.find('\n')),
            "phase,duration_s,distance_m,mean_tas_mps,mean_ground_speed_mps,mean_power_w,energy_j");
  for (const char* name : {"hover_climb", "climb_transition", "climb", "cruise", "descent",
                           "descent_transition", "hover_descent", "total"}) {
    EXPECT_NE(pt.find(std::string("\n") + name + ","), std::string::npos) << name;
  }
  std::ostringstream json;
  write_phase_table_json(r, json);
  const std::string js = json.str();
  EXPECT_EQ(js.front(), '{');
  EXPECT_NE(js.find("\"phases\":[{\"phase\":\"hover_climb\""), std::string::npos);
  EXPECT_NE(js.find("\"trajectory\":[{\"time_s\":0"), std::string::npos);
  EXPECT_NE(js.find("\"below_reserve\":false"), std::string::npos);
  // Balanced brackets, no NaN.
  EXPECT_EQ(std::count(js.begin(), js.end(), '{'), std::count(js.begin(), js.end(), '}'));
  EXPECT_EQ(std::count(js.begin(), js.end(), '['), std::count(js.begin(), js.end(), ']'));
  EXPECT_EQ(js.find("nan"), std::string::npos);
  std::ostringstream traj;
  write_trajectory_csv(r, traj);
  const std::string tr = traj.str();
  EXPECT_EQ(static_cast<std::size_t>(std::count(tr.begin(), tr.end(), '\n')),
            r.trajectory.size() + 1);
}

}  // namespace
}  // namespace vertisim::flight
