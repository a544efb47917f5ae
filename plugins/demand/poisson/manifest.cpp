#include "poisson.hpp"
#include "vertisim/sdk/plugin.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::PoissonDemand>(
    "demand.poisson", "1.0.0", "Homogeneous Poisson passenger arrivals per direction"))
