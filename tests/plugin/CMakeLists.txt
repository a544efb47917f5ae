# Loader tests run against real libraries: one good test library and one deliberately broken
# library per way a plugin can be malformed, each in a folder of its own.
set(test_plugin_root "${CMAKE_CURRENT_BINARY_DIR}/test-plugins")
foreach(case good declared bad_declaration crash_on_load wrong_abi wrong_manifest_size wrong_entry_size missing_symbol duplicate_name duplicate_within wrong_prefix)
  vertisim_add_plugin(vertisim_test_${case} SOURCES test_plugins/${case}.cpp
    OUTPUT_DIRECTORY "${test_plugin_root}/${case}" NO_INSTALL)
  list(APPEND test_plugin_targets vertisim_test_${case})
endforeach()

add_executable(plugin_test catalog_test.cpp guarded_models_test.cpp search_path_test.cpp)
target_link_libraries(plugin_test PRIVATE vertisim_plugin GTest::gtest_main)
target_compile_definitions(plugin_test PRIVATE
  VERTISIM_TEST_PLUGIN_ROOT="${test_plugin_root}"
  VERTISIM_SHIPPED_PLUGIN_DIR="${VERTISIM_BUILD_PLUGIN_DIR}")
add_dependencies(plugin_test ${test_plugin_targets})
# The integration test loads every shipped plugin, so they must be built first.
if(TARGET vertisim_all_plugins)
  add_dependencies(plugin_test vertisim_all_plugins)
endif()
gtest_discover_tests(plugin_test)
