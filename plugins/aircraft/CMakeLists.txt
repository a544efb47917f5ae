# Aircraft models. constant_power is the minimal reference plugin (maintained separately).
add_subdirectory(lift_cruise)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/constant_power/CMakeLists.txt)
  add_subdirectory(constant_power)
endif()
