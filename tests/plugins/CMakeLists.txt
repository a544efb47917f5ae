# Unit tests of the shipped plugins. Each test builds its plugin class directly from the
# plugin's <library>_impl target.
function(vertisim_reference_plugin_test test impl)
  add_executable(${test} ${ARGN})
  target_link_libraries(${test} PRIVATE ${impl} GTest::gtest_main)
  target_include_directories(${test} PRIVATE "${CMAKE_CURRENT_FUNCTION_LIST_DIR}")
  gtest_discover_tests(${test} TEST_PREFIX "plugins.")
endfunction()

vertisim_reference_plugin_test(plugin_constant_power_test vertisim_aircraft_constant_power_impl
  constant_power_test.cpp)
vertisim_reference_plugin_test(plugin_constant_rate_test vertisim_charger_constant_rate_impl
  constant_rate_test.cpp)
vertisim_reference_plugin_test(plugin_poisson_test vertisim_demand_poisson_impl
  poisson_test.cpp)
vertisim_reference_plugin_test(plugin_first_available_test vertisim_dispatch_first_available_impl
  first_available_test.cpp)
vertisim_reference_plugin_test(plugin_output_basic_test vertisim_output_basic_impl
  output_basic_test.cpp)
vertisim_reference_plugin_test(plugin_cc_taper_test vertisim_charger_cc_taper_impl cc_taper_test.cpp)
vertisim_reference_plugin_test(plugin_autoregressive_test vertisim_demand_autoregressive_impl
  autoregressive_test.cpp)
vertisim_reference_plugin_test(plugin_csv_demand_test vertisim_demand_csv_impl csv_demand_test.cpp)
vertisim_reference_plugin_test(plugin_output_sqlite_test vertisim_output_sqlite_impl
  output_sqlite_test.cpp)
vertisim_reference_plugin_test(plugin_grib2_message_check_test vertisim_wind_grib2_impl
  grib2_message_check_test.cpp)
target_link_libraries(plugin_grib2_message_check_test PRIVATE GTest::gmock)
