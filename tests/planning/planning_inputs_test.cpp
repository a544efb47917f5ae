#include "planning/planning_inputs.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace vertisim::planning {
namespace {

class LinearCharger final : public sdk::ChargerModel {
 public:
  double battery_power_w(double, double) const override { return 100e3; }
  double time_to_charge_s(double a, double b, double capacity) const override {
    return (b - a) * capacity / 100e3;
  }
  double soc_after(double a, double t, double capacity) const override {
    return a + t * 100e3 / capacity;
  }
};

sdk::NetworkInfo two() {
  sdk::NetworkInfo n;
  n.vertiports = {{"A", "A", {}, 1, 4, 3}, {"B", "B", {}, 1, 4, 2}};
  return n;
}

sdk::AircraftSpec spec() {
  sdk::AircraftSpec a;
  a.seats = 4;
  a.battery_capacity_j = 160 * 3.6e6;
  a.reserve_soc = 0.2;
  return a;
}

TEST(PlanningInputs, RoundsTimeAndEnergyUpAndComputesChargeTimesPerLevel) {
  PlanningGrid grid;
  grid.steps = 12;
  grid.soc_levels = 8;  // 10 % per level
  std::vector<double> departures;
  // A→B takes 1500 s and 25 % SoC; B→A takes 1560 s (exactly 6 steps with turnaround) and 30 %.
  auto flights = [&](int o, int, int passengers, double departure_s) {
    EXPECT_EQ(passengers, 4);  // planned at full seats
    departures.push_back(departure_s);
    return o == 0 ? sdk::FlightEstimate{1500.0, 0.25 * 576e6, 0.25}
                  : sdk::FlightEstimate{1560.0, 0.3 * 576e6, 0.3};
  };
  std::vector<int> demand(2 * 2 * 12, 0);
  demand[1 * 12 + 3] = 2;  // two flights A→B in step 3
  LinearCharger charger;
  const sdk::PlanningInputs in =
      build_planning_inputs(grid, two(), spec(), flights, charger, demand);
  EXPECT_EQ(in.vertiports, 2);
  EXPECT_DOUBLE_EQ(in.level_soc, 0.1);
  // (120 + 1500 + 120) / 300 = 5.8 → 6;  (120 + 1560 + 120) / 300 = 6 exactly → 6.
  EXPECT_EQ(in.flight_steps[in.index(0, 1, 0)], 6);
  EXPECT_EQ(in.flight_steps[in.index(1, 0, 5)], 6);
  // 0.25 / 0.1 = 2.5 → 3 levels;  0.3 / 0.1 = 3 (up to rounding noise) → 3.
  EXPECT_EQ(in.flight_levels[in.index(0, 1, 7)], 3);
  EXPECT_EQ(in.flight_levels[in.index(1, 0, 7)], 3);
  EXPECT_EQ(in.flight_steps[in.index(0, 0, 0)], 0);  // no flight on the diagonal
  EXPECT_EQ(in.flight_demand[in.index(0, 1, 3)], 2);
  // The flight departs after boarding: step 3 starts at 900 s, take-off at 1020 s.
  EXPECT_DOUBLE_EQ(departures[3], 1020.0);
  ASSERT_EQ(in.charge_time_s.size(), 8u);
  for (double g : in.charge_time_s) EXPECT_NEAR(g, 0.1 * 576e6 / 100e3, 1e-6);
  EXPECT_EQ(in.chargers, (std::vector<int>{3, 2}));
  EXPECT_EQ(in.parking_pads, (std::vector<int>{4, 4}));
  grid.limit_parking = false;
  EXPECT_EQ(build_planning_inputs(grid, two(), spec(), flights, charger, demand).parking_pads,
            (std::vector<int>{-1, -1}));
}

TEST(PlanningInputs, RejectsDemandOfTheWrongSize) {
  LinearCharger charger;
  PlanningGrid grid;
  auto flights = [](int, int, int, double) { return sdk::FlightEstimate{600, 1, 0.1}; };
  EXPECT_THROW(build_planning_inputs(grid, two(), spec(), flights, charger, std::vector<int>(5)),
               std::invalid_argument);
}

TEST(PlanningInputs, JsonListsEveryArray) {
  LinearCharger charger;
  PlanningGrid grid;
  grid.steps = 2;
  grid.soc_levels = 2;
  auto flights = [](int, int, int, double) { return sdk::FlightEstimate{600, 1, 0.1}; };
  const auto in =
      build_planning_inputs(grid, two(), spec(), flights, charger, std::vector<int>(8, 0));
  std::ostringstream out;
  write_planning_inputs_json(in, out);
  const std::string json = out.str();
  for (const char* key : {"\"flight_demand\": [0,0,0,0,0,0,0,0]", "\"flight_steps\"",
                          "\"flight_levels\"", "\"charge_time_s\"", "\"chargers\": [3,2]",
                          "\"parking_pads\": [4,4]", "\"soc_levels\": 2"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  }
}

}  // namespace
}  // namespace vertisim::planning
