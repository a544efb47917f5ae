vertisim_add_plugin(vertisim_aircraft_lift_cruise
  SOURCES lift_cruise.cpp
  MANIFEST manifest.cpp)
