# The network model on the kernel: vertiports, airspace, aircraft and passengers, dispatch
# commands, flight-demand aggregation, metrics and the end-of-run audit.
add_library(vertisim_network STATIC
  airspace.cpp
  audit.cpp
  day_simulation.cpp
  engine_flights.cpp
  flight_demand.cpp
  flight_model.cpp
  metrics.cpp
  vertiport.cpp)
target_include_directories(vertisim_network PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_network
  PUBLIC vertisim_sdk vertisim_kernel vertisim_plugin vertisim_flight vertisim_geo spdlog::spdlog)
