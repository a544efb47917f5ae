# The discrete-event kernel: time, event sets, simulator, resources, random streams.
# Depends on the C++ standard library only, so every other core module can build on it.
add_library(vertisim_kernel STATIC
  simulator.cpp
  resource.cpp)
add_library(vertisim::kernel ALIAS vertisim_kernel)
target_include_directories(vertisim_kernel PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_compile_features(vertisim_kernel PUBLIC cxx_std_20)
