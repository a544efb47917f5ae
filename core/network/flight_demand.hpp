#pragma once
// Flight demand from passenger demand (paper §V-A, docs/optimizer.md): the flights that form when
// passengers for one destination wait at one vertiport, by the project's one trip-formation rule
// (sdk::TripRule, vertisim/sdk/trip_formation.hpp, which states it) — with an unlimited fleet.
// The optimizer reads its f_ij^t from aggregate_flight_demand(); dispatch.on_demand applies the
// same rule in the simulation (where the fleet is limited and a formed trip may wait for an
// aircraft); both take the wait from the scenario's `planning.max_wait`.

#include <vector>

#include "vertisim/sdk/demand_model.hpp"
#include "vertisim/sdk/trip_formation.hpp"

namespace vertisim::network {

using FormedFlight = sdk::FormedTrip;

// sdk::form_trips with the rule of `seats` and `max_wait_s`: every flight the rule forms, sorted
// by (formed_s, origin, destination). Requests with an unknown vertiport index or origin ==
// destination are skipped (counted in `skipped` when given). Throws std::invalid_argument for
// seats < 1 or a negative / non-finite max_wait_s.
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
