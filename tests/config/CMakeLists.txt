# Unit tests of scenario loading: YAML tree, overrides, the scenario schema. (UTC time parsing
# is the SDK's: tests/sdk/utc_time_test.cpp.)
add_executable(config_tests
  yaml_tree_test.cpp
  overrides_test.cpp
  scenario_test.cpp)
target_link_libraries(config_tests PRIVATE vertisim_config vertisim_geo GTest::gtest_main)
gtest_discover_tests(config_tests TEST_PREFIX "config.")
