#include "gridded_wind.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::GriddedWind>(
    "wind.gridded", "1.0.0",
    "Hourly wind at grid points from a CSV file, interpolated in space and time"))
