vertisim_add_plugin(vertisim_wind_synthetic
  SOURCES synthetic_wind.cpp
  MANIFEST manifest.cpp
  LIBRARIES vertisim_wind_field)
