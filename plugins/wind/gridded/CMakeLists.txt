vertisim_add_plugin(vertisim_wind_gridded
  SOURCES gridded_wind.cpp wind_csv.cpp
  MANIFEST manifest.cpp
  LIBRARIES vertisim_wind_field)
