#pragma once
// dispatch.on_demand: the paper's on-demand heuristic (§IV-A), acting only through the
// host-validated commands. Its trip rule is the project's one, sdk::TripRule
// (vertisim/sdk/trip_formation.hpp), which the planner's flight demand applies too.
//
// Trips. Passengers waiting at origin o for destination d form a trip when `seats` of them wait
// or the first of them has waited `max_wait` (sdk::TripRule::due; a wake_at() is requested for
// the moment the oldest reaches the maximum, so the trip leaves on time even if nothing else
// happens). For a due trip, in this order:
//   1. Fly: the idle aircraft at o whose SoC covers the flight with that load plus the reserve
//      (and `energy_margin`) flies it, boarding up to `seats` passengers; among several, the one
//      with the most charge (then the lowest id). An aircraft is never sent where no parking
//      pad is left for it (pads minus aircraft staying there or bound there): then, if
//      `reposition`, an idle aircraft parked at d that can make the flight flies to o first
//      (taking along whoever waits at d for o) to make room; otherwise the trip waits.
//   2. Wait for one getting ready: an aircraft charging (or queued for a charger) at o, or one
//      bound for o, not yet counted for another trip of this round, is counted for this trip.
//   3. Charge first: an idle aircraft at o that lacks the energy charges to `charge_to` (queueing
//      when every charger is busy).
//   4. Reposition (if `reposition`): from the vertiport with the most aircraft to spare — idle
//      aircraft ready for the flight to o, minus the trips due there — the one with the most
//      charge flies to o, taking along any passengers waiting there for o (up to `seats`;
//      empty otherwise), provided o has a parking pad left for it.
//   Trips of one (o, d) are served in turn while due ones remain (a backlog leaves at once).
// Charging (on start, aircraft_idle and charge_finished events). After the trips, every idle
// aircraft that is not ready — its SoC does not cover a
// full load to the farthest destination plus the reserve, re-evaluated every 10 minutes of
// simulated time — charges to `charge_to` (queueing if need be); a ready one below `top_up_below`
// tops up opportunistically, only where a charger is free and at least `keep_ready` other ready
// aircraft stay idle at that vertiport. A charge cannot be interrupted (the SDK has no command for
// it), which is why top-ups keep aircraft in reserve. Each aircraft gets at most one command per
// event; a rejected command is counted, logged at debug level and not retried before the next
// event.
//
// Parameters:
//   max_wait:      the host sets it to the scenario's planning.max_wait (default 5 min), the one
//                  trip-formation wait of the scenario; giving it here is a deprecated alias of
//                  planning.max_wait (plain number: min)
//   charge_to:     100 %   target SoC of every charge
//   top_up_below:  60 %    ready idle aircraft below this SoC top up
//   keep_ready:    1       ready idle aircraft a top-up leaves at its vertiport
//   reposition:    true    reposition aircraft to vertiports that have none for a due trip
//   energy_margin: 0 %     SoC kept above flight + reserve when choosing an aircraft

#include <cstdint>
#include <vector>

#include "vertisim/sdk/dispatch_policy.hpp"
#include "vertisim/sdk/trip_formation.hpp"

namespace vertisim::plugins {

struct OnDemandParams {
  double max_wait_s = 300.0;
  double charge_to = 1.0;
  double top_up_below = 0.6;
  int keep_ready = 1;
  bool reposition = true;
  double energy_margin = 0.0;
};

class OnDemandDispatch final : public sdk::DispatchPolicy {
 public:
  // The declared parameters (`vertisim plugins --describe`).
  static sdk::ParamSpecList parameters();
  OnDemandDispatch() = default;
  explicit OnDemandDispatch(const OnDemandParams& params) : p_(params) {}

  void configure(const sdk::PluginContext& context) override;
  void on_event(const sdk::NetworkEvent& event, const sdk::NetworkView& view,
                sdk::CommandSink& commands) override;

  const OnDemandParams& params() const { return p_; }
  // Counts of commands this policy had accepted / rejected.
  std::int64_t trips() const { return trips_; }
  std::int64_t repositionings() const { return repositionings_; }
  std::int64_t charges() const { return charges_; }
  std::int64_t top_ups() const { return top_ups_; }
  std::int64_t rejected_commands() const { return rejected_; }

 private:
  struct Round;
  double need(Round& r, int origin, int destination, int passengers);
  double full_need(Round& r, int vertiport);
  bool serve_trip(Round& r, int origin, int destination);
  bool reposition_to(Round& r, int origin);
  bool make_room(Round& r, int full, int to);
  bool command_fly(Round& r, int aircraft, int destination, int max_passengers);
  bool command_charge(Round& r, int aircraft);
  void charge_idle(Round& r);
  void rejected(const Round& r, const char* what, int aircraft, const sdk::CommandResult& result);

  OnDemandParams p_;
  sdk::Log log_;
  std::vector<double> wake_requested_;  // per (origin, destination): last wake_at time asked
  // Per-minute cache of the SoC a flight uses: [(o * n + d) * (seats + 1) + passengers].
  std::vector<double> need_cache_;
  std::vector<std::int64_t> need_minute_;
  std::vector<double> full_need_cache_;
  std::vector<std::int64_t> full_need_minute_;
  std::int64_t trips_ = 0;
  std::int64_t repositionings_ = 0;
  std::int64_t charges_ = 0;
  std::int64_t top_ups_ = 0;
  std::int64_t rejected_ = 0;
};

}  // namespace vertisim::plugins
