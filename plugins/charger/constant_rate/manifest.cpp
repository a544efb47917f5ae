#include "constant_rate.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::ConstantRateCharger>(
    "charger.constant_rate", "1.0.0",
    "Constant battery power (power x efficiency) up to 100 % SoC"))
