#pragma once
// A passenger of the day simulation: arrives at its origin (after check-in), waits in the
// waiting room for a trip to its destination, boards, flies, deboards at the destination and
// leaves the simulation.

#include <cmath>
#include <cstdint>

#include "vertisim/sdk/demand_model.hpp"

namespace vertisim::network {

enum class PassengerStatus : std::uint8_t {
  expected,   // not arrived yet (or never: arrival outside the simulated period)
  waiting,    // in the waiting room of its origin
  on_board,   // boarding, on the ground in an aircraft, in the air or deboarding
  delivered,  // left the destination vertiport
};

struct PassengerAgent {
  sdk::PassengerRequest request;
  PassengerStatus status = PassengerStatus::expected;
  double boarded_s = NAN;    // boarding starts (the trip is assigned)
  double departed_s = NAN;   // lift-off
  double landed_s = NAN;     // touchdown at the destination
  double delivered_s = NAN;  // deboarding ends
  int aircraft = -1;
  std::int64_t flight = -1;
};

}  // namespace vertisim::network
