#pragma once
// DaySimulation: one operating period of a vertiport network on the event kernel (paper §IV-A;
// docs/scenario-reference.md has its operations, airspace and planning keys).
//
// Passengers (passenger.hpp) arrive from the demand list, wait at their origin, board, fly and
// deboard. Aircraft (aircraft_agent.hpp) move only on commands of the dispatch policy, which the
// PolicyPort (policy_port.hpp) validates (CommandSink) against the state it exposes read-only
// (NetworkView). An accepted command starts a kernel process (kernel/process.hpp) on the
// vertiports' resources: the flight (boarding, taxi out, the FATO, take-off, the flight to the
// approach fix, holding for a pad and a FATO, landing, taxi in, deboarding) or the charge (a
// charger, then charging to the target). Every record and trace row is the DayRecorder's
// (day_recorder.hpp); the state all of them share is the DayState (day_state.hpp).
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
//           passengers, now).soc_used >= reserve, and also after the hold to expect at the
//           destination (arrival_safety.cpp). It boards min(max_passengers, waiting) of the
//           passengers waiting there for that destination, longest waiting first; the flight
//           may then be held on the ground until the destination has a pad in sight.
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
// Safety (arrival_safety.cpp): ground delay, minimum-energy priority, diversion; a battery that
// runs empty in the air is a recorded event (the aircraft leaves the day), not an error.
//
// Event order at equal times: state changes (kernel priority 0) before policy wakeups (10).
// The policy is called synchronously when passengers arrive, aircraft become idle and charges
// finish. A process started by a command runs its first step inside the command (so the view
// shows it at once); each later step is one kernel event, in the order the callbacks of the
// first day simulation scheduled them (the outputs did not change when the day became processes).
//
// Errors: exceptions of the policy, the charger and the flight calculator propagate; an error
// during the day names the simulation time it happened at (ErrorContext). The models are plain
// SDK interfaces: the app wraps plugin instances so that their exceptions name the plugin.

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "kernel/process.hpp"
#include "network/day_recorder.hpp"
#include "network/day_state.hpp"
#include "network/policy_port.hpp"
#include "vertisim/sdk/charger_model.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"

namespace vertisim::network {

struct DayResult {
  sdk::RunSummary summary;  // metrics
  AuditResult audit;
  std::uint64_t events = 0;
};

// Called inside a catch block for an exception that left the day's kernel, with the text that
// names the simulation time ("at simulation time 4321.500 s (01:12:01.500 after the start): ");
// it must throw: the same error with the text in front, keeping its type. Null: the standard
// types (invalid_argument, logic_error, runtime_error) are rethrown so, anything else as is.
using ErrorContext = void (*)(const std::string& when);

class DaySimulationTestPeer;  // tests only: breaks invariants to show the audit catches them

class DaySimulation final : private PolicyPort::Operations {
 public:
  // `dispatch` and `charger` must outlive the simulation. Throws std::invalid_argument for an
  // inconsistent network (see Vertiport), more aircraft placed at a vertiport than it has
  // parking pads, a placement longer than the vertiport list, or an empty flight calculator.
  DaySimulation(DayInputs inputs, sdk::DispatchPolicy& dispatch, const sdk::ChargerModel& charger,
                FlightCalculator flights, RecordSink* records = nullptr,
                ErrorContext errors = nullptr);
  ~DaySimulation();

  // The tables whose rows go to the RecordSink, in table-index order.
  static std::vector<sdk::TableSchema> tables() { return DayRecorder::tables(); }
  enum Table : std::size_t {
    kFlights = DayRecorder::kFlights,
    kPassengers = DayRecorder::kPassengers,
    kCharges = DayRecorder::kCharges,
    kEvents = DayRecorder::kEvents,
    kTrajectory = DayRecorder::kTrajectory,
  };

  // Runs the day once (a second call throws std::logic_error).
  DayResult run();

 private:
  friend class DaySimulationTestPeer;

  // PolicyPort::Operations: what an accepted command starts.
  void start_flight(int aircraft) override { kernel::start(flight(aircraft)); }
  void start_charge(int aircraft) override { kernel::start(charging(aircraft)); }

  // The processes of the day.
  kernel::Process flight(int aircraft);
  kernel::Process arrival(int aircraft);
  kernel::Process diversion(int aircraft);
  kernel::Process climb_off_fato(int aircraft);
  kernel::Process charging(int aircraft);
  kernel::Process enter_from_previous_day(int aircraft, kernel::Tick at);

  // Their steps.
  void passenger_arrives(int passenger);
  void lift_off(AircraftAgent& a);
  void reach_fix(AircraftAgent& a);
  void start_landing(AircraftAgent& a);
  void end_hold(AircraftAgent& a);
  void touch_down(AircraftAgent& a);
  void deliver_passengers(AircraftAgent& a);
  void park(AircraftAgent& a);
  void block_fato(int vertiport);
  void set_activity(AircraftAgent& a, Activity activity);
  void settle_soc(AircraftAgent& a, double new_soc, const char* where);

  // Operations that keep an aircraft from flying itself empty (arrival_safety.cpp).
  static constexpr double kGroundDelayRecheckS = 10.0;
  static constexpr int kMinEnergyPriority = 0;  // pad queue: minimum-energy holders first
  static constexpr int kPadPriority = 1;
  bool takes_plan_slot(const AircraftAgent& a);
  bool pad_in_sight(int destination, int origin) const;
  bool held_chain_reaches(int from, int to, int hops) const;
  void end_ground_delay(AircraftAgent& a, double since_s, bool at_limit);
  void watch_energy(AircraftAgent& a);
  void declare_min_energy(AircraftAgent& a);
  void consider_diversion(AircraftAgent& a);
  FlightLeg alternate_leg(const AircraftAgent& a, int vertiport) const;
  void exhaust(AircraftAgent& a, double soc, const std::string& where);

  void place_fleet();
  void run_events();  // the kernel until the horizon and drain; errors name the time

  DayState day_;
  DayRecorder recorder_;
  PolicyPort port_;
  ErrorContext errors_;
  bool ran_ = false;
};

}  // namespace vertisim::network
