#pragma once
// Shared pieces of the network tests: a flat charger, scripted policies, a record collector, a
// flight calculator with hand-set phases, Poisson demand and a peer that reaches inside
// DaySimulation to break invariants on purpose.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "network/day_simulation.hpp"

namespace vertisim::network {

// A charger of constant power into the battery.
class FlatCharger final : public sdk::ChargerModel {
 public:
  explicit FlatCharger(double watts) : watts_(watts) {}
  double battery_power_w(double, double) const override { return watts_; }
  double time_to_charge_s(double a, double b, double capacity) const override {
    return std::max(0.0, b - a) * capacity / watts_;
  }
  double soc_after(double a, double t, double capacity) const override {
    return std::min(1.0, a + t * watts_ / capacity);
  }

 private:
  double watts_;
};

// A policy whose reaction to each event is a test-supplied function.
class ScriptedPolicy final : public sdk::DispatchPolicy {
 public:
  using Script =
      std::function<void(const sdk::NetworkEvent&, const sdk::NetworkView&, sdk::CommandSink&)>;
  explicit ScriptedPolicy(Script script) : script_(std::move(script)) {}
  void on_event(const sdk::NetworkEvent& e, const sdk::NetworkView& v,
                sdk::CommandSink& c) override {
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
  const std::vector<std::vector<sdk::Value>>& table(std::size_t t) { return tables[t]; }
  std::map<std::size_t, std::vector<std::vector<sdk::Value>>> tables;
};

// Column index of `name` in DaySimulation table `table`.
inline std::size_t column(std::size_t table, const std::string& name) {
  const auto schema = DaySimulation::tables().at(table);
  for (std::size_t k = 0; k < schema.columns.size(); ++k) {
    if (schema.columns[k] == name) return k;
  }
  ADD_FAILURE() << "no column " << name << " in table " << schema.name;
  return 0;
}
inline double num(const std::vector<sdk::Value>& row, std::size_t table, const std::string& name) {
  const auto& v = row.at(column(table, name));
  if (const auto* d = std::get_if<double>(&v)) return *d;
  return static_cast<double>(std::get<std::int64_t>(v));
}
inline std::string str(const std::vector<sdk::Value>& row, std::size_t table,
                       const std::string& name) {
  return std::get<std::string>(row.at(column(table, name)));
}

inline double metric(const DayResult& r, const std::string& name) {
  for (const auto& m : r.summary.metrics) {
    if (m.name == name) return m.value;
  }
  ADD_FAILURE() << "no metric " << name;
  return NAN;
}

inline constexpr double kKwh = 3.6e6;
inline constexpr double kCapacity = 160 * kKwh;

// Two vertiports (1 FATO, 4 pads, 2 chargers each), the paper's aircraft, round layout times:
// taxi out 30 s, taxi in 40 s, FATO separation 30 s; airspace on.
inline DayInputs two_vertiports(int aircraft_at_a, int aircraft_at_b) {
  DayInputs in;
  in.network.vertiports = {{"A", "A", {36.587, -121.843}, 1, 4, 2},
                           {"B", "B", {37.7, -121.5}, 1, 4, 2}};
  in.aircraft.empty_mass_kg = 1782;
  in.aircraft.passenger_mass_kg = 100;
  in.aircraft.seats = 4;
  in.aircraft.battery_capacity_j = kCapacity;
  in.aircraft.reserve_soc = 0.2;
  in.aircraft.cruise_airspeed_mps = 67;
  in.fleet.aircraft_per_vertiport = {aircraft_at_a, aircraft_at_b};
  in.fleet.initial_soc = 1.0;
  in.horizon_s = 3 * 3600.0;
  in.operations.drain_s = 3600.0;
  in.layout = VertiportLayout{30.0, 30.0, 40.0};
  return in;
}

// A flight of hand-set phases, the same at any time and load (unless `per_passenger_kwh`).
struct PhasedFlight {
  // hover climb, climb transition, climb, cruise, descent, descent transition, hover descent
  std::array<double, kPhases> duration_s{10, 60, 120, 1500, 100, 60, 10};
  std::array<double, kPhases> energy_kwh{1.25, 5.5, 7.0, 43.4, 1.6, 5.0, 1.25};
  std::array<double, kPhases> distance_m{0, 1500, 6000, 100000, 6000, 1500, 0};
  std::array<double, kPhases> altitude_m{15.24, 91.44, 335.28, 0, 335.28, 91.44, 15.24};
  double per_passenger_kwh = 0.0;  // added to the cruise per passenger
  double hold_w = 400e3;

  double total_s() const {
    double t = 0;
    for (double x : duration_s) t += x;
    return t;
  }
  double total_kwh(int passengers = 0) const {
    double e = 0;
    for (double x : energy_kwh) e += x;
    return e + per_passenger_kwh * passengers;
  }
  FlightLeg leg(int passengers) const {
    FlightLeg l;
    for (std::size_t k = 0; k < kPhases; ++k) {
      l.phase_duration_s[k] = duration_s[k];
      l.phase_energy_j[k] = energy_kwh[k] * kKwh;
      l.phase_distance_m[k] = distance_m[k];
      l.phase_altitude_change_m[k] = altitude_m[k];
      l.duration_s += duration_s[k];
      l.energy_j += energy_kwh[k] * kKwh;
    }
    const double extra = per_passenger_kwh * passengers * kKwh;
    l.phase_energy_j[flight::phase_index(flight::FlightPhase::cruise)] += extra;
    l.energy_j += extra;
    l.soc_used = l.energy_j / kCapacity;
    return l;
  }
  FlightCalculator calculator() const {
    const PhasedFlight copy = *this;
    return FlightCalculator([copy](int, int, int p, double) { return copy.leg(p); },
                            [copy](int, int, double) { return copy.hold_w; });
  }
};

// Poisson arrivals of `per_day` passengers per direction per day between vertiports 0 and 1,
// merged in time order. Inter-arrival times from the engine's raw bits (no std distributions).
inline std::vector<sdk::PassengerRequest> poisson_two_way(double per_day, double horizon_s,
                                                          std::uint64_t seed) {
  std::vector<sdk::PassengerRequest> out;
  for (int dir = 0; dir < 2; ++dir) {
    std::mt19937_64 rng(seed + 977 * static_cast<std::uint64_t>(dir));
    const double rate = per_day / 86400.0;
    double t = 0.0;
    for (;;) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      t += -std::log1p(-u) / rate;
      if (t >= horizon_s) break;
      out.push_back({t, dir, 1 - dir});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.arrival_time_s < b.arrival_time_s;
  });
  return out;
}

// Reaches into a DaySimulation to break its invariants on purpose: the audit must notice.
class DaySimulationTestPeer {
 public:
  // A waiting passenger vanishes from its waiting room (status left as "waiting").
  static bool drop_waiting_passenger(DaySimulation& d) {
    for (auto& q : d.day_.queues) {
      if (!q.empty()) {
        q.pop_front();
        return true;
      }
    }
    return false;
  }
  // A charger unit is taken without any aircraft holding it.
  static void leak_charger(DaySimulation& d, int vertiport) {
    d.day_.port(vertiport).chargers->request([] {});
  }
  // An idle aircraft forgets its parking pad (the pad unit stays in use).
  static void forget_pad(DaySimulation& d, int aircraft) { d.day_.agent(aircraft).pad_at = -1; }
  // Drains an aircraft's battery below zero without any flight.
  static void drain(DaySimulation& d, int aircraft) {
    d.settle_soc(d.day_.agent(aircraft), -0.05, "a test drain");
  }
  static AuditResult audit(const DaySimulation& d) { return network::audit(d.day_); }
};

inline bool mentions(const AuditResult& r, const std::string& what) {
  for (const auto& f : r.failures) {
    if (f.find(what) != std::string::npos) return true;
  }
  return false;
}

}  // namespace vertisim::network
