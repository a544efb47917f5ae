#include "planning/planning_inputs.hpp"

#include <cmath>
#include <ostream>
#include <stdexcept>

namespace vertisim::planning {

sdk::PlanningInputs build_planning_inputs(const PlanningGrid& grid, const sdk::NetworkInfo& network,
                                          const sdk::AircraftSpec& aircraft,
                                          const FlightFn& flights, const sdk::ChargerModel& charger,
                                          std::vector<int> flight_demand) {
  if (!(grid.step_s > 0) || grid.steps < 1 || grid.soc_levels < 1) {
    throw std::invalid_argument(
        "planning grid needs a positive step, at least one step and one SoC level");
  }
  if (!(aircraft.reserve_soc >= 0.0 && aircraft.reserve_soc < 1.0)) {
    throw std::invalid_argument("the aircraft's reserve SoC must lie in [0, 1)");
  }
  sdk::PlanningInputs in;
  in.vertiports = static_cast<int>(network.vertiports.size());
  in.steps = grid.steps;
  in.step_s = grid.step_s;
  in.soc_levels = grid.soc_levels;
  in.reserve_soc = aircraft.reserve_soc;
  in.level_soc = (1.0 - aircraft.reserve_soc) / grid.soc_levels;
  const std::size_t cells = static_cast<std::size_t>(in.vertiports) * in.vertiports * in.steps;
  if (flight_demand.size() != cells) {
    throw std::invalid_argument("flight demand has " + std::to_string(flight_demand.size()) +
                                " cells, expected " + std::to_string(cells));
  }
  in.flight_demand = std::move(flight_demand);
  in.flight_steps.assign(cells, 0);
  in.flight_levels.assign(cells, 0);
  for (int i = 0; i < in.vertiports; ++i) {
    for (int j = 0; j < in.vertiports; ++j) {
      if (i == j) continue;
      for (int t = 0; t < in.steps; ++t) {
        const double boarding_start = t * grid.step_s;
        const sdk::FlightEstimate e =
            flights(i, j, aircraft.seats, boarding_start + grid.before_flight_s);
        const double busy = grid.before_flight_s + e.duration_s + grid.after_flight_s;
        // A tiny tolerance keeps an exact multiple of the step from rounding up by noise.
        in.flight_steps[in.index(i, j, t)] =
            std::max(1, static_cast<int>(std::ceil(busy / grid.step_s - 1e-9)));
        in.flight_levels[in.index(i, j, t)] =
            std::max(1, static_cast<int>(std::ceil(e.soc_used / in.level_soc - 1e-9)));
      }
    }
  }
  in.charge_time_s.resize(static_cast<std::size_t>(grid.soc_levels));
  for (int k = 1; k <= grid.soc_levels; ++k) {
    const double from = in.reserve_soc + (k - 1) * in.level_soc;
    const double to = k == grid.soc_levels ? 1.0 : in.reserve_soc + k * in.level_soc;
    const double seconds = charger.time_to_charge_s(from, to, aircraft.battery_capacity_j);
    if (!std::isfinite(seconds) || seconds < 0) {
      throw std::runtime_error("the charger model gives no finite time from SoC " +
                               std::to_string(from) + " to " + std::to_string(to));
    }
    in.charge_time_s[static_cast<std::size_t>(k - 1)] = seconds;
  }
  for (const auto& v : network.vertiports) {
    in.chargers.push_back(v.chargers);
    in.parking_pads.push_back(grid.limit_parking ? v.parking_pads : -1);
  }
  return in;
}

namespace {

template <class T>
void write_array(std::ostream& out, const std::vector<T>& values) {
  out << '[';
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? "," : "") << values[i];
  out << ']';
}

}  // namespace

void write_planning_inputs_json(const sdk::PlanningInputs& in, std::ostream& out) {
  const auto precision = out.precision(17);
  out << "{\n  \"vertiports\": " << in.vertiports << ",\n  \"steps\": " << in.steps
      << ",\n  \"step_s\": " << in.step_s << ",\n  \"soc_levels\": " << in.soc_levels
      << ",\n  \"reserve_soc\": " << in.reserve_soc << ",\n  \"level_soc\": " << in.level_soc
      << ",\n  \"index\": \"(origin * vertiports + destination) * steps + step\"";
  out << ",\n  \"flight_demand\": ";
  write_array(out, in.flight_demand);
  out << ",\n  \"flight_steps\": ";
  write_array(out, in.flight_steps);
  out << ",\n  \"flight_levels\": ";
  write_array(out, in.flight_levels);
  out << ",\n  \"charge_time_s\": ";
  write_array(out, in.charge_time_s);
  out << ",\n  \"chargers\": ";
  write_array(out, in.chargers);
  out << ",\n  \"parking_pads\": ";
  write_array(out, in.parking_pads);
  out << "\n}\n";
  out.precision(precision);
}

}  // namespace vertisim::planning
