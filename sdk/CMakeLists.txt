# The SDK: headers a plugin compiles against plus a small library (units, Params, AtomicFile,
# UTC times, vertiport lookup).
# Standard library only. Linked into the host and into every plugin.
add_library(vertisim_sdk STATIC
  src/atomic_file.cpp
  src/fleet_planner.cpp
  src/json_text.cpp
  src/network.cpp
  src/params.cpp
  src/plugin.cpp
  src/text_lines.cpp
  src/trip_formation.cpp
  src/units.cpp
  src/utc_time.cpp)
add_library(vertisim::sdk ALIAS vertisim_sdk)
target_include_directories(vertisim_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(vertisim_sdk PUBLIC cxx_std_20)
set_target_properties(vertisim_sdk PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sdk)
# A sanitized SDK (cmake/Sanitizers.cmake) passes its flags on to whatever links it, in this tree
# and through the installed package: an instrumented library needs an instrumented link.
if(VERTISIM_SANITIZER_FLAGS)
  target_compile_options(vertisim_sdk INTERFACE ${VERTISIM_SANITIZER_FLAGS})
  target_link_options(vertisim_sdk INTERFACE "-fsanitize=${VERTISIM_SANITIZE}")
endif()

install(TARGETS vertisim_sdk EXPORT vertisimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
