#include "synthetic_wind.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::SyntheticWind>(
    "wind.synthetic", "1.0.0",
    "Seeded multi-year hourly wind field with the paper's statistics, spatially correlated"))
