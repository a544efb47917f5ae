add_executable(geo_test great_circle_test.cpp)
target_link_libraries(geo_test PRIVATE vertisim_geo GTest::gtest_main)
gtest_discover_tests(geo_test)
