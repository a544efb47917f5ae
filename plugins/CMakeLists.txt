# One folder per plugin family; each folder holds one or more plugin libraries.
foreach(family wind aircraft charger demand dispatch output planner)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt")
    add_subdirectory(${family})
  endif()
endforeach()
