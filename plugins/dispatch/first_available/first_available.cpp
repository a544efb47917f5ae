#include "first_available.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace vertisim::plugins {

struct FirstAvailableDispatch::Round {
  const sdk::NetworkView& view;
  sdk::CommandSink& commands;
  std::vector<sdk::AircraftStatus> idle;  // idle aircraft without a command yet, by id
  std::vector<int> free_chargers;         // per vertiport
  std::vector<int> bound_for;             // aircraft at or flying to each vertiport
};

sdk::ParamSpecList FirstAvailableDispatch::parameters() {
  using K = sdk::ParamKind;
  static constexpr sdk::ParamSpec specs[] = {
      {"charge_to", K::fraction, "", "100 %", "[0, 1]", "target SoC of every charge"},
      {"top_up_below", K::fraction, "", "60 %", "[0, 1]",
       "an idle aircraft below this SoC charges"},
  };
  return sdk::param_list(specs);
}

void FirstAvailableDispatch::configure(const sdk::PluginContext& context) {
  charge_to_ = context.params.fraction("charge_to", 1.0);
  top_up_below_ = context.params.fraction("top_up_below", 0.6);
  if (top_up_below_ > charge_to_) context.params.fail("top_up_below", "must not exceed charge_to");
  log_ = context.log;
}

void FirstAvailableDispatch::on_event(const sdk::NetworkEvent& /*event*/,
                                      const sdk::NetworkView& view, sdk::CommandSink& commands) {
  const int ports = static_cast<int>(view.network().vertiports.size());
  Round round{view, commands, {}, std::vector<int>(ports), std::vector<int>(ports, 0)};
  for (int v = 0; v < ports; ++v) round.free_chargers[v] = view.free_chargers(v);
  for (int id = 0; id < view.aircraft_count(); ++id) {
    const sdk::AircraftStatus a = view.aircraft(id);
    if (a.state == sdk::AircraftState::idle && a.vertiport >= 0 && a.vertiport < ports)
      round.idle.push_back(a);
    const int next = a.destination >= 0 ? a.destination : a.vertiport;
    if (next >= 0 && next < ports) ++round.bound_for[next];
  }
  const int seats = view.aircraft_spec().seats;

  // 1. Serve waiting passengers from their origin.
  std::vector<bool> unserved(ports, false);
  for (int o = 0; o < ports; ++o) {
    for (int d = 0; d < ports; ++d) {
      const int waiting = d == o ? 0 : view.waiting_passengers(o, d);
      if (waiting == 0) continue;
      if (const auto a = fullest_idle_at(round, o)) {
        fly_or_charge(round, *a, d, std::min(waiting, seats));
      } else {
        unserved[o] = true;
      }
    }
  }
  // 2. Reposition where passengers wait and no aircraft is there or on its way: the fullest
  //    idle aircraft of the vertiport with the most idle aircraft flies there empty.
  for (int o = 0; o < ports; ++o) {
    if (!unserved[o] || round.bound_for[o] > 0) continue;
    std::vector<int> idle_at(ports, 0);
    for (const auto& a : round.idle) ++idle_at[a.vertiport];
    idle_at[o] = 0;
    const auto source = std::max_element(idle_at.begin(), idle_at.end()) - idle_at.begin();
    if (idle_at[source] > 0)
      fly_or_charge(round, *fullest_idle_at(round, static_cast<int>(source)), o, 0);
  }
  // 3. Top up the rest (iterating a copy: charge() takes the aircraft out of round.idle).
  for (const sdk::AircraftStatus& a : std::vector(round.idle))
    if (a.soc < top_up_below_) charge(round, a);
}

std::optional<sdk::AircraftStatus> FirstAvailableDispatch::fullest_idle_at(const Round& round,
                                                                           int vertiport) const {
  std::optional<sdk::AircraftStatus> best;
  for (const auto& a : round.idle)
    if (a.vertiport == vertiport && (!best || a.soc > best->soc)) best = a;
  return best;
}

void FirstAvailableDispatch::fly_or_charge(Round& round, const sdk::AircraftStatus& aircraft,
                                           int destination, int passengers) {
  const sdk::FlightEstimate trip =
      round.view.estimate_flight(aircraft.vertiport, destination, passengers, round.view.now_s());
  if (aircraft.soc < trip.soc_used + round.view.aircraft_spec().reserve_soc) {
    charge(round, aircraft);
    return;
  }
  const auto result = round.commands.fly({aircraft.id, destination, passengers});
  if (check(round, aircraft, result, "fly", destination)) ++round.bound_for[destination];
}

void FirstAvailableDispatch::charge(Round& round, const sdk::AircraftStatus& aircraft) {
  if (aircraft.soc >= charge_to_ || round.free_chargers[aircraft.vertiport] == 0) return;
  const auto result = round.commands.charge({aircraft.id, charge_to_});
  if (check(round, aircraft, result, "charge", aircraft.vertiport))
    --round.free_chargers[aircraft.vertiport];
}

// Takes the aircraft out of this round whatever the outcome: a rejected command is not retried
// until the next event.
bool FirstAvailableDispatch::check(Round& round, const sdk::AircraftStatus& aircraft,
                                   const sdk::CommandResult& result, const char* what,
                                   int destination) {
  std::erase_if(round.idle, [&](const auto& a) { return a.id == aircraft.id; });
  if (result) return true;
  ++rejected_;
  if (log_.enabled(sdk::LogLevel::debug)) {
    const auto& ports = round.view.network().vertiports;
    log_.debug(std::string(what) + " of aircraft " + std::to_string(aircraft.id) + " at " +
               ports[aircraft.vertiport].id +
               (destination != aircraft.vertiport ? " to " + ports[destination].id : "") +
               " rejected: " + result.reason);
  }
  return false;
}

}  // namespace vertisim::plugins
