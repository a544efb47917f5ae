#include "network/flight_demand.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace vertisim::network {

std::vector<FormedFlight> form_flights(const std::vector<sdk::PassengerRequest>& requests,
                                       int vertiports, int seats, double max_wait_s, int* skipped) {
  if (seats < 1) throw std::invalid_argument("form_flights: seats must be >= 1");
  if (!std::isfinite(max_wait_s) || max_wait_s < 0.0)
    throw std::invalid_argument("form_flights: max_wait must be a finite time >= 0");
  if (vertiports < 1) throw std::invalid_argument("form_flights: vertiports must be >= 1");
  const auto n = static_cast<std::size_t>(vertiports);
  // Request indices per (origin, destination), in arrival order (stable for equal times).
  std::vector<std::vector<int>> by_pair(n * n);
  int bad = 0;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto& r = requests[i];
    if (r.origin < 0 || r.origin >= vertiports || r.destination < 0 ||
        r.destination >= vertiports || r.origin == r.destination ||
        !std::isfinite(r.arrival_time_s)) {
      ++bad;
      continue;
    }
    by_pair[static_cast<std::size_t>(r.origin) * n + static_cast<std::size_t>(r.destination)]
        .push_back(static_cast<int>(i));
  }
  if (skipped) *skipped = bad;

  std::vector<FormedFlight> flights;
  for (std::size_t pair = 0; pair < by_pair.size(); ++pair) {
    auto& ids = by_pair[pair];
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) {
      return requests[static_cast<std::size_t>(a)].arrival_time_s <
             requests[static_cast<std::size_t>(b)].arrival_time_s;
    });
    std::size_t i = 0;
    while (i < ids.size()) {
      FormedFlight f;
      f.origin = static_cast<int>(pair / n);
      f.destination = static_cast<int>(pair % n);
      f.first_arrival_s = requests[static_cast<std::size_t>(ids[i])].arrival_time_s;
      const double deadline = f.first_arrival_s + max_wait_s;
      std::size_t j = i;
      while (j < ids.size() && static_cast<int>(j - i) < seats &&
             requests[static_cast<std::size_t>(ids[j])].arrival_time_s <= deadline) {
        f.members.push_back(ids[j]);
        ++j;
      }
      f.passengers = static_cast<int>(j - i);
      f.formed_s = f.passengers == seats
                       ? requests[static_cast<std::size_t>(ids[j - 1])].arrival_time_s
                       : deadline;
      flights.push_back(std::move(f));
      i = j;
    }
  }
  std::stable_sort(flights.begin(), flights.end(),
                   [](const FormedFlight& a, const FormedFlight& b) {
                     if (a.formed_s != b.formed_s) return a.formed_s < b.formed_s;
                     if (a.origin != b.origin) return a.origin < b.origin;
                     return a.destination < b.destination;
                   });
  return flights;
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
