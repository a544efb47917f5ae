#include "@MODEL@.hpp"

#include <string>

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

namespace {

// Aircraft on the ground at `vertiport` or flying there: what its parking pads must hold.
int parked_or_bound(const sdk::NetworkView& view, int vertiport) {
  int count = 0;
  for (int id = 0; id < view.aircraft_count(); ++id) {
    const sdk::AircraftStatus a = view.aircraft(id);
    if (a.vertiport == vertiport || a.destination == vertiport) ++count;
  }
  return count;
}

}  // namespace

vertisim::sdk::ParamSpecList @CLASS@::parameters() {
  using K = vertisim::sdk::ParamKind;
  // name, kind, unit of a plain number, default, range, doc
  static constexpr vertisim::sdk::ParamSpec specs[] = {
      {"max_wait", K::quantity, "min", "5 min", "[0, 1 day]", "longest wait of a trip's first passenger"},
      {"charge_to", K::fraction, "", "1", "[0, 1]", "target SoC of every charge"},
  };
  return vertisim::sdk::param_list(specs);
}

void @CLASS@::configure(const sdk::PluginContext& context) {
  log_ = context.log;
  max_wait_s_ = context.params.quantity("max_wait", "5 min", {0.0, 86400.0});
  charge_to_ = context.params.fraction("charge_to", 1.0);
  if (charge_to_ <= 0.0) context.params.fail("charge_to", "must be greater than zero");
}

void @CLASS@::on_event(const sdk::NetworkEvent&, const sdk::NetworkView& view,
                       sdk::CommandSink& commands) {
  const sdk::AircraftSpec& spec = view.aircraft_spec();
  const int vertiports = static_cast<int>(view.network().vertiports.size());
  for (int id = 0; id < view.aircraft_count(); ++id) {
    const sdk::AircraftStatus aircraft = view.aircraft(id);
    if (aircraft.state != sdk::AircraftState::idle) continue;
    const int here = aircraft.vertiport;

    int destination = -1;  // where the most passengers wait
    int most = 0;
    for (int to = 0; to < vertiports; ++to) {
      const int waiting = to == here ? 0 : view.waiting_passengers(here, to);
      if (waiting > most) destination = to, most = waiting;
    }
    if (destination < 0) continue;  // nobody waits here
    const double since_s = view.longest_waiting_since_s(here, destination);
    if (most < spec.seats && view.now_s() < since_s + max_wait_s_ - 1e-3) {
      commands.wake_at(since_s + max_wait_s_);  // the trip leaves then, full or not
      continue;
    }
    const int passengers = most < spec.seats ? most : spec.seats;
    const sdk::FlightEstimate flight =
        view.estimate_flight(here, destination, passengers, view.now_s());
    if (aircraft.soc - flight.soc_used >= spec.reserve_soc) {
      // An aircraft that finds no pad free at its destination holds at the fix until it has:
      // the trip waits instead.
      if (parked_or_bound(view, destination) >= view.network().vertiports[destination].parking_pads)
        continue;
      const sdk::CommandResult result = commands.fly({id, destination, passengers});
      if (!result) {
        ++rejected_;
        log_.debug("aircraft " + std::to_string(id) + " not flown: " + result.reason);
      }
      continue;
    }
    if (aircraft.soc < charge_to_ && view.free_chargers(here) > 0) {
      const sdk::CommandResult result = commands.charge({id, charge_to_});
      if (!result) {
        ++rejected_;
        log_.debug("aircraft " + std::to_string(id) + " not charged: " + result.reason);
      }
    }
  }
}

std::vector<sdk::Metric> @CLASS@::metrics() const {
  return {{"@MODEL@.rejected_commands", static_cast<double>(rejected_), "1"}};
}

}  // namespace @MODEL@_plugin
