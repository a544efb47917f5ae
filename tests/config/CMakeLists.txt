# Unit tests of scenario loading: YAML tree, overrides, UTC times, the scenario schema.
add_executable(config_tests
  yaml_tree_test.cpp
  overrides_test.cpp
  time_parse_test.cpp
  scenario_test.cpp)
target_link_libraries(config_tests PRIVATE vertisim_config vertisim_geo GTest::gtest_main)
gtest_discover_tests(config_tests TEST_PREFIX "config.")
