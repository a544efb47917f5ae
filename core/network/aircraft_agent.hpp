#pragma once
// An aircraft of the day simulation: its state machine and what it holds.
//
//   idle ──fly──► boarding ─► [ground_delay] ─► taxi_out ─► departure_queue ─► takeoff ─►
//   flying ─► holding ─► landing ─► taxi_in ─► deboarding ─► idle
//                                         (boarding/deboarding skipped when empty)
//   holding ─► flying (diverted to an alternate) ─► holding ─► landing ...
//   flying / holding ─► out_of_service    (the battery ran empty in the air: it leaves the day)
//   idle ──charge──► charge_queue ─► charging ─► idle
//
//   boarding         on its pad, passengers embark (OperationsSpec::boarding_s)
//   ground_delay     on its pad with its passengers, released when the destination will have a
//                    pad for it (network/arrival_safety.cpp states the rule)
//   taxi_out         pad -> FATO (VertiportLayout::taxi_out_s); keeps its pad
//   departure_queue  at the FATO, waiting for it (behind arrivals by default); keeps its pad
//   takeoff          hover climb on the FATO; the pad is released when the FATO is granted
//   flying           climb transition .. descent transition, with any airspace delay
//   holding          at the destination's approach (hover) fix, waiting for a pad, then a FATO;
//                    draws hold power
//   landing          hover descent onto the FATO (pad already assigned)
//   taxi_in          FATO -> pad (VertiportLayout::taxi_in_s)
//   deboarding       on its pad, passengers disembark (OperationsSpec::deboarding_s)
//   charge_queue     on its pad, waiting for a charger
//   charging         on a pad with a charger, until the target SoC
//   out_of_service   its energy was exhausted airborne: a recorded safety event; it holds
//                    nothing and keeps its passengers (counted on board at the end)

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/resource.hpp"
#include "network/flight_model.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"

namespace vertisim::network {

enum class Activity : std::uint8_t {
  idle,
  charge_queue,
  charging,
  boarding,
  taxi_out,
  departure_queue,
  takeoff,
  flying,
  holding,
  landing,
  taxi_in,
  deboarding,
  ground_delay,
  out_of_service,
};
inline constexpr std::size_t kActivities = 14;

constexpr const char* to_string(Activity a) {
  switch (a) {
    case Activity::idle: return "idle";
    case Activity::charge_queue: return "charge_queue";
    case Activity::charging: return "charging";
    case Activity::boarding: return "boarding";
    case Activity::taxi_out: return "taxi_out";
    case Activity::departure_queue: return "departure_queue";
    case Activity::takeoff: return "takeoff";
    case Activity::flying: return "flying";
    case Activity::holding: return "holding";
    case Activity::landing: return "landing";
    case Activity::taxi_in: return "taxi_in";
    case Activity::deboarding: return "deboarding";
    case Activity::ground_delay: return "ground_delay";
    case Activity::out_of_service: return "out_of_service";
  }
  return "unknown";
}

// What policies see (sdk::AircraftState is coarser).
constexpr sdk::AircraftState sdk_state(Activity a) {
  switch (a) {
    case Activity::idle: return sdk::AircraftState::idle;
    case Activity::charge_queue:
    case Activity::charging: return sdk::AircraftState::charging;
    case Activity::boarding: return sdk::AircraftState::boarding;
    case Activity::ground_delay:
    case Activity::taxi_out:
    case Activity::departure_queue:
    case Activity::takeoff: return sdk::AircraftState::departing;
    case Activity::flying: return sdk::AircraftState::flying;
    case Activity::holding: return sdk::AircraftState::holding;
    case Activity::landing:
    case Activity::taxi_in: return sdk::AircraftState::arriving;
    case Activity::deboarding: return sdk::AircraftState::deboarding;
    case Activity::out_of_service: return sdk::AircraftState::out_of_service;
  }
  return sdk::AircraftState::idle;
}

// On the ground at a vertiport, holding a parking pad.
constexpr bool on_pad(Activity a) {
  return a == Activity::idle || a == Activity::charge_queue || a == Activity::charging ||
         a == Activity::boarding || a == Activity::ground_delay || a == Activity::taxi_out ||
         a == Activity::departure_queue || a == Activity::taxi_in || a == Activity::deboarding;
}

// Which kernel request an aircraft waits for, if any.
enum class Waiting : std::uint8_t { none, pad, fato, charger };

struct AircraftAgent {
  int id = 0;
  Activity activity = Activity::idle;
  int vertiport = -1;         // where it is on the ground or on a FATO; -1 while airborne
  int origin = -1;            // of the flight in progress
  int destination = -1;       // of the flight in progress; -1 when none
  double soc = 1.0;           // settled SoC (during a flight: at the last phase boundary settled)
  std::vector<int> on_board;  // passenger ids

  // Resources held (vertiport index, -1 none) and the request waited for.
  int pad_at = -1;
  int fato_at = -1;
  int charger_at = -1;
  Waiting waiting = Waiting::none;
  kernel::RequestId pad_request;  // the pad (then FATO) request of an arrival, while it waits
  kernel::RequestId fato_request;

  // Flight in progress.
  std::int64_t flight = 0;  // number of this aircraft's current/last flight in the flights table
  bool repositioning = false;
  double command_s = 0.0;
  FlightLeg leg;
  double liftoff_s = 0.0;
  double airspace_delay_s = 0.0;
  double delay_energy_j = 0.0;
  double fix_s = 0.0;
  double landing_s = 0.0;
  double soc_liftoff = 0.0;
  double soc_fix = 0.0;
  double hold_power_w = -1.0;  // < 0: not asked yet for this hold
  double hold_energy_j = 0.0;
  // The arrival's energy safety (network/arrival_safety.cpp).
  bool energy_watched = false;  // its minimum-energy, diversion and exhaustion times are set
  bool min_energy = false;      // declared minimum energy: priority for a pad and the FATO
  bool diverted = false;        // this flight went on to an alternate
  int diverted_from = -1;

  // Charge in progress.
  double charge_target = 1.0;
  double charge_request_s = 0.0;
  double charge_start_s = 0.0;

  // Time per activity, for utilisation.
  std::array<double, kActivities> time_s{};
  double since_s = 0.0;
};

}  // namespace vertisim::network
