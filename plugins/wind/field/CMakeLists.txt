add_library(vertisim_wind_field STATIC wind_field.cpp wind_time.cpp)
target_include_directories(vertisim_wind_field PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vertisim_wind_field PUBLIC vertisim_sdk)
set_target_properties(vertisim_wind_field PROPERTIES
  CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
