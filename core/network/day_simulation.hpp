#pragma once
// DaySimulation: one operating period of a vertiport network on the event kernel (paper §IV-A;
// docs/scenario-reference.md has its operations, airspace and planning keys).
//
// Passengers (passenger.hpp) arrive from the demand list, wait at their origin, board, fly and
// deboard. Aircraft (aircraft_agent.hpp) move only on commands of the dispatch policy, which the
// simulation validates (CommandSink) against the state it exposes read-only (NetworkView).
// Vertiports (vertiport.hpp) are FATO, parking-pad and charger resources with taxi times; the
// airspace (airspace.hpp) separates cruising aircraft on each one-way route. Flight time and
// energy come phase by phase from a FlightCalculator (flight_model.hpp; EngineFlights runs the
// flight engine), evaluated for the real lift-off time; holding at an approach fix draws the
// calculator's hold power. At the end an audit (audit.cpp) checks conservation and that every
// resource is held only by an aircraft in the matching state; the summary (metrics.cpp) gives
// utilisation, throughput, energy and passenger-time statistics.
//
// Command validation:
//   fly:    aircraft known and idle; destination known, another vertiport, with parking pads;
//           0 <= max_passengers <= seats; SoC − estimate_flight(origin, destination, boarding
//           passengers, now).soc_used >= reserve. It boards min(max_passengers, waiting) of the
//           passengers waiting there for that destination, longest waiting first.
//   charge: aircraft known and idle at a vertiport with chargers; SoC < target <= 1. Queues (FIFO)
//           when every charger is busy; cannot be interrupted.
//   wake_at: a finite time (else refused and counted). Rounded to the nearest tick; a time at or
//           before now runs in this tick after its state changes, or at the next tick when asked
//           from inside a wakeup; one wakeup per distinct tick; returns the tick it runs at (a
//           time after the end of the run is accepted and never comes).
// A rejected command returns its reason, is logged (debug) and in the events table, and counted.
//
// NetworkView: estimate_flight() is gate to gate: taxi out + the flight leg (lift-off to
// touchdown) + taxi in, without queueing or holding; the energy is the leg's. aircraft().soc is
// the SoC at the current time, also during a flight (drawn down phase by phase).
//
// Event order at equal times: state changes (kernel priority 0) before policy wakeups (10).
// The policy is called synchronously when passengers arrive, aircraft become idle and charges
// finish.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "kernel/resource.hpp"
#include "kernel/simulator.hpp"
#include "network/aircraft_agent.hpp"
#include "network/airspace.hpp"
#include "network/flight_model.hpp"
#include "network/passenger.hpp"
#include "network/vertiport.hpp"
#include "vertisim/sdk/charger_model.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"
#include "vertisim/sdk/output_sink.hpp"

namespace vertisim::network {

struct OperationsSpec {
  double boarding_s = 120.0;    // embark, per trip with passengers
  double deboarding_s = 120.0;  // disembark
  double drain_s = 3600.0;      // after the horizon: no new passengers, flights still land
  bool arrivals_first = true;   // FATO queue: aircraft holding at the fix go before departures
};

struct FleetPlacement {
  std::vector<int> aircraft_per_vertiport;  // index = vertiport
  double initial_soc = 1.0;
  // When set: one (vertiport, SoC) per aircraft, in id order, replacing the two above (a plan's
  // starting state; it may be empty).
  struct Aircraft {
    int vertiport = 0;
    double soc = 1.0;
    // > 0: the aircraft is still on a flight or charge that crosses the start of the day (a
    // plan's periodic steady state). It is parked at once if a pad is left after the idle
    // aircraft (earliest arc end first); otherwise it enters the vertiport at this time, taking
    // a pad then, and until then it is airborne to the vertiport for the policy.
    double available_s = 0.0;
  };
  std::optional<std::vector<Aircraft>> aircraft;
};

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
  sdk::NetworkInfo network;  // FATO, pad and charger counts per vertiport
  sdk::AircraftSpec aircraft;
  FleetPlacement fleet;
  OperationsSpec operations;
  double horizon_s = 86400.0;
  std::vector<sdk::PassengerRequest> passengers;
  // Taxi and FATO-separation times: `layouts[v]` for vertiport v when `layouts` has an entry for
  // it, else `layout`.
  VertiportLayout layout;
  std::vector<VertiportLayout> layouts;
  AirspaceSpec airspace;
  // The fleet plan offered to the policy through NetworkView::plan() (may be null).
  std::shared_ptr<const sdk::RunPlan> plan;
};

class DaySimulationTestPeer;  // tests only: breaks invariants to show the audit catches them

class DaySimulation final : private sdk::NetworkView, private sdk::CommandSink {
 public:
  // `dispatch` and `charger` must outlive the simulation; their exceptions propagate as
  // plugin::PluginError naming `dispatch_name` / `charger_name`. Throws std::invalid_argument
  // for an inconsistent network (see Vertiport), more aircraft placed at a vertiport than it has
  // parking pads, a placement longer than the vertiport list, or an empty flight calculator.
  DaySimulation(DayInputs inputs, sdk::DispatchPolicy& dispatch, std::string dispatch_name,
                const sdk::ChargerModel& charger, std::string charger_name,
                FlightCalculator flights, RecordSink* records = nullptr);
  ~DaySimulation() override;

  // The tables whose rows go to the RecordSink, in table-index order.
  static std::vector<sdk::TableSchema> tables();
  enum Table : std::size_t {
    kFlights = 0,     // one row per completed flight (touchdown), energy per phase
    kPassengers = 1,  // one row per delivered passenger
    kCharges = 2,     // one row per finished charge
    kEvents = 3,      // event log: commands, rejections, movements, holds, violations
    kTrajectory = 4,  // aircraft state changes (and flight-phase starts) with position and SoC
  };

  // Runs the day once (a second call throws std::logic_error).
  DayResult run();

 private:
  void run_events();  // the kernel until the horizon and drain; errors name the time
  friend class DaySimulationTestPeer;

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
  const sdk::RunPlan* plan() const override { return inputs_.plan.get(); }

  // CommandSink
  sdk::CommandResult fly(const sdk::FlyCommand& command) override;
  sdk::CommandResult charge(const sdk::ChargeCommand& command) override;
  sdk::WakeupResult wake_at(double time_s) override;

  sdk::CommandResult reject(int aircraft, std::string reason);
  void notify(const sdk::NetworkEvent& event);
  FlightLeg leg(int origin, int destination, int passengers, double departure_s) const;
  double soc_now(const AircraftAgent& a) const;
  double flight_energy_until(const AircraftAgent& a, double t) const;

  // Processes (each runs as a kernel event).
  void set_activity(AircraftAgent& a, Activity activity);
  void passenger_arrives(int passenger);
  void start_taxi_out(int aircraft);
  void request_departure(int aircraft);
  void take_off(int aircraft);
  void leave_fato_after_takeoff(int aircraft);
  void block_fato(int vertiport);
  void reach_fix(int aircraft);
  void pad_assigned(int aircraft);
  void start_landing(int aircraft);
  void touch_down(int aircraft);
  void reach_pad(int aircraft);
  void finish_deboarding(int aircraft);
  void park(int aircraft);
  void enter_network(int aircraft);  // an aircraft of the starting state whose arc ends now
  void start_charging(int aircraft);
  void finish_charging(int aircraft);
  void settle_soc(AircraftAgent& a, double new_soc, const char* where);

  std::deque<int>& queue(int origin, int destination);
  const std::deque<int>& queue(int origin, int destination) const;
  const std::string& port_id(int v) const;

  // Records (only called with records_ set).
  void event_row(const char* type, int aircraft, int vertiport, int other, std::string detail);
  void trace(const AircraftAgent& a, const char* state, double time_s, double lat, double lon,
             double altitude_m, double soc);
  void trace_ground(const AircraftAgent& a);
  void trace_flight_phases(const AircraftAgent& a);
  void flight_row(const AircraftAgent& a);

  AuditResult audit() const;          // audit.cpp
  sdk::RunSummary summarize() const;  // metrics.cpp

  DayInputs inputs_;
  sdk::DispatchPolicy& dispatch_;
  std::string dispatch_name_;
  const sdk::ChargerModel& charger_;
  std::string charger_name_;
  mutable FlightCalculator flights_;
  RecordSink* records_;

  kernel::Simulator sim_;
  std::vector<Vertiport> vertiports_;
  Airspace airspace_;
  std::vector<AircraftAgent> aircraft_;
  std::vector<PassengerAgent> passengers_;
  std::vector<std::deque<int>> queues_;  // [origin * n + destination] -> waiting passenger ids
  std::set<kernel::Tick> pending_wakeups_;
  bool in_wakeup_ = false;
  bool ran_ = false;

  // Counters for the summary and the audit.
  std::uint64_t commands_fly_ = 0;
  std::uint64_t commands_charge_ = 0;
  std::uint64_t rejected_commands_ = 0;
  std::uint64_t flights_started_ = 0;
  std::uint64_t flights_completed_ = 0;
  std::uint64_t repositioning_flights_ = 0;  // commanded with max_passengers = 0
  std::uint64_t empty_flights_ = 0;          // completed with nobody on board
  std::uint64_t passengers_flown_ = 0;       // on completed flights
  std::uint64_t reserve_violations_ = 0;
  std::uint64_t negative_soc_events_ = 0;
  std::uint64_t holds_ = 0;
  std::uint64_t charge_sessions_ = 0;
  std::uint64_t passengers_arrived_ = 0;
  double hold_s_ = 0.0;
  double max_hold_s_ = 0.0;
  std::array<double, kPhases> phase_energy_j_{};
  double hold_energy_j_ = 0.0;
  double delay_energy_j_ = 0.0;
  double flight_energy_j_ = 0.0;  // all of it: phases + holding + airspace delays
  double max_flight_energy_j_ = 0.0;
  double flight_time_s_ = 0.0;  // lift-off to touchdown, summed
  double charged_energy_j_ = 0.0;
  double charge_wait_s_ = 0.0;
  double min_soc_seen_ = 1.0;
};

}  // namespace vertisim::network
