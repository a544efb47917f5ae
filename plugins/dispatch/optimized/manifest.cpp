#include "optimized.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::OptimizedDispatch>(
    "dispatch.optimized", "1.0.0",
    "Flies the fleet plan: assigns aircraft to planned flights and charges by location and SoC, "
    "holds early aircraft for the scheduled time, reports schedule adherence"))
