# The study: k-means day clustering, the study file and cache keys, what the evaluation counts,
# and a tiny study run end to end by the real binary (database consistency, figures, report,
# resume after an interrupt).
add_executable(study_unit_tests day_clustering_test.cpp resilience_test.cpp study_spec_test.cpp)
target_link_libraries(study_unit_tests PRIVATE vertisim_study GTest::gtest_main)
target_compile_definitions(study_unit_tests PRIVATE VERTISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(study_unit_tests TEST_PREFIX "study." DISCOVERY_TIMEOUT 60)

pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_executable(study_run_test study_run_test.cpp)
target_link_libraries(study_run_test PRIVATE GTest::gtest_main PkgConfig::SQLITE3
  vertisim_planner_fleet_milp_impl vertisim_planning vertisim_config)
target_compile_definitions(study_run_test PRIVATE
  VERTISIM_CLI="$<TARGET_FILE:vertisim>"
  VERTISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(study_run_test vertisim vertisim_all_plugins)
gtest_discover_tests(study_run_test TEST_PREFIX "study." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "VERTISIM_PLUGIN_PATH=" TIMEOUT 900)

# The figures module on a synthetic database of the study's schema (Debian's matplotlib).
add_test(NAME study.figures_module
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_vertisim_figures.py)
set_tests_properties(study.figures_module PROPERTIES TIMEOUT 300)
