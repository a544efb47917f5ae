# One folder per module under test; each registers its GoogleTest binaries with gtest_discover_tests.
# support/ holds the helpers every test may include (temporary folders, the CLI runner).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
foreach(module sdk kernel geo config plugin plugins flight network planning planner study sweep app fuzz hostile)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
