#include "planner_plugin.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::planner::FleetMilpPlanner>(
    "planner.fleet_milp", "1.0.0",
    "Fleet-size and charging MILP (paper IV-B) solved to proven optimality in process by CBC"))
