# Flight physics under wind: ISA atmosphere, wind triangle, the seven-phase profile, great-circle
# routes, the per-segment flight engine and en-masse flight tables.
add_library(vertisim_flight STATIC
  atmosphere.cpp
  wind_triangle.cpp
  flight_profile.cpp
  route.cpp
  flight_engine.cpp
  flight_table.cpp)
target_include_directories(vertisim_flight PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_flight PUBLIC vertisim_sdk vertisim_geo Threads::Threads)
