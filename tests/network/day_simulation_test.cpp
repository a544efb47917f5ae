#include "network/day_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "plugin/catalog.hpp"

namespace vertisim::network {
namespace {

// A charger of constant power into the battery.
class FlatCharger final : public sdk::ChargerModel {
 public:
  explicit FlatCharger(double watts) : watts_(watts) {}
  double battery_power_w(double, double) const override { return watts_; }
  double time_to_charge_s(double a, double b, double capacity) const override {
    return std::max(0.0, b - a) * capacity / watts_;
  }
  double soc_after(double a, double t, double capacity) const override { return std::min(1.0, a + t * watts_ / capacity); }

 private:
  double watts_;
};

// A policy whose reaction to each event is a test-supplied function.
class ScriptedPolicy final : public sdk::DispatchPolicy {
 public:
  using Script = std::function<void(const sdk::NetworkEvent&, const sdk::NetworkView&, sdk::CommandSink&)>;
  explicit ScriptedPolicy(Script script) : script_(std::move(script)) {}
  void on_event(const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) override {
    script_(e, v, c);
  }

 private:
  Script script_;
};

// Records every row by table.
class Rows final : public RecordSink {
 public:
  void row(std::size_t table, std::span<const sdk::Value> values) override {
    tables[table].emplace_back(values.begin(), values.end());
  }
  std::map<std::size_t, std::vector<std::vector<sdk::Value>>> tables;
};

DayInputs two_vertiports(int aircraft_at_a, int aircraft_at_b) {
  DayInputs in;
  in.network.vertiports = {{"A", "A", {36.587, -121.843}, 1, 4, 2}, {"B", "B", {37.7, -121.5}, 1, 4, 2}};
  in.aircraft.empty_mass_kg = 1782;
  in.aircraft.passenger_mass_kg = 100;
  in.aircraft.seats = 4;
  in.aircraft.battery_capacity_j = 160 * 3.6e6;
  in.aircraft.reserve_soc = 0.2;
  in.aircraft.cruise_airspeed_mps = 67;
  in.fleet.aircraft_per_vertiport = {aircraft_at_a, aircraft_at_b};
  in.fleet.initial_soc = 1.0;
  in.horizon_s = 3 * 3600.0;
  in.operations.drain_s = 3600.0;
  return in;
}

// 30 minutes and 30 % of the battery for every flight.
sdk::FlightEstimate half_hour(int, int, int, double) { return {1800.0, 0.3 * 160 * 3.6e6, 0.3}; }

double metric(const DayResult& r, const std::string& name) {
  for (const auto& m : r.summary.metrics) {
    if (m.name == name) return m.value;
  }
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

TEST(DaySimulation, OneAircraftOnePassengerHasHandComputedTimes) {
  DayInputs in = two_vertiports(1, 0);
  in.passengers = {{100.0, 0, 1}};
  ScriptedPolicy policy([](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
    if (e.type == sdk::NetworkEventType::passenger_arrived) EXPECT_TRUE(c.fly({0, 1, 4}).accepted);
  });
  FlatCharger charger(315e3);
  Rows rows;
  DaySimulation day(in, policy, "test.policy", charger, "test.charger", half_hour, &rows);
  const DayResult r = day.run();
  ASSERT_TRUE(r.audit.passed) << r.audit.failures.front();
  ASSERT_EQ(rows.tables[DaySimulation::kPassengers].size(), 1u);
  const auto& p = rows.tables[DaySimulation::kPassengers][0];
  // Arrives 100 s, boards at once, departs after 120 s boarding, flies 1800 s, deboards 120 s.
  EXPECT_DOUBLE_EQ(std::get<double>(p[3]), 100.0);   // arrival
  EXPECT_DOUBLE_EQ(std::get<double>(p[4]), 100.0);   // boarded
  EXPECT_DOUBLE_EQ(std::get<double>(p[5]), 220.0);   // departed
  EXPECT_DOUBLE_EQ(std::get<double>(p[6]), 2140.0);  // delivered
  EXPECT_DOUBLE_EQ(std::get<double>(p[8]), 2040.0);  // trip
  const auto& f = rows.tables[DaySimulation::kFlights].at(0);
  EXPECT_DOUBLE_EQ(std::get<double>(f[4]), 220.0);
  EXPECT_DOUBLE_EQ(std::get<double>(f[5]), 2020.0);
  EXPECT_NEAR(std::get<double>(f[10]), 0.7, 1e-12);  // SoC on arrival
  EXPECT_EQ(metric(r, "passengers.delivered"), 1.0);
  EXPECT_EQ(metric(r, "flights.flown"), 1.0);
}

TEST(DaySimulation, InvalidCommandsAreRejectedWithAReasonAndCounted) {
  DayInputs in = two_vertiports(1, 0);
  std::vector<std::string> reasons;
  ScriptedPolicy policy([&](const sdk::NetworkEvent& e, const sdk::NetworkView&, sdk::CommandSink& c) {
    if (e.type != sdk::NetworkEventType::start) return;
    reasons.push_back(c.fly({7, 1, 0}).reason);   // unknown aircraft
    reasons.push_back(c.fly({0, 5, 0}).reason);   // unknown vertiport
    reasons.push_back(c.fly({0, 0, 0}).reason);   // already there
    reasons.push_back(c.fly({0, 1, 9}).reason);   // too many seats
    reasons.push_back(c.charge({0, 0.5}).reason); // target below SoC
    EXPECT_TRUE(c.fly({0, 1, 0}).accepted);       // a repositioning flight
    reasons.push_back(c.fly({0, 1, 0}).reason);   // busy now
  });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, "test.policy", charger, "test.charger", half_hour);
  const DayResult r = day.run();
  ASSERT_EQ(reasons.size(), 6u);
  EXPECT_NE(reasons[0].find("unknown aircraft 7"), std::string::npos);
  EXPECT_NE(reasons[1].find("unknown destination"), std::string::npos);
  EXPECT_NE(reasons[2].find("already there"), std::string::npos);
  EXPECT_NE(reasons[3].find("max_passengers 9"), std::string::npos);
  EXPECT_NE(reasons[4].find("target SoC"), std::string::npos);
  EXPECT_NE(reasons[5].find("is flying, not idle"), std::string::npos) << reasons[5];
  EXPECT_EQ(metric(r, "dispatch.rejected_commands"), 6.0);
  EXPECT_EQ(metric(r, "flights.repositioning"), 1.0);
  EXPECT_TRUE(r.audit.passed);
}

TEST(DaySimulation, FlightThatWouldBreakTheReserveIsRefusedAndChargingRestoresIt) {
  DayInputs in = two_vertiports(1, 0);
  in.fleet.initial_soc = 0.45;  // 0.45 - 0.3 < 0.2
  in.passengers = {{0.0, 0, 1}};
  std::vector<bool> accepted;
  ScriptedPolicy policy([&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
    if (e.type == sdk::NetworkEventType::passenger_arrived) {
      accepted.push_back(c.fly({0, 1, 4}).accepted);
      EXPECT_TRUE(c.charge({0, 1.0}).accepted);
    }
    if (e.type == sdk::NetworkEventType::charge_finished) {
      EXPECT_NEAR(v.aircraft(0).soc, 1.0, 1e-12);
      accepted.push_back(c.fly({0, 1, 4}).accepted);
    }
  });
  FlatCharger charger(160 * 3.6e6 / 1000.0);  // 1000 s for a full charge
  DaySimulation day(in, policy, "test.policy", charger, "test.charger", half_hour);
  const DayResult r = day.run();
  ASSERT_EQ(accepted.size(), 2u);
  EXPECT_FALSE(accepted[0]);
  EXPECT_TRUE(accepted[1]);
  EXPECT_EQ(metric(r, "passengers.delivered"), 1.0);
  EXPECT_EQ(metric(r, "charging.sessions"), 1.0);
  EXPECT_NEAR(metric(r, "energy.charged_kwh"), 0.55 * 160, 1e-9);
  EXPECT_EQ(metric(r, "aircraft.reserve_violations"), 0.0);
}

TEST(DaySimulation, ChargerQueueServesAircraftInTurn) {
  DayInputs in = two_vertiports(3, 0);
  in.network.vertiports[0].chargers = 1;
  in.fleet.initial_soc = 0.5;
  std::vector<double> finished_at;
  ScriptedPolicy policy([&](const sdk::NetworkEvent& e, const sdk::NetworkView& v, sdk::CommandSink& c) {
    if (e.type == sdk::NetworkEventType::start) {
      for (int a = 0; a < 3; ++a) EXPECT_TRUE(c.charge({a, 1.0}).accepted);
    }
    if (e.type == sdk::NetworkEventType::charge_finished) finished_at.push_back(v.now_s());
  });
  FlatCharger charger(160 * 3.6e6 / 1000.0);  // 500 s from 50 % to 100 %
  DaySimulation day(in, policy, "test.policy", charger, "test.charger", half_hour);
  const DayResult r = day.run();
  EXPECT_EQ(finished_at, (std::vector<double>{500.0, 1000.0, 1500.0}));
  EXPECT_TRUE(r.audit.passed);
}

TEST(DaySimulation, PolicyThatThrowsBecomesAPluginErrorNamingIt) {
  DayInputs in = two_vertiports(1, 1);
  ScriptedPolicy policy([](const sdk::NetworkEvent&, const sdk::NetworkView&, sdk::CommandSink&) {
    throw std::runtime_error("policy bug");
  });
  FlatCharger charger(315e3);
  DaySimulation day(in, policy, "dispatch.buggy", charger, "test.charger", half_hour);
  try {
    day.run();
    FAIL() << "expected an error";
  } catch (const plugin::PluginError& e) {
    EXPECT_STREQ(e.what(), "plugin 'dispatch.buggy' (plugins.dispatch) failed in on_event: policy bug");
  }
}

TEST(DaySimulation, SameInputsGiveIdenticalRecords) {
  auto run_once = [] {
    DayInputs in = two_vertiports(2, 2);
    for (int k = 0; k < 40; ++k) in.passengers.push_back({k * 97.0, k % 2, 1 - k % 2});
    ScriptedPolicy policy([](const sdk::NetworkEvent&, const sdk::NetworkView& v, sdk::CommandSink& c) {
      for (int a = 0; a < v.aircraft_count(); ++a) {
        const auto s = v.aircraft(a);
        if (s.state != sdk::AircraftState::idle) continue;
        const int other = 1 - s.vertiport;
        if (v.waiting_passengers(s.vertiport, other) > 0) {
          if (!c.fly({a, other, 4}).accepted) c.charge({a, 1.0});
        }
      }
    });
    FlatCharger charger(315e3);
    Rows rows;
    DaySimulation day(in, policy, "p", charger, "c", half_hour, &rows);
    day.run();
    return rows.tables;
  };
  EXPECT_EQ(run_once(), run_once());
}

}  // namespace
}  // namespace vertisim::network
