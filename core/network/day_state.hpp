#pragma once
// The state of one operating day, shared by the parts of the day simulation:
//
//   DaySimulation (day_simulation.hpp)  the aircraft's day as kernel processes
//   PolicyPort    (policy_port.hpp)     the dispatch policy's view and command sink
//   DayRecorder   (day_recorder.hpp)    every record and trace row
//   summarize()   (metrics.cpp)         the summary metrics
//   audit()       (audit.cpp)           the end-of-run audit
//
// DayState is plain data plus the few questions every part asks the same way (a validated
// flight leg, a charging time, an aircraft's SoC now). DayCounters is what the summary and the
// audit count; only the processes and the port write it.

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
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
  // Energy safety (network/arrival_safety.cpp, docs/architecture.md "Operations that do not
  // run an aircraft empty").
  bool ground_delay = true;  // hold departures on the ground until a pad is in sight
  // Released then anyway (to hold or divert in the air); infinite: held until a pad is in sight.
  double max_ground_delay_s = std::numeric_limits<double>::infinity();
  double min_energy_margin = 0.05;  // SoC above the reserve where a holder declares it
  double diversion_margin = 0.0;    // SoC above the reserve where a holder without pad diverts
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
  // Replay (`planning.replay`, needs `plan`): the day is flown in the plan's own world. A flight
  // commanded in step t is free at its destination by step t + τ_ij^t (its leg is the flight
  // engine's, shortened to fit less the boarding, taxi and deboarding times where it is longer;
  // what the rounding leaves is waited out there, as in the plan) and uses exactly κ_ij^t
  // levels; holding and airspace delays draw no energy (κ covers the flight); a charge session
  // from level x to y asked for in step t ends at the start of step t + d, at level y. A verified
  // plan replayed must then be flown exactly (docs/architecture.md, "Plan replay").
  bool replay = false;
};

// What the summary and the audit count over the day.
struct DayCounters {
  std::uint64_t commands_fly = 0;
  std::uint64_t commands_charge = 0;
  std::uint64_t rejected_commands = 0;
  std::uint64_t flights_started = 0;
  std::uint64_t flights_completed = 0;
  std::uint64_t repositioning_flights = 0;  // commanded with max_passengers = 0
  std::uint64_t empty_flights = 0;          // completed with nobody on board
  std::uint64_t passengers_flown = 0;       // on completed flights
  std::uint64_t reserve_violations = 0;
  std::uint64_t negative_soc_events = 0;  // a bug now: exhaustion is a safety event
  std::uint64_t energy_exhausted = 0;     // aircraft whose battery ran empty in the air
  std::uint64_t landed_empty = 0;         // landings whose hover descent emptied the battery
  double min_landing_soc = 1.0;
  std::uint64_t ground_delays = 0;
  std::uint64_t ground_delay_timeouts = 0;
  double ground_delay_s = 0.0;
  std::uint64_t min_energy_priorities = 0;
  std::uint64_t diversions = 0;
  std::uint64_t diverted_passengers = 0;
  std::uint64_t expected_hold_refusals = 0;
  std::uint64_t holds = 0;
  std::uint64_t charge_sessions = 0;
  std::uint64_t passengers_arrived = 0;
  double hold_s = 0.0;
  double max_hold_s = 0.0;
  std::array<double, kPhases> phase_energy_j{};
  double hold_energy_j = 0.0;
  double delay_energy_j = 0.0;
  double flight_energy_j = 0.0;  // all of it: phases + holding + airspace delays
  double max_flight_energy_j = 0.0;
  double flight_time_s = 0.0;  // lift-off to touchdown, summed
  double charged_energy_j = 0.0;
  double charge_wait_s = 0.0;
  double min_soc_seen = 1.0;
};

struct AuditResult {
  bool passed = true;
  std::vector<std::string> failures;
};

// SoC below which a landing counts as a reserve violation, with this tolerance.
inline constexpr double kSocTolerance = 1e-9;

struct DayState {
  // Throws std::invalid_argument for an inconsistent network (see Vertiport) or an empty flight
  // calculator. The aircraft and passengers are added by DaySimulation.
  DayState(DayInputs inputs, const sdk::ChargerModel& charger, FlightCalculator flights);
  DayState(const DayState&) = delete;
  DayState& operator=(const DayState&) = delete;

  DayInputs inputs;
  const sdk::ChargerModel& charger;
  mutable FlightCalculator flights;

  kernel::Simulator sim;  // before the resources that refer to it
  std::vector<Vertiport> vertiports;
  Airspace airspace;
  std::vector<AircraftAgent> aircraft;  // never reallocated once the day is built
  std::vector<PassengerAgent> passengers;
  std::vector<std::deque<int>> queues;  // [origin * n + destination] -> waiting passenger ids
  // A plan-driven run: the planned departures per (origin, destination, step) not yet flown
  // (PlanningInputs::index), the arrival slots that exempt them from ground delay.
  std::vector<int> plan_slots;
  DayCounters counters;

  double now_s() const { return kernel::to_seconds(sim.now()); }
  int vertiport_count() const { return static_cast<int>(vertiports.size()); }
  int aircraft_count() const { return static_cast<int>(aircraft.size()); }
  AircraftAgent& agent(int id) { return aircraft[static_cast<std::size_t>(id)]; }
  Vertiport& port(int v) { return vertiports[static_cast<std::size_t>(v)]; }
  const sdk::VertiportInfo& info(int v) const {
    return inputs.network.vertiports[static_cast<std::size_t>(v)];
  }
  // The vertiport's id, "" for -1 or an unknown index.
  const std::string& port_id(int v) const;
  std::deque<int>& queue(int origin, int destination) {
    return queues[static_cast<std::size_t>(origin) * vertiports.size() +
                  static_cast<std::size_t>(destination)];
  }
  const std::deque<int>& queue(int origin, int destination) const {
    return queues[static_cast<std::size_t>(origin) * vertiports.size() +
                  static_cast<std::size_t>(destination)];
  }

  // The calculator's leg; throws std::runtime_error for a negative or non-finite one.
  FlightLeg leg(int origin, int destination, int passengers, double departure_s) const;
  // The leg a flight commanded at `command_s` and lifting off at `liftoff_s` flies: leg() at the
  // lift-off time, or in a replay the plan's leg of the command's step.
  FlightLeg flight_leg(int origin, int destination, int passengers, double command_s,
                       double liftoff_s) const;
  // Seconds a charge from `soc_from` to `soc_to` takes: the charger's, or in a replay the plan's
  // session between the levels of the two SoC values — until the end of its planned steps
  // counted from the step of `request_s` when given (NaN: its whole planned length).
  double session_s(double soc_from, double soc_to,
                   double request_s = std::numeric_limits<double>::quiet_NaN()) const;
  bool replaying() const { return inputs.replay && inputs.plan; }
  // The calculator's hold power at the fix (0 without one); throws for a negative or NaN one.
  double hold_power_w(int vertiport, int passengers, double time_s) const;
  double charge_time_s(double soc_from, double soc_to) const;
  // The SoC at the current time, also during a flight (drawn down phase by phase).
  double soc_now(const AircraftAgent& a) const;
  // Energy drawn from lift-off until `t` seconds later, linear within each phase; the airspace
  // delay is flown as part of the cruise.
  static double flight_energy_until(const AircraftAgent& a, double t);
};

// "%.6g", as every detail and error message of the day prints numbers.
std::string fmt_double(double v);

AuditResult audit(const DayState& day);          // audit.cpp
sdk::RunSummary summarize(const DayState& day);  // metrics.cpp

}  // namespace vertisim::network
