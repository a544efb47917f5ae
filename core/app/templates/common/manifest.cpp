// The library's manifest: the one VERTISIM_PLUGINS(...) line, in a file of its own so that the
// unit test (which links @TARGET@_impl) does not export a second one.
#include "@MODEL@.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<@MODEL@_plugin::@CLASS@>(
    "@NAME@", "0.1.0", "@SUMMARY@"))
