#pragma once
// Airspace: en-route separation on one-way routes (docs/flight-model.md: waypoints 1 mile apart
// along the great circle).
//
// Each directed vertiport pair (i, j) is a one-way route of its own (the reverse direction never
// meets it). Its waypoint segments — w_k to w_{k+1}, `waypoint_spacing_m` apart from the origin —
// are capacity-limited resources for cruising aircraft: at most `capacity` aircraft (default 1)
// fly the cruise part of a segment at a time. The terminal areas (hover climb, climb transition,
// climb; descent, descent transition, hover descent) are sequenced by the FATOs instead.
//
// Rule (a follower slows down): a flight enters the cruise part of segment k no earlier than
//   - the time the `capacity`-th aircraft ahead of it in that segment left it,
//   - the time the aircraft just ahead entered it, and late enough not to leave before it
//     (no overtaking on a route),
// and otherwise at its own pace: within a flight, the cruise ground speed is uniform
// (cruise distance / cruise time from the flight engine for its departure time). A flight that
// must wait for segment k flies the previous one (or the end of its climb, for the first cruise
// segment) correspondingly slower; the delays add up to `delay` and the arrival at the approach
// fix moves by as much. The delayed time is flown at the flight's mean cruise power.
//
// Implementation: the segments are reserved for the whole cruise when the aircraft lifts off
// (a 4-D trajectory reservation). Flights on one route lift off in the order they reach cruise
// (the profile fixes the climb), so reserving in lift-off order equals granting each segment in
// arrival order, at O(segments) per flight and without a kernel event per waypoint. A segment
// stays held by its last occupants until they leave it; held() reports them (the audit checks
// they are still on that route).

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "network/flight_model.hpp"

namespace vertisim::network {

struct AirspaceSpec {
  bool enabled = true;
  double waypoint_spacing_m = 1609.344;  // 1 mile
  int capacity = 1;                      // aircraft per waypoint segment at a time
};

class Airspace {
 public:
  // Throws std::invalid_argument for a non-positive spacing or capacity.
  Airspace(int vertiports, const AirspaceSpec& spec);

  // Reserves the cruise segments of a flight of `aircraft` on route origin -> destination whose
  // cruise starts at `cruise_entry_s` (nominal, without delay). Returns the delay in s (>= 0).
  double reserve(int origin, int destination, int aircraft, const FlightLeg& leg,
                 double cruise_entry_s);

  // Calls f(origin, destination, segment, aircraft, leaves_s) for each reservation that ends
  // after `now_s` (the segment is still held).
  void held(double now_s, const std::function<void(int, int, int, int, double)>& f) const;

  std::uint64_t reservations() const { return reservations_; }
  std::uint64_t delayed_flights() const { return delayed_; }
  double total_delay_s() const { return total_delay_s_; }
  double max_delay_s() const { return max_delay_s_; }
  int segments(int origin, int destination) const;

 private:
  struct Piece {
    int segment = 0;        // waypoint segment index on the route
    double length_m = 0.0;  // cruise part of it
    // Last `capacity` occupants, oldest first at `head` (a ring).
    std::vector<double> leaves_s;
    std::vector<int> holders;
    int head = 0;
    int count = 0;
    double last_entry_s = -std::numeric_limits<double>::infinity();
    double last_exit_s = -std::numeric_limits<double>::infinity();
  };
  struct Route {
    bool built = false;
    std::vector<Piece> pieces;
  };
  void build(Route& route, const FlightLeg& leg) const;

  int n_;
  AirspaceSpec spec_;
  std::vector<Route> routes_;  // [origin * n + destination]
  std::uint64_t reservations_ = 0;
  std::uint64_t delayed_ = 0;
  double total_delay_s_ = 0.0;
  double max_delay_s_ = 0.0;
};

}  // namespace vertisim::network
