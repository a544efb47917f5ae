#include "constant_power.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::ConstantPowerAircraft>(
    "aircraft.constant_power", "1.0.0",
    "Fixed electrical power per phase group (hover, climb, cruise)"))
