#include "network/flight_demand.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace vertisim::network {

std::vector<FormedFlight> form_flights(const std::vector<sdk::PassengerRequest>& requests,
                                       int vertiports, int seats, double max_wait_s, int* skipped) {
  return sdk::form_trips(requests, vertiports, sdk::TripRule{seats, max_wait_s}, skipped);
}

std::vector<int> aggregate_flight_demand(const std::vector<sdk::PassengerRequest>& requests,
                                         int vertiports, int steps, double step_s, int seats,
                                         double max_wait_s, std::vector<FormedFlight>& flights) {
  if (vertiports < 1)
    throw std::invalid_argument("aggregate_flight_demand: vertiports must be >= 1");
  if (steps < 1) throw std::invalid_argument("aggregate_flight_demand: steps must be >= 1");
  if (!(step_s > 0.0) || !std::isfinite(step_s))
    throw std::invalid_argument("aggregate_flight_demand: step_s must be positive");
  const double day = steps * step_s;
  std::vector<sdk::PassengerRequest> in_day;
  std::vector<int> original;  // index in `requests` of each in_day entry
  in_day.reserve(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const double t = requests[i].arrival_time_s;
    if (t >= 0.0 && t < day) {
      in_day.push_back(requests[i]);
      original.push_back(static_cast<int>(i));
    }
  }
  flights = form_flights(in_day, vertiports, seats, max_wait_s);
  const auto n = static_cast<std::size_t>(vertiports);
  std::vector<int> demand(n * n * static_cast<std::size_t>(steps), 0);
  for (auto& f : flights) {
    for (int& m : f.members) m = original[static_cast<std::size_t>(m)];
    // The first step that starts at or after the flight is formed: the plan boards at the
    // start of a step, and every passenger of the flight is there by then. A flight formed in
    // the last step or later goes to the periodic day's next steps (the next day's first).
    auto t = static_cast<long long>(std::ceil(f.formed_s / step_s - 1e-9));
    if (t >= steps) t %= steps;
    ++demand[(static_cast<std::size_t>(f.origin) * n + static_cast<std::size_t>(f.destination)) *
                 static_cast<std::size_t>(steps) +
             static_cast<std::size_t>(t)];
  }
  return demand;
}

std::vector<int> aggregate_flight_demand(const std::vector<sdk::PassengerRequest>& requests,
                                         int vertiports, int steps, double step_s, int seats,
                                         double max_wait_s) {
  std::vector<FormedFlight> flights;
  return aggregate_flight_demand(requests, vertiports, steps, step_s, seats, max_wait_s, flights);
}

}  // namespace vertisim::network
