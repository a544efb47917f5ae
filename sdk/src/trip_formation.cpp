#include "vertisim/sdk/trip_formation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vertisim::sdk {

std::vector<FormedTrip> form_trips(const std::vector<PassengerRequest>& requests, int vertiports,
                                   const TripRule& rule, int* skipped) {
  if (rule.seats < 1) throw std::invalid_argument("form_flights: seats must be >= 1");
  if (!std::isfinite(rule.max_wait_s) || rule.max_wait_s < 0.0)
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

  const auto arrival = [&](int id) {
    return requests[static_cast<std::size_t>(id)].arrival_time_s;
  };
  std::vector<FormedTrip> trips;
  for (std::size_t pair = 0; pair < by_pair.size(); ++pair) {
    auto& ids = by_pair[pair];
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return arrival(a) < arrival(b); });
    std::size_t i = 0;
    while (i < ids.size()) {
      FormedTrip f;
      f.origin = static_cast<int>(pair / n);
      f.destination = static_cast<int>(pair % n);
      f.first_arrival_s = arrival(ids[i]);
      const double deadline = rule.deadline_s(f.first_arrival_s);
      std::size_t j = i;
      while (j < ids.size() && !rule.full(static_cast<int>(j - i)) && arrival(ids[j]) <= deadline) {
        f.members.push_back(ids[j]);
        ++j;
      }
      f.passengers = static_cast<int>(j - i);
      f.formed_s = rule.full(f.passengers) ? arrival(ids[j - 1]) : deadline;
      trips.push_back(std::move(f));
      i = j;
    }
  }
  std::stable_sort(trips.begin(), trips.end(), [](const FormedTrip& a, const FormedTrip& b) {
    if (a.formed_s != b.formed_s) return a.formed_s < b.formed_s;
    if (a.origin != b.origin) return a.origin < b.origin;
    return a.destination < b.destination;
  });
  return trips;
}

}  // namespace vertisim::sdk
