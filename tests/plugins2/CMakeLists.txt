# Unit tests of the charger.cc_taper, demand.autoregressive, demand.csv and output.sqlite
# plugins. Each test builds its plugin class directly from the plugin's <library>_impl target.
function(vertisim_plugin2_test test impl)
  add_executable(${test} ${ARGN})
  target_link_libraries(${test} PRIVATE ${impl} GTest::gtest_main)
  target_include_directories(${test} PRIVATE "${CMAKE_CURRENT_FUNCTION_LIST_DIR}")
  gtest_discover_tests(${test} TEST_PREFIX "plugins2.")
endfunction()

vertisim_plugin2_test(plugin_cc_taper_test vertisim_charger_cc_taper_impl cc_taper_test.cpp)
vertisim_plugin2_test(plugin_autoregressive_test vertisim_demand_autoregressive_impl
  autoregressive_test.cpp)
vertisim_plugin2_test(plugin_csv_demand_test vertisim_demand_csv_impl csv_demand_test.cpp)
vertisim_plugin2_test(plugin_output_sqlite_test vertisim_output_sqlite_impl
  output_sqlite_test.cpp)
