add_library(vertisim_geo STATIC great_circle.cpp)
target_include_directories(vertisim_geo PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_geo PUBLIC vertisim_sdk)
