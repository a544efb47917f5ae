#include "lift_cruise.hpp"

VERTISIM_PLUGINS(vertisim::sdk::entry<vertisim::plugins::LiftCruiseAircraft>(
    "aircraft.lift_cruise", "1.0.0",
    "Lift+cruise eVTOL (Joby-S4-like): momentum-theory hover, wing-borne climb/descent/cruise"))
