#pragma once
// DaySimulation: one operating period of a vertiport network on the event kernel.
//
// Passengers arrive (from the demand plugin), wait at their origin, board, fly and deboard.
// Aircraft move only on commands of the dispatch policy, which the simulation validates
// (CommandSink) against the state it exposes read-only (NetworkView). Chargers are kernel
// resources per vertiport. Flight time and energy come from a FlightCalculator (the flight
// engine, or a simpler model). At the end an audit checks that aircraft and passengers are
// conserved, no SoC fell below zero and every charger was released.

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "kernel/resource.hpp"
#include "kernel/simulator.hpp"
#include "vertisim/sdk/charger_model.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"
#include "vertisim/sdk/output_sink.hpp"

namespace vertisim::network {

struct OperationsSpec {
  double boarding_s = 120.0;    // embark, per trip with passengers
  double deboarding_s = 120.0;  // disembark
  double drain_s = 3600.0;      // after the horizon: no new passengers, flights still land
};

struct FleetPlacement {
  std::vector<int> aircraft_per_vertiport;  // index = vertiport
  double initial_soc = 1.0;
};

// Time and energy of a flight with `passengers` on board departing at `departure_s`.
using FlightCalculator = std::function<sdk::FlightEstimate(int origin, int destination,
                                                           int passengers, double departure_s)>;

// Receives the rows of the run's tables (see DaySimulation::tables()). May be null: then no
// rows are built at all.
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  virtual void row(std::size_t table, std::span<const sdk::Value> values) = 0;
};

struct AuditResult {
  bool passed = true;
  std::vector<std::string> failures;
};

struct DayResult {
  sdk::RunSummary summary;  // metrics
  AuditResult audit;
  std::uint64_t events = 0;
};

struct DayInputs {
  sdk::NetworkInfo network;
  sdk::AircraftSpec aircraft;
  FleetPlacement fleet;
  OperationsSpec operations;
  double horizon_s = 86400.0;
  std::vector<sdk::PassengerRequest> passengers;
};

class DaySimulation final : private sdk::NetworkView, private sdk::CommandSink {
 public:
  // `dispatch` and `charger` must outlive the simulation; their exceptions propagate as
  // plugin::PluginError naming `dispatch_name` / `charger_name`.
  DaySimulation(DayInputs inputs, sdk::DispatchPolicy& dispatch, std::string dispatch_name,
                const sdk::ChargerModel& charger, std::string charger_name,
                FlightCalculator flights, RecordSink* records = nullptr);
  ~DaySimulation() override;

  // The tables whose rows go to the RecordSink, in table-index order.
  static std::vector<sdk::TableSchema> tables();
  enum Table : std::size_t { kFlights = 0, kPassengers = 1, kCharges = 2 };

  DayResult run();

 private:
  struct Aircraft;
  struct Passenger;
  struct Vertiport;

  // NetworkView
  double now_s() const override;
  const sdk::NetworkInfo& network() const override { return inputs_.network; }
  const sdk::AircraftSpec& aircraft_spec() const override { return inputs_.aircraft; }
  int aircraft_count() const override;
  sdk::AircraftStatus aircraft(int id) const override;
  int waiting_passengers(int origin, int destination) const override;
  double longest_waiting_since_s(int origin, int destination) const override;
  sdk::FlightEstimate estimate_flight(int origin, int destination, int passengers,
                                      double departure_s) const override;
  int free_chargers(int vertiport) const override;
  double charge_time_s(double soc_from, double soc_to) const override;
  const std::vector<sdk::PassengerRequest>& demand() const override { return inputs_.passengers; }

  // CommandSink
  sdk::CommandResult fly(const sdk::FlyCommand& command) override;
  sdk::CommandResult charge(const sdk::ChargeCommand& command) override;
  void wake_at(double time_s) override;

  sdk::CommandResult reject(std::string reason);
  void notify(const sdk::NetworkEvent& event);
  void set_state(Aircraft& a, sdk::AircraftState state);
  void passenger_arrives(int passenger);
  void depart(int aircraft);
  void land(int aircraft);
  void finish_deboarding(int aircraft);
  void start_charging(int aircraft);
  void finish_charging(int aircraft);
  std::deque<int>& queue(int origin, int destination);
  const std::deque<int>& queue(int origin, int destination) const;
  AuditResult audit() const;
  sdk::RunSummary summarize() const;

  DayInputs inputs_;
  sdk::DispatchPolicy& dispatch_;
  std::string dispatch_name_;
  const sdk::ChargerModel& charger_;
  std::string charger_name_;
  FlightCalculator flights_;
  RecordSink* records_;

  kernel::Simulator sim_;
  std::vector<Aircraft> aircraft_;
  std::vector<Passenger> passengers_;
  std::vector<Vertiport> vertiports_;
  std::vector<std::deque<int>> queues_;  // [origin * n + destination] -> waiting passenger ids

  std::uint64_t flights_flown_ = 0;
  std::uint64_t repositioning_flights_ = 0;
  std::uint64_t rejected_commands_ = 0;
  std::uint64_t reserve_violations_ = 0;
  std::uint64_t charge_sessions_ = 0;
  double flight_energy_j_ = 0.0;
  double charged_energy_j_ = 0.0;
  double min_soc_seen_ = 1.0;
  int passengers_in_flight_ = 0;
};

}  // namespace vertisim::network
