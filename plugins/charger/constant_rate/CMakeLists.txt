# charger.constant_rate: constant power into the battery up to 100 % SoC.
vertisim_add_plugin(vertisim_charger_constant_rate
  SOURCES constant_rate.cpp
  MANIFEST manifest.cpp)
