#include "csv_demand.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::CsvDemand>(
    "demand.csv", "1.0.0", "Passenger arrivals from a CSV file (time, origin, destination)"))
