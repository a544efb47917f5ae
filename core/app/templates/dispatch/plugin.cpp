#include "@MODEL@.hpp"

#include <string>

namespace @MODEL@_plugin {

namespace sdk = vertisim::sdk;

void @CLASS@::configure(const sdk::PluginContext& context) {
  log_ = context.log;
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
    if (destination >= 0) {
      const int passengers = most < spec.seats ? most : spec.seats;
      const sdk::FlightEstimate flight =
          view.estimate_flight(here, destination, passengers, view.now_s());
      if (aircraft.soc - flight.soc_used >= spec.reserve_soc) {
        const sdk::CommandResult result = commands.fly({id, destination, passengers});
        if (!result) {
          ++rejected_;
          log_.debug("aircraft " + std::to_string(id) + " not flown: " + result.reason);
        }
        continue;
      }
    }
    if (destination >= 0 && aircraft.soc < charge_to_ && view.free_chargers(here) > 0) {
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
