cmake_minimum_required(VERSION 3.25)
project(vertisim VERSION 0.1.0 DESCRIPTION "Simulation-optimization of eVTOL vertiport networks under wind" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VERTISIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VERTISIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

include(GNUInstallDirs)
set(VERTISIM_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/vertisim/plugins" CACHE STRING "Install folder of plugin libraries")
# Every in-tree plugin lands here, so the build tree is one plugin folder the host can search.
set(VERTISIM_BUILD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/plugins")

find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
include(cmake/Sanitizers.cmake)

include(cmake/VertisimPlugin.cmake)

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(plugins)
# `vertisim_all_plugins` builds every shipped plugin (the CLI and integration tests need them).
get_property(vertisim_shipped_plugins GLOBAL PROPERTY VERTISIM_SHIPPED_PLUGINS)
add_custom_target(vertisim_all_plugins)
if(vertisim_shipped_plugins)
  add_dependencies(vertisim_all_plugins ${vertisim_shipped_plugins})
endif()

if(VERTISIM_FUZZ)
  add_subdirectory(tests/fuzz)  # the libFuzzer targets alone (cmake/Sanitizers.cmake)
endif()
if(VERTISIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(VERTISIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()

# Package config so that out-of-tree plugins build with find_package(vertisim).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/vertisimConfig.cmake.in
  "${PROJECT_BINARY_DIR}/vertisimConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vertisim"
  PATH_VARS VERTISIM_PLUGIN_INSTALL_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/vertisimConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/vertisimConfig.cmake" "${PROJECT_BINARY_DIR}/vertisimConfigVersion.cmake"
  cmake/VertisimPlugin.cmake DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vertisim")
install(EXPORT vertisimTargets NAMESPACE vertisim:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vertisim")

# What the docs point to, under <prefix>/share/vertisim: the docs and their figures, the ready
# scenarios, and the sources of the plugins the tutorial and docs/plugins.md walk through (with
# the tests of the reference plugins and a complete out-of-tree plugin project).
set(VERTISIM_SHARE_DIR "${CMAKE_INSTALL_DATADIR}/vertisim")
file(GLOB vertisim_docs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md")
install(FILES ${vertisim_docs} DESTINATION "${VERTISIM_SHARE_DIR}/docs")
if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/docs/figures")
  install(DIRECTORY docs/figures DESTINATION "${VERTISIM_SHARE_DIR}/docs")
endif()
file(GLOB vertisim_scenarios CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenarios/*.yaml")
install(FILES ${vertisim_scenarios} DESTINATION "${VERTISIM_SHARE_DIR}/scenarios")
foreach(example wind/basic aircraft/constant_power charger/constant_rate demand/poisson
    dispatch/first_available dispatch/on_demand dispatch/optimized output/basic)
  install(DIRECTORY plugins/${example}/ DESTINATION "${VERTISIM_SHARE_DIR}/examples/${example}")
endforeach()
install(FILES tests/plugins/plugin_test_support.hpp tests/plugins/constant_power_test.cpp
  tests/plugins/constant_rate_test.cpp tests/plugins/poisson_test.cpp
  tests/plugins/first_available_test.cpp tests/plugins/output_basic_test.cpp
  DESTINATION "${VERTISIM_SHARE_DIR}/examples/tests")
install(DIRECTORY tests/app/external_plugin/ DESTINATION "${VERTISIM_SHARE_DIR}/examples/external_plugin")
