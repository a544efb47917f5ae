# @NAME@: a VertiSim++ @KIND@ plugin in a project of its own,
# built against an installed VertiSim++ SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix where VertiSim++ is installed>
#   cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.25)
project(@TARGET@ LANGUAGES CXX)

find_package(vertisim @VERSION@ REQUIRED)

# lib@TARGET@.so lands in the build folder (vertisim --plugin-path build finds it) and
# `cmake --install build` puts it into the VertiSim++ prefix's plugin folder. The sources also
# form the static library @TARGET@_impl that the unit test links.
vertisim_add_plugin(@TARGET@
  SOURCES @MODEL@.cpp
  MANIFEST manifest.cpp
  OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")

option(BUILD_TESTING "Build the unit test (needs GoogleTest)" ON)
if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(@TARGET@_test @MODEL@_test.cpp)
  target_link_libraries(@TARGET@_test PRIVATE @TARGET@_impl GTest::gtest_main)
  add_test(NAME @TARGET@_test COMMAND @TARGET@_test)
endif()
