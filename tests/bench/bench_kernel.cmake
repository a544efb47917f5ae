# Event kernel benchmarks: hold model for both event sets, Resource request/release cycles.
add_executable(bench_kernel ${CMAKE_CURRENT_LIST_DIR}/bench_kernel.cpp)
target_link_libraries(bench_kernel PRIVATE benchmark::benchmark vertisim_kernel)
