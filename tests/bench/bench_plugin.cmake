# Cost of calling a model through the SDK interface of a plugin loaded by the real loader,
# against the same virtual call on an object compiled into the benchmark.
add_executable(bench_plugin ${CMAKE_CURRENT_LIST_DIR}/bench_plugin.cpp)
target_link_libraries(bench_plugin PRIVATE vertisim_plugin benchmark::benchmark)
target_compile_definitions(bench_plugin PRIVATE VERTISIM_SHIPPED_PLUGIN_DIR="${VERTISIM_BUILD_PLUGIN_DIR}")
add_dependencies(bench_plugin vertisim_all_plugins)
