#include "grib2_wind.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::Grib2Wind>(
    "wind.grib2", "1.0.0", "NOAA RAP/HRRR GRIB2 winds (UGRD/VGRD at one level) via ecCodes"))
