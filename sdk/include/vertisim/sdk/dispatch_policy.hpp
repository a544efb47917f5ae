#pragma once
// DispatchPolicy: decides which aircraft flies where and when, and when it charges.
//
// A policy never touches the simulation directly. On every network event the host hands it a
// read-only NetworkView and a CommandSink; commands are validated by the host (aircraft exists,
// is idle at the right vertiport, has the energy for the flight and the hold to expect at the
// destination plus reserve, ...). A rejected command returns its reason, is logged and counted,
// and the run goes on. An accepted flight may wait on the ground (state departing) until its
// destination has a pad in sight; an aircraft whose battery ran empty in the air is
// out_of_service for the rest of the day (docs/architecture.md §5.5).
//
// Time. Every time a policy sees or gives is in seconds (a double) since the start of the
// simulated period (ScenarioInfo::start_unix_s is time 0). The host's clock advances in ticks of
// kTickS = 1 ms: NetworkEvent::time_s equals NetworkView::now_s() and is always a whole number of
// ticks, and no time passes during one on_event call. A passenger arrives at its requested time
// rounded to the nearest tick, which is what longest_waiting_since_s() returns (demand() keeps
// the times as the demand model generated them). Durations (estimate_flight, charge_time_s) are
// the models' unrounded seconds; the host rounds each timed step it simulates to the nearest tick.
// Other units: SoC as a fraction of capacity, energy in J, masses in kg (the SDK's SI).
//
// Commands take effect at once: when fly() or charge() returns accepted, the view already shows
// it within the same on_event call — the aircraft boarding (passengers on board) or departing
// (none), its passengers gone from waiting_passengers(), its destination set; for a charge, the
// aircraft charging and, if a charger was free, one free charger less. A refused command changes
// nothing.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "vertisim/sdk/aircraft_model.hpp"
#include "vertisim/sdk/demand_model.hpp"
#include "vertisim/sdk/fleet_planner.hpp"
#include "vertisim/sdk/network.hpp"
#include "vertisim/sdk/output_sink.hpp"
#include "vertisim/sdk/plugin.hpp"

namespace vertisim::sdk {

// The host's time resolution, in seconds: every event time is a whole number of these.
inline constexpr double kTickS = 0.001;

enum class AircraftState : std::uint8_t {
  idle,  // parked at a vertiport, available
  // A charge was accepted: waiting for a charger (FIFO) or charging, at `vertiport`. The view
  // does not tell the two apart (free_chargers() == 0 means others may queue); soc stays the SoC
  // at the charge command until charge_finished, when it is the target.
  charging,
  boarding,
  departing,  // taxi out, waiting for and using the FATO
  flying,
  holding,   // at the approach fix, waiting for the FATO
  arriving,  // landing and taxi in
  deboarding,
  // Its battery ran empty in the air (a recorded safety event): it takes no more part in the
  // day and accepts no command.
  out_of_service,
};

constexpr const char* to_string(AircraftState state) {
  switch (state) {
    case AircraftState::idle: return "idle";
    case AircraftState::charging: return "charging";
    case AircraftState::boarding: return "boarding";
    case AircraftState::departing: return "departing";
    case AircraftState::flying: return "flying";
    case AircraftState::holding: return "holding";
    case AircraftState::arriving: return "arriving";
    case AircraftState::deboarding: return "deboarding";
    case AircraftState::out_of_service: return "out_of_service";
  }
  return "unknown";
}

struct AircraftStatus {
  int id = -1;
  AircraftState state = AircraftState::idle;
  int vertiport = -1;    // where it is, -1 while airborne
  int destination = -1;  // where it is flying to, -1 when none
  double soc = 0.0;      // state of charge, fraction of capacity
  int passengers = 0;
};

struct FlightEstimate {
  double duration_s = 0.0;  // gate to gate: departure to arrival at the destination pad
  double energy_j = 0.0;    // battery energy the flight uses
  double soc_used = 0.0;    // energy_j as a fraction of capacity
};

class NetworkView {
 public:
  virtual ~NetworkView() = default;
  virtual double now_s() const = 0;
  virtual const NetworkInfo& network() const = 0;
  virtual const AircraftSpec& aircraft_spec() const = 0;
  virtual int aircraft_count() const = 0;
  virtual AircraftStatus aircraft(int id) const = 0;
  // Passengers waiting at `origin` for `destination`, and the arrival time of the one who has
  // waited longest (NaN when none waits).
  virtual int waiting_passengers(int origin, int destination) const = 0;
  virtual double longest_waiting_since_s(int origin, int destination) const = 0;
  // Time and energy of a flight departing at `departure_s` (wind of that time) with that load.
  virtual FlightEstimate estimate_flight(int origin, int destination, int passengers,
                                         double departure_s) const = 0;
  virtual int free_chargers(int vertiport) const = 0;
  // Charging time between two SoC values with the scenario's charger model.
  virtual double charge_time_s(double soc_from, double soc_to) const = 0;
  // The whole day's passenger requests, as an offline planner would know them.
  virtual const std::vector<PassengerRequest>& demand() const = 0;
  // The fleet plan of this run when the policy asked for one (DispatchPolicy::needs_plan()),
  // else null. The host placed the fleet as the plan's state at step 0.
  virtual const RunPlan* plan() const { return nullptr; }
};

// Fly `aircraft` from where it is to `destination`, boarding up to `max_passengers` of those
// waiting there for that destination (0: a repositioning flight).
struct FlyCommand {
  int aircraft = -1;
  int destination = -1;
  int max_passengers = 0;
};

// Charge `aircraft` at its vertiport until `target_soc` (queues if every charger is busy).
struct ChargeCommand {
  int aircraft = -1;
  double target_soc = 1.0;
};

struct CommandResult {
  bool accepted = false;
  std::string reason;  // why it was rejected
  explicit operator bool() const { return accepted; }
};

// What wake_at() did: the time (s) the wakeup event will run at, a whole number of ticks, or
// accepted = false with the reason (time_s NaN).
struct WakeupResult {
  bool accepted = false;
  double time_s = std::numeric_limits<double>::quiet_NaN();
  std::string reason;  // why it was rejected
  explicit operator bool() const { return accepted; }
};

class CommandSink {
 public:
  virtual ~CommandSink() = default;
  virtual CommandResult fly(const FlyCommand& command) = 0;
  virtual CommandResult charge(const ChargeCommand& command) = 0;
  // Ask for a `wakeup` event at time_s (e.g. when the oldest passenger reaches the maximum wait).
  // The time is rounded to the nearest tick (so the wakeup may come up to kTickS / 2 before the
  // time asked: compare times with that tolerance). A time at or before now is never lost:
  //  - from a passenger_arrived, aircraft_idle, charge_finished or start event, the wakeup runs
  //    now, in this tick, after every state change of this tick;
  //  - from inside a wakeup, it runs at the next tick (now + kTickS), because a wakeup that asks
  //    for its own tick again would keep the clock from advancing.
  // Requests for the same tick share one wakeup event. The result is the time the wakeup runs at
  // (a time after the end of the run is accepted and never comes); only a non-finite time is
  // refused (and counted with the rejected commands).
  virtual WakeupResult wake_at(double time_s) = 0;
};

enum class NetworkEventType : std::uint8_t {
  start,              // time 0, before anything happened
  passenger_arrived,  // vertiport, destination set
  aircraft_idle,      // aircraft (and vertiport) set: it landed and deboarded, or stopped charging
  charge_finished,    // aircraft reached its charge target; it is idle again
  wakeup,             // a time requested with wake_at
};

struct NetworkEvent {
  NetworkEventType type = NetworkEventType::start;
  double time_s = 0.0;
  int aircraft = -1;
  int vertiport = -1;
  int destination = -1;
};

class VERTISIM_SDK_EXPORT DispatchPolicy : public Plugin {
 public:
  static constexpr PluginKind kind = PluginKind::dispatch;
  virtual void on_event(const NetworkEvent& event, const NetworkView& view,
                        CommandSink& commands) = 0;
  // True: the host solves (or loads) a fleet plan before the run, sizes and places the fleet
  // by it and offers it through NetworkView::plan().
  virtual bool needs_plan() const { return false; }
  // The policy's own figures, appended to the run summary after the run
  // ("plan.flight_delay_s.p95").
  virtual std::vector<Metric> metrics() const { return {}; }
};

}  // namespace vertisim::sdk
