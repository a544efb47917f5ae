# Fleet-size MILP (planner.fleet_milp): solve time to proven optimality on the synthetic
# paper-size instance and its scaling with SoC levels and vertiports (docs/performance.md).
if(TARGET vertisim_planner_fleet_milp_impl)
  add_executable(bench_planner ${CMAKE_CURRENT_LIST_DIR}/bench_planner.cpp)
  target_link_libraries(bench_planner PRIVATE vertisim_planner_fleet_milp_impl benchmark::benchmark)
  target_include_directories(bench_planner PRIVATE "${PROJECT_SOURCE_DIR}/tests/planner")
endif()
