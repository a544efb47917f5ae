#include "basic_wind.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::CalmWind>("wind.calm", "1.0.0",
                                                                   "No wind anywhere"),
                 vertisim::sdk::entry<vertisim::plugins::ConstantWind>(
                     "wind.constant", "1.0.0",
                     "Uniform, steady wind; optional power-law or level-table altitude profile"))
