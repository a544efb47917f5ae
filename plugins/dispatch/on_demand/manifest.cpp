#include "on_demand.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::OnDemandDispatch>(
    "dispatch.on_demand", "1.0.0",
    "The paper's on-demand heuristic: a trip when the seats fill or the first passenger has "
    "waited max_wait; charge first, reposition, top up"))
