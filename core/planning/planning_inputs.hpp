#pragma once
// Planning inputs of the fleet-size MILP (docs/optimizer.md): the day on a grid of time steps and
// SoC levels, built from the scenario's own models so that plan and simulation agree.
//
//   f_ij^t  flights demanded from i to j in step t (the flight-demand aggregation of the day's
//           passengers: a flight forms when the seats are full or the first passenger has
//           waited the maximum)
//   τ_ij^t  steps from the start of boarding at i in step t until the aircraft is available at
//           j: ceil((before + flight + after) / Δt), with the ground time before the flight
//           (boarding, taxi out) and after it (taxi in, deboarding), the flight flown by the engine
//           with full seats at the time it departs (rounded up: conservative)
//   κ_ij^t  SoC levels that flight uses: ceil(soc_used / level_soc)
//   γ_k     seconds to charge from level k−1 to level k with the scenario's charger model
//   chargers per vertiport
//   parking pads per vertiport (when the grid limits parking): a cap on the aircraft on the
//           ground at once
//
// Rounding up makes the plan feasible for the simulation: an aircraft is never scheduled
// before it can be there, or with less energy than the flight needs.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "vertisim/sdk/charger_model.hpp"
#include "vertisim/sdk/dispatch_policy.hpp"
#include "vertisim/sdk/fleet_planner.hpp"

namespace vertisim::planning {

struct PlanningGrid {
  double step_s = 300.0;           // Δt
  int steps = 288;                 // steps in the periodic day
  int soc_levels = 32;             // K levels above the reserve (32 × 2.5 % from 20 % to 100 %)
  double before_flight_s = 120.0;  // on the ground from the start of boarding to lift-off
  double after_flight_s = 120.0;   // from touchdown until the aircraft is free again
  bool limit_parking = true;       // the plan keeps each vertiport within its parking pads
};

using FlightFn = std::function<sdk::FlightEstimate(int origin, int destination, int passengers,
                                                   double departure_s)>;

// Builds τ, κ, γ and the charger counts around a given flight demand f (indexed like
// PlanningInputs::index). Throws std::invalid_argument for an inconsistent grid or demand size.
sdk::PlanningInputs build_planning_inputs(const PlanningGrid& grid, const sdk::NetworkInfo& network,
                                          const sdk::AircraftSpec& aircraft,
                                          const FlightFn& flights, const sdk::ChargerModel& charger,
                                          std::vector<int> flight_demand);

// Round trip through a JSON document (readable by any YAML parser, so by the scenario loader).
void write_planning_inputs_json(const sdk::PlanningInputs& inputs, std::ostream& out);

}  // namespace vertisim::planning
