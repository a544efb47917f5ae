# Unit tests of the event kernel.
add_executable(kernel_tests
  time_test.cpp
  inline_function_test.cpp
  event_set_test.cpp
  simulator_test.cpp
  resource_test.cpp
  random_streams_test.cpp
  process_test.cpp)
target_link_libraries(kernel_tests PRIVATE vertisim_kernel GTest::gtest_main)
gtest_discover_tests(kernel_tests TEST_PREFIX "kernel.")

# Separate binary: it replaces the global operator new to count allocations, which must not
# affect the other tests.
add_executable(kernel_allocation_tests allocation_test.cpp)
target_link_libraries(kernel_allocation_tests PRIVATE vertisim_kernel GTest::gtest_main)
gtest_discover_tests(kernel_allocation_tests TEST_PREFIX "kernel.")
