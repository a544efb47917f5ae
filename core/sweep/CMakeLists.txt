# Sweeps (docs/sweep.md): replicated comparisons of plugin variants over a parameter grid, their
# statistics over replications and the sweep report.
add_library(vertisim_sweep STATIC
  replication_statistics.cpp
  sweep_database.cpp
  sweep_report.cpp
  sweep_spec.cpp)
target_include_directories(vertisim_sweep PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_sweep
  PUBLIC vertisim_sdk
  PRIVATE vertisim_config vertisim_storage Boost::headers)
