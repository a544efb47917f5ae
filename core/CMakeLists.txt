# The host. One folder per module, each a small static library; cli/ links them into `vertisim`.
foreach(module kernel geo storage config plugin flight network planning study sweep app)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
