// The summary metrics of DaySimulation (paper §IV-A: aircraft utilisation, occupancy, vertiport
// throughput and resource usage, energy per flight phase, repositioning flights, passenger
// waiting and trip times).

#include "network/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "network/day_state.hpp"
#include "vertisim/sdk/statistics.hpp"

namespace vertisim::network {

SampleStats sample_stats(std::vector<double> v) {
  SampleStats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.count = v.size();
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  s.p50 = sdk::quantile_of_sorted(v, 0.5);
  s.p95 = sdk::quantile_of_sorted(v, 0.95);
  s.max = v.back();
  return s;
}

sdk::RunSummary summarize(const DayState& day) {
  const DayCounters& count = day.counters;
  sdk::RunSummary s;
  auto metric = [&](std::string name, double value, std::string unit) {
    s.metrics.push_back({std::move(name), value, std::move(unit)});
  };
  auto stats = [&](const std::string& name, std::vector<double> values, const char* unit) {
    const SampleStats st = sample_stats(std::move(values));
    metric(name + ".mean", st.mean, unit);
    metric(name + ".p50", st.p50, unit);
    metric(name + ".p95", st.p95, unit);
    metric(name + ".max", st.max, unit);
  };
  const double kwh = 3.6e6;
  const double end_s = day.now_s();

  // Passengers.
  std::vector<double> waits, trips, flights, boarding;
  std::size_t waiting_end = 0, on_board_end = 0, outside = 0;
  for (const auto& p : day.passengers) {
    switch (p.status) {
      case PassengerStatus::expected: ++outside; break;
      case PassengerStatus::waiting: ++waiting_end; break;
      case PassengerStatus::on_board: ++on_board_end; break;
      case PassengerStatus::delivered:
        waits.push_back(p.boarded_s - p.request.arrival_time_s);
        trips.push_back(p.delivered_s - p.request.arrival_time_s);
        flights.push_back(p.landed_s - p.departed_s);
        boarding.push_back(p.departed_s - p.boarded_s);
        break;
    }
  }
  const auto delivered = static_cast<double>(waits.size());
  metric("passengers.arrived", static_cast<double>(count.passengers_arrived), "1");
  metric("passengers.delivered", delivered, "1");
  metric("passengers.unserved", static_cast<double>(waiting_end + on_board_end), "1");
  metric("passengers.waiting_at_end", static_cast<double>(waiting_end), "1");
  metric("passengers.on_board_at_end", static_cast<double>(on_board_end), "1");
  metric("passengers.outside_horizon", static_cast<double>(outside), "1");
  stats("passengers.wait_s", waits, "s");
  stats("passengers.trip_s", trips, "s");
  metric("passengers.boarding_to_liftoff_s.mean", sample_stats(boarding).mean, "s");
  metric("passengers.flight_s.mean", sample_stats(flights).mean, "s");

  // Flights.
  const auto completed = static_cast<double>(count.flights_completed);
  const int seats = day.inputs.aircraft.seats;
  metric("fleet.size", static_cast<double>(day.aircraft.size()), "1");
  metric("flights.flown", completed, "1");
  metric("flights.started", static_cast<double>(count.flights_started), "1");
  metric("flights.in_progress_at_end",
         static_cast<double>(count.flights_started - count.flights_completed), "1");
  metric("flights.repositioning", static_cast<double>(count.repositioning_flights), "1");
  metric("flights.empty", static_cast<double>(count.empty_flights), "1");
  metric("flights.mean_passengers",
         completed > 0 ? static_cast<double>(count.passengers_flown) / completed : 0.0, "1");
  metric("flights.load_factor",
         completed > 0 && seats > 0
             ? static_cast<double>(count.passengers_flown) / (completed * seats)
             : 0.0,
         "1");
  metric("flights.mean_duration_s", completed > 0 ? count.flight_time_s / completed : 0.0, "s");

  // Energy.
  metric("energy.flight_kwh", count.flight_energy_j / kwh, "kWh");
  metric("energy.per_flight_kwh.mean",
         completed > 0 ? count.flight_energy_j / kwh / completed : 0.0, "kWh");
  metric("energy.per_flight_kwh.max", count.max_flight_energy_j / kwh, "kWh");
  for (std::size_t k = 0; k < kPhases; ++k) {
    metric(std::string("energy.phase.") + sdk::to_string(flight::kProfilePhases[k]) + "_kwh",
           count.phase_energy_j[k] / kwh, "kWh");
  }
  metric("energy.phase.hold_kwh", count.hold_energy_j / kwh, "kWh");
  metric("energy.phase.airspace_delay_kwh", count.delay_energy_j / kwh, "kWh");
  metric("energy.charged_kwh", count.charged_energy_j / kwh, "kWh");
  metric("charging.sessions", static_cast<double>(count.charge_sessions), "1");
  metric("charging.mean_wait_s",
         count.charge_sessions > 0
             ? count.charge_wait_s / static_cast<double>(count.charge_sessions)
             : 0.0,
         "s");

  // Holding and airspace.
  metric("holding.count", static_cast<double>(count.holds), "1");
  metric("holding.total_s", count.hold_s, "s");
  metric("holding.mean_s", count.holds > 0 ? count.hold_s / static_cast<double>(count.holds) : 0.0,
         "s");
  metric("holding.max_s", count.max_hold_s, "s");
  metric("airspace.delayed_flights", static_cast<double>(day.airspace.delayed_flights()), "1");
  metric("airspace.total_delay_s", day.airspace.total_delay_s(), "s");
  metric("airspace.max_delay_s", day.airspace.max_delay_s(), "s");

  // Aircraft.
  metric("aircraft.min_soc", count.min_soc_seen, "1");
  metric("aircraft.reserve_violations", static_cast<double>(count.reserve_violations), "1");
  metric("aircraft.soc_below_zero", static_cast<double>(count.negative_soc_events), "1");

  // Safety and the operations that keep an aircraft from flying itself empty.
  const auto n = [](std::uint64_t v) { return static_cast<double>(v); };
  metric("safety.energy_exhausted", n(count.energy_exhausted), "1");
  metric("safety.landed_empty", n(count.landed_empty), "1");
  metric("safety.reserve_intrusions", n(count.reserve_violations), "1");
  metric("safety.min_landing_soc", count.min_landing_soc, "1");
  metric("operations.ground_delays", n(count.ground_delays), "1");
  metric("operations.ground_delay_s", count.ground_delay_s, "s");
  metric("operations.ground_delays_released_at_limit", n(count.ground_delay_timeouts), "1");
  metric("operations.min_energy_priorities", n(count.min_energy_priorities), "1");
  metric("operations.diversions", n(count.diversions), "1");
  metric("operations.diverted_passengers", n(count.diverted_passengers), "1");
  metric("operations.expected_hold_refusals", n(count.expected_hold_refusals), "1");
  std::array<double, kActivities> total{};
  for (const auto& a : day.aircraft) {
    for (std::size_t k = 0; k < kActivities; ++k) total[k] += a.time_s[k];
  }
  const double fleet_time = end_s * static_cast<double>(day.aircraft.size());
  const auto share = [&](Activity x) {
    return fleet_time > 0 ? total[static_cast<std::size_t>(x)] / fleet_time : 0.0;
  };
  metric("aircraft.utilization",
         share(Activity::takeoff) + share(Activity::flying) + share(Activity::holding) +
             share(Activity::landing),
         "1");
  for (std::size_t k = 0; k < kActivities; ++k) {
    metric(std::string("aircraft.share.") + to_string(static_cast<Activity>(k)),
           share(static_cast<Activity>(k)), "1");
  }

  // Dispatch.
  metric("dispatch.commands.fly", static_cast<double>(count.commands_fly), "1");
  metric("dispatch.commands.charge", static_cast<double>(count.commands_charge), "1");
  metric("dispatch.rejected_commands", static_cast<double>(count.rejected_commands), "1");

  // Vertiports.
  for (std::size_t v = 0; v < day.vertiports.size(); ++v) {
    const Vertiport& port = day.vertiports[v];
    const std::string p = "vertiport." + day.inputs.network.vertiports[v].id + ".";
    metric(p + "departures", static_cast<double>(port.departures), "1");
    metric(p + "arrivals", static_cast<double>(port.arrivals), "1");
    metric(p + "passengers_departed", static_cast<double>(port.passengers_departed), "1");
    metric(p + "passengers_arrived", static_cast<double>(port.passengers_arrived), "1");
    metric(p + "peak_hour_movements",
           port.movements_per_hour.empty()
               ? 0.0
               : static_cast<double>(*std::max_element(port.movements_per_hour.begin(),
                                                       port.movements_per_hour.end())),
           "1");
    metric(p + "fato_utilization", port.fato->utilization(day.sim.now()), "1");
    metric(p + "fato_mean_wait_s", port.fato->mean_wait_s(), "s");
    metric(
        p + "departure_wait_s.mean",
        port.departures > 0 ? port.departure_queue_s / static_cast<double>(port.departures) : 0.0,
        "s");
    metric(p + "pad_utilization", port.pads ? port.pads->utilization(day.sim.now()) : 0.0, "1");
    metric(p + "charger_utilization",
           port.chargers ? port.chargers->utilization(day.sim.now()) : 0.0, "1");
    metric(p + "holds", static_cast<double>(port.holds), "1");
    metric(p + "hold_s", port.hold_s, "s");
  }
  metric("simulation.events", static_cast<double>(day.sim.executed()), "1");
  return s;
}

}  // namespace vertisim::network
