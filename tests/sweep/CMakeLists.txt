# Sweeps: statistics over replications and the sweep report on a database built by hand with the
# schema of docs/sweep.md, and the sweep figures of python/vertisim_figures.py on it.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_executable(sweep_unit_tests replication_statistics_test.cpp sweep_report_test.cpp)
target_link_libraries(sweep_unit_tests PRIVATE vertisim_sweep GTest::gtest_main PkgConfig::SQLITE3)
target_compile_definitions(sweep_unit_tests PRIVATE VERTISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(sweep_unit_tests TEST_PREFIX "sweep." DISCOVERY_TIMEOUT 60)

# The Slurm backend of `vertisim sweep` (core/app/slurm_backend.cpp, compiled in directly: it only
# needs the standard library). Unit tests with fake sbatch/squeue scripts, and an integration test
# on a real single-node Slurm brought up by slurm_cluster.sh (root, Debian's slurmctld, slurmd,
# slurm-client and munge from scripts/setup.sh): label `slurm`; fails, never skips, when the
# cluster cannot come up.
add_executable(slurm_backend_test slurm_backend_test.cpp ${PROJECT_SOURCE_DIR}/core/app/slurm_backend.cpp)
target_include_directories(slurm_backend_test PRIVATE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(slurm_backend_test PRIVATE GTest::gtest_main)
gtest_discover_tests(slurm_backend_test TEST_PREFIX "slurm_backend." DISCOVERY_TIMEOUT 60)
add_executable(slurm_backend_probe slurm_backend_probe.cpp ${PROJECT_SOURCE_DIR}/core/app/slurm_backend.cpp)
target_include_directories(slurm_backend_probe PRIVATE ${PROJECT_SOURCE_DIR}/core)
add_test(NAME slurm_backend_cluster
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_backend_integration.sh
    $<TARGET_FILE:slurm_backend_probe> ${CMAKE_CURRENT_BINARY_DIR}/slurm-integration)
set_tests_properties(slurm_backend_cluster PROPERTIES LABELS slurm RUN_SERIAL TRUE TIMEOUT 300)

# `vertisim sweep` end to end through the real binary: expansion, a deliberately crashing plugin
# (tests/sweep/test_plugins, loaded with --plugin-path), resume after kill -9, shards, report.
set(sweep_test_plugin_dir "${CMAKE_CURRENT_BINARY_DIR}/test-plugins")
vertisim_add_plugin(vertisim_test_crashing_wind SOURCES test_plugins/crashing_wind.cpp
  OUTPUT_DIRECTORY "${sweep_test_plugin_dir}" NO_INSTALL)
add_executable(sweep_cli_test sweep_cli_test.cpp)
target_link_libraries(sweep_cli_test PRIVATE GTest::gtest_main PkgConfig::SQLITE3)
target_compile_definitions(sweep_cli_test PRIVATE
  VERTISIM_CLI="$<TARGET_FILE:vertisim>"
  VERTISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERTISIM_TEST_PLUGIN_DIR="${sweep_test_plugin_dir}")
add_dependencies(sweep_cli_test vertisim vertisim_all_plugins vertisim_test_crashing_wind)
gtest_discover_tests(sweep_cli_test TEST_PREFIX "sweep." PROPERTIES ENVIRONMENT "VERTISIM_PLUGIN_PATH=")

# The example sweep locally and through a real single-node Slurm: the same results.
add_test(NAME sweep_slurm_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm_example.sh $<TARGET_FILE:vertisim>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm-example)
set_tests_properties(sweep_slurm_example PROPERTIES LABELS slurm RUN_SERIAL TRUE TIMEOUT 600
  ENVIRONMENT "VERTISIM_PLUGIN_PATH=")
