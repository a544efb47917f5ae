# The network day simulation: vertiports, airspace, aircraft and passengers, dispatch.on_demand,
# flight-demand aggregation, metrics and the audit. Test names start with "network.".
add_executable(network_test
  day_processes_test.cpp
  day_simulation_test.cpp
  energy_safety_test.cpp
  flight_demand_test.cpp
  on_demand_day_test.cpp
  optimized_day_test.cpp
  plan_itineraries_test.cpp)
target_link_libraries(network_test PRIVATE vertisim_network vertisim_plugin vertisim_dispatch_on_demand_impl
  vertisim_dispatch_optimized_impl   vertisim_aircraft_lift_cruise_impl vertisim_wind_basic_impl GTest::gtest_main)
target_include_directories(network_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/plugins)
gtest_discover_tests(network_test TEST_PREFIX "network.")
