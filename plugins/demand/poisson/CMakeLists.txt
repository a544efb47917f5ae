# demand.poisson: homogeneous Poisson passenger arrivals per direction.
vertisim_add_plugin(vertisim_demand_poisson
  SOURCES poisson.cpp
  MANIFEST manifest.cpp)
