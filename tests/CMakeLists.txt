# One folder per module under test; each registers its GoogleTest binaries with gtest_discover_tests.
foreach(module sdk kernel geo config plugin plugins flight network planning planner study sweep app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
