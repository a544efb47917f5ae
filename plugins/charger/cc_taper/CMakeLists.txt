# charger.cc_taper: constant power up to an elbow, then a linear taper (VertiSim's EV curve).
vertisim_add_plugin(vertisim_charger_cc_taper
  SOURCES cc_taper.cpp
  MANIFEST manifest.cpp)
