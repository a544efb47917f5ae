# Tests of the real `vertisim` binary with the shipped plugins, run as a user would. The planner
# runs of cli_test have no wall-clock limit of their own (their verdict must not depend on the
# machine's load; about 200 s at load 7): the CTest timeout stops a hung one.
function(vertisim_add_cli_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    VERTISIM_CLI="$<TARGET_FILE:vertisim>"
    VERTISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} vertisim vertisim_all_plugins)
  gtest_discover_tests(${name} PROPERTIES ENVIRONMENT "VERTISIM_PLUGIN_PATH=" TIMEOUT 1800)
endfunction()

vertisim_add_cli_test(cli_test cli_test.cpp)
vertisim_add_cli_test(plan_replay_test plan_replay_test.cpp)

# An out-of-tree plugin built against the installed SDK with find_package(vertisim).
add_test(NAME external_plugin_build
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/external-plugin
    -DCLI=$<TARGET_FILE:vertisim>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/external_plugin_test.cmake)
set_tests_properties(external_plugin_build PROPERTIES TIMEOUT 600 ENVIRONMENT "VERTISIM_PLUGIN_PATH=")

# An installed prefix, moved elsewhere, finds its own plugins and scenarios; the build-tree
# binary keeps using the build tree.
get_property(shipped_plugin_targets GLOBAL PROPERTY VERTISIM_SHIPPED_PLUGINS)
set(shipped_plugin_files "")
foreach(target IN LISTS shipped_plugin_targets)
  string(APPEND shipped_plugin_files "$<TARGET_FILE_NAME:${target}>,")
endforeach()
add_test(NAME installed_prefix_moved
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed-prefix
    -DCLI=$<TARGET_FILE:vertisim>
    -DSHIPPED_PLUGINS=${shipped_plugin_files}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_prefix_test.cmake)
set_tests_properties(installed_prefix_moved PROPERTIES TIMEOUT 600)

# The child-process pool of `vertisim study` (and sweeps): limits, outcomes, interruption.
add_executable(process_pool_test process_pool_test.cpp)
target_link_libraries(process_pool_test PRIVATE vertisim_app GTest::gtest_main)
gtest_discover_tests(process_pool_test TEST_PREFIX "process_pool." DISCOVERY_TIMEOUT 60)

# A command's output folder published as one set: lock, stale leftovers, killed commits; the
# volume a run writes, projected.
add_executable(output_folder_test output_folder_test.cpp output_volume_test.cpp)
target_link_libraries(output_folder_test PRIVATE vertisim_app GTest::gtest_main)
gtest_discover_tests(output_folder_test TEST_PREFIX "app." DISCOVERY_TIMEOUT 60)
vertisim_add_cli_test(output_set_cli_test output_set_cli_test.cpp)

# `vertisim new-plugin`: every kind scaffolded by the installed binary, built against the
# installed SDK, unit-tested, loaded; the dispatch one runs a shipped scenario. Builds seven small
# projects one after another (a few minutes).
add_test(NAME new_plugin_scaffold
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/new-plugin
    -P ${CMAKE_CURRENT_SOURCE_DIR}/new_plugin_test.cmake)
set_tests_properties(new_plugin_scaffold PROPERTIES TIMEOUT 1800 ENVIRONMENT "VERTISIM_PLUGIN_PATH=")

# docs/plugins.md: each plugin's parameter table is its `vertisim plugins --describe NAME
# --markdown`; fails, printing the command that regenerates them, when one drifts.
add_test(NAME plugin_docs_tables
  COMMAND ${CMAKE_COMMAND}
    -DVERTISIM=$<TARGET_FILE:vertisim>
    -DDOC=${PROJECT_SOURCE_DIR}/docs/plugins.md
    -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin_docs_test.cmake)
set_tests_properties(plugin_docs_tables PROPERTIES ENVIRONMENT "VERTISIM_PLUGIN_PATH=")
