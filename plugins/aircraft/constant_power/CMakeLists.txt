# aircraft.constant_power: a fixed electrical power per group of flight phases.
vertisim_add_plugin(vertisim_aircraft_constant_power
  SOURCES constant_power.cpp
  MANIFEST manifest.cpp)
