#include "csv_sink.hpp"
#include "json_sink.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::CsvSink>(
                     "output.csv", "1.0.0", "One CSV file per table (flights, passengers, ...)"),
                 vertisim::sdk::entry<vertisim::plugins::JsonSink>(
                     "output.json", "1.0.0", "Run summary (scenario, seed, metrics) as JSON"))
