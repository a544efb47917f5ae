# Flight engine: flights per second on the 80-mile Monterey route with gridded wind (one thread),
# and flight-table throughput on two threads. Figures: docs/performance.md, "Flight engine".
add_executable(bench_flight ${CMAKE_CURRENT_LIST_DIR}/bench_flight.cpp)
target_link_libraries(bench_flight PRIVATE benchmark::benchmark vertisim_flight
  vertisim_aircraft_lift_cruise_impl vertisim_wind_basic_impl vertisim_wind_gridded_impl)
