#include "autoregressive.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::AutoregressiveDemand>(
    "demand.autoregressive", "1.0.0",
    "Hourly Poisson passengers per direction with an hourly profile and an AR(1) term"))
