#pragma once
// The trip-formation rule: when passengers waiting at one vertiport for one destination make a
// flight. One rule for the whole project: the planner's flight demand (network::form_flights,
// network::aggregate_flight_demand: f_ij^t of docs/optimizer.md) forms trips from the day's
// whole demand with form_trips(); dispatch.on_demand (and any policy) asks TripRule::due() on
// the host's clock during the day. Its one setting in a scenario is `planning.max_wait`
// (docs/scenario-reference.md); the seats are the aircraft's.
//
// The rule, per (origin, destination), passengers in arrival order:
//   a group opens with the first passenger not yet assigned, at its arrival time t0;
//   the following passengers join while fewer than `seats` are in the group and they arrive no
//   later than t0 + max_wait (an arrival at exactly the deadline joins);
//   the trip forms when the group is full — at the arrival of its `seats`-th passenger — or else
//   at the deadline t0 + max_wait.
// max_wait = 0 makes every passenger (or every set of simultaneous arrivals, up to `seats`) a
// trip of its own. Online (due()), the deadline counts as reached within kTripDueToleranceS of
// it: the host's clock runs in ticks of sdk::kTickS, and a wakeup asked for the deadline runs on
// the tick nearest to it.

#include <vector>

#include "vertisim/sdk/demand_model.hpp"

namespace vertisim::sdk {

inline constexpr double kTripDueToleranceS = 1e-6;

struct TripRule {
  int seats = 4;
  double max_wait_s = 300.0;

  // The latest time a trip whose first passenger arrived at `first_arrival_s` leaves.
  double deadline_s(double first_arrival_s) const { return first_arrival_s + max_wait_s; }
  // `waiting` passengers fill a trip.
  bool full(int waiting) const { return waiting >= seats; }
  // The first passenger, arrived at `first_arrival_s`, has waited max_wait at `now_s`.
  bool deadline_reached(double first_arrival_s, double now_s) const {
    return now_s >= deadline_s(first_arrival_s) - kTripDueToleranceS;
  }
  // A trip of `waiting` passengers (the first arrived at `first_arrival_s`) is due at `now_s`.
  bool due(int waiting, double first_arrival_s, double now_s) const {
    return waiting > 0 && (full(waiting) || deadline_reached(first_arrival_s, now_s));
  }
  // The trips `waiting` passengers need.
  int trips(int waiting) const { return waiting <= 0 ? 0 : (waiting + seats - 1) / seats; }
};

struct FormedTrip {
  int origin = 0;
  int destination = 0;
  double formed_s = 0.0;         // when the trip forms (it may depart then)
  double first_arrival_s = 0.0;  // arrival of its first passenger
  int passengers = 0;
  std::vector<int> members;  // indices into the request list, in arrival order
};

// Every trip the rule forms from `requests` (in any order; equal arrival times keep their list
// order), sorted by (formed_s, origin, destination). Requests with an unknown vertiport index,
// origin == destination or a non-finite arrival are skipped (counted in `skipped` when given).
// Throws std::invalid_argument for seats < 1, a negative or non-finite max_wait_s, or
// vertiports < 1.
std::vector<FormedTrip> form_trips(const std::vector<PassengerRequest>& requests, int vertiports,
                                   const TripRule& rule, int* skipped = nullptr);

}  // namespace vertisim::sdk
