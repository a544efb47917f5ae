# The network model on the kernel: vertiports, airspace, aircraft and passengers, dispatch
# commands, flight-demand aggregation, metrics and the end-of-run audit. It knows the plugins
# only through the SDK's interfaces (the app wires plugin instances in), not the plugin host.
add_library(vertisim_network STATIC
  airspace.cpp
  arrival_safety.cpp
  audit.cpp
  day_recorder.cpp
  day_simulation.cpp
  day_state.cpp
  engine_flights.cpp
  flight_demand.cpp
  flight_model.cpp
  metrics.cpp
  policy_port.cpp
  vertiport.cpp)
target_include_directories(vertisim_network PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_network
  PUBLIC vertisim_sdk vertisim_kernel vertisim_flight vertisim_geo spdlog::spdlog)
