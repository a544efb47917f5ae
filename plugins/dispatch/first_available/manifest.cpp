#include "first_available.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::FirstAvailableDispatch>(
    "dispatch.first_available", "1.0.0",
    "Fly waiting passengers with the first aircraft that can; charge, reposition, top up"))
