# Flight physics (core/flight) and the aircraft and wind plugins, constructed directly.
add_executable(flight_tests
  atmosphere_test.cpp
  wind_triangle_test.cpp
  profile_route_test.cpp
  short_route_test.cpp
  lift_cruise_test.cpp
  flight_engine_test.cpp
  flight_table_test.cpp
  wind_basic_test.cpp
  wind_gridded_test.cpp
  wind_synthetic_test.cpp
  wind_grib2_test.cpp)
target_link_libraries(flight_tests PRIVATE
  vertisim_flight
  vertisim_aircraft_lift_cruise_impl
  vertisim_wind_basic_impl
  vertisim_wind_gridded_impl
  vertisim_wind_synthetic_impl
  vertisim_wind_grib2_impl
  vertisim_eccodes
  GTest::gtest_main)
gtest_discover_tests(flight_tests TEST_PREFIX "flight." DISCOVERY_TIMEOUT 60)

# Separate binary: it replaces the global operator new to count allocations.
add_executable(flight_allocation_tests allocation_test.cpp)
target_link_libraries(flight_allocation_tests PRIVATE
  vertisim_flight vertisim_aircraft_lift_cruise_impl vertisim_wind_basic_impl
  vertisim_wind_gridded_impl GTest::gtest_main)
gtest_discover_tests(flight_allocation_tests TEST_PREFIX "flight.")
