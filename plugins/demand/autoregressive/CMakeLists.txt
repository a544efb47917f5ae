# demand.autoregressive: hourly Poisson counts per direction with an AR(1) term and a day profile.
vertisim_add_plugin(vertisim_demand_autoregressive
  SOURCES autoregressive.cpp
  MANIFEST manifest.cpp)
