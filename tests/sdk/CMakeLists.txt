# Unit tests of the SDK's units and Params view. Standard library + GoogleTest only: parameter
# trees are built by hand, no YAML.
add_executable(sdk_test units_test.cpp params_test.cpp)
target_link_libraries(sdk_test PRIVATE vertisim_sdk GTest::gtest_main)
gtest_discover_tests(sdk_test TEST_PREFIX "sdk.")
