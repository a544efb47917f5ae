#include "cc_taper.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::CcTaperCharger>(
    "charger.cc_taper", "1.0.0",
    "Constant power to an elbow SoC, then a linear taper to 0 at 100 % (piecewise-linear curve)"))
