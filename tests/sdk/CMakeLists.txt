# Unit tests of the SDK's units, Params view, UTC times and vertiport lookup. Standard library +
# GoogleTest only: parameter trees are built by hand, no YAML.
add_executable(sdk_test units_test.cpp params_test.cpp param_spec_test.cpp utc_time_test.cpp network_test.cpp
  statistics_test.cpp trip_formation_test.cpp)
target_link_libraries(sdk_test PRIVATE vertisim_sdk GTest::gtest_main)
gtest_discover_tests(sdk_test TEST_PREFIX "sdk.")

# The SDK test kit (vertisim/sdk/testing.hpp) on a tiny dispatch policy.
add_executable(sdk_testing_kit_test testing_kit_test.cpp)
target_link_libraries(sdk_testing_kit_test PRIVATE vertisim_sdk GTest::gtest_main)
gtest_discover_tests(sdk_testing_kit_test TEST_PREFIX "sdk.")
