#pragma once
// Flight demand from passenger demand (paper §V-A, docs/optimizer.md): the flights that form when
// passengers for one destination wait at one vertiport and a flight leaves as soon as `seats` of
// them wait or the first of them has waited `max_wait_s` — with an unlimited fleet. The optimizer
// reads its f_ij^t from aggregate_flight_demand(); dispatch.on_demand applies the same rule in
// the simulation (where the fleet is limited and a formed trip may wait for an aircraft).
//
// The rule, per (origin, destination), passengers in arrival order:
//   a group opens with the first passenger not yet assigned, at its arrival time t0;
//   the following passengers join while fewer than `seats` are in the group and they arrive no
//   later than t0 + max_wait_s (an arrival at exactly the deadline joins);
//   the flight forms when the group is full — at the arrival of its `seats`-th passenger — or
//   else at the deadline t0 + max_wait_s.
// max_wait_s = 0 makes every passenger (or every set of simultaneous arrivals, up to `seats`) a
// flight of its own.

#include <vector>

#include "vertisim/sdk/demand_model.hpp"

namespace vertisim::network {

struct FormedFlight {
  int origin = 0;
  int destination = 0;
  double formed_s = 0.0;         // when the flight forms (it may depart then)
  double first_arrival_s = 0.0;  // arrival of its first passenger
  int passengers = 0;
  std::vector<int> members;  // indices into the request list, in arrival order
};

// Every flight the rule forms, sorted by (formed_s, origin, destination). Requests with an
// unknown vertiport index or origin == destination are skipped (counted in `skipped` when given).
// Throws std::invalid_argument for seats < 1 or a negative / non-finite max_wait_s.
std::vector<FormedFlight> form_flights(const std::vector<sdk::PassengerRequest>& requests,
                                       int vertiports, int seats, double max_wait_s,
                                       int* skipped = nullptr);

// f_ij^t: number of flights that can board at the start of step t, i.e. formed in
// ((t - 1) · step_s, t · step_s] (t = ceil(formed_s / step_s)), flattened as
// (i * vertiports + j) * steps + t (sdk::PlanningInputs::index). Rounding up keeps the plan
// honest: a planned departure never leaves before its passengers are there. A flight formed
// after the start of the last step (or after the end of the day, as the maximum wait allows)
// counts in step t mod steps of the periodic day: the next day's first departures carry it.
// Requests arriving outside [0, steps * step_s) are ignored. Throws std::invalid_argument for
// vertiports < 1, steps < 1, step_s <= 0 and the form_flights() errors.
std::vector<int> aggregate_flight_demand(const std::vector<sdk::PassengerRequest>& requests,
                                         int vertiports, int steps, double step_s, int seats,
                                         double max_wait_s);

// The same, also returning the formed flights counted (members index `requests`; formed_s is the
// real formation time, also for the flights counted in step 0 of the next day).
std::vector<int> aggregate_flight_demand(const std::vector<sdk::PassengerRequest>& requests,
                                         int vertiports, int steps, double step_s, int seats,
                                         double max_wait_s, std::vector<FormedFlight>& flights);

}  // namespace vertisim::network
