vertisim_add_plugin(vertisim_wind_basic
  SOURCES basic_wind.cpp
  MANIFEST manifest.cpp)
