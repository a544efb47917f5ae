# Network day simulation: wall time of the 24-h two-vertiport ADD-500 day with wind, records off
# and on, events per second, scaling with ADD and with the number of vertiports. Figures:
# docs/performance.md, "Network day simulation".
add_executable(bench_network ${CMAKE_CURRENT_LIST_DIR}/bench_network.cpp)
target_link_libraries(bench_network PRIVATE benchmark::benchmark vertisim_network
  vertisim_dispatch_on_demand_impl vertisim_aircraft_lift_cruise_impl vertisim_wind_basic_impl)
