#include "sqlite_sink.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::SqliteSink>(
    "output.sqlite", "1.0.0",
    "One SQLite database per study: runs, metrics and every table, one transaction per run"))
