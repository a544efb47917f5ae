# Fleet-size MILP (planner.fleet_milp): hand-solved instances, the two fixes of the paper's
# statement, verification of every solved plan, solver limits, plain vs strengthened; the
# solve's stages one by one (fleet_solve_test.cpp).
if(NOT TARGET vertisim_planner_fleet_milp_impl)
  message(STATUS "tests/planner: vertisim_planner_fleet_milp_impl is not in this build; skipping")
  return()
endif()
add_executable(planner_test fleet_milp_test.cpp fleet_solve_test.cpp planner_plugin_test.cpp
  model_limits_test.cpp)
target_link_libraries(planner_test PRIVATE vertisim_planner_fleet_milp_impl GTest::gtest_main)
target_include_directories(planner_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(planner_test TEST_PREFIX "planner." DISCOVERY_TIMEOUT 60)
