# ecCodes through pkg-config. Debian's eccodes.pc points its include dir at a folder that does
# not exist (../../include relative to the .pc file), which an IMPORTED_TARGET refuses, so take
# presence and version from pkg-config and the paths from find_path/find_library.
pkg_check_modules(ECCODES REQUIRED eccodes)
find_path(VERTISIM_ECCODES_INCLUDE_DIR eccodes.h
  HINTS ${ECCODES_INCLUDEDIR} ${ECCODES_INCLUDE_DIRS}
  PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE})
find_library(VERTISIM_ECCODES_LIBRARY NAMES eccodes HINTS ${ECCODES_LIBDIR} ${ECCODES_LIBRARY_DIRS})
if(NOT VERTISIM_ECCODES_INCLUDE_DIR OR NOT VERTISIM_ECCODES_LIBRARY)
  message(FATAL_ERROR "ecCodes ${ECCODES_VERSION}: eccodes.h or libeccodes not found")
endif()
if(NOT TARGET vertisim_eccodes)
  add_library(vertisim_eccodes INTERFACE)
  target_include_directories(vertisim_eccodes INTERFACE ${VERTISIM_ECCODES_INCLUDE_DIR})
  target_link_libraries(vertisim_eccodes INTERFACE ${VERTISIM_ECCODES_LIBRARY})
endif()

vertisim_add_plugin(vertisim_wind_grib2
  SOURCES grib2_wind.cpp grib2_message_check.cpp
  MANIFEST manifest.cpp
  LIBRARIES vertisim_wind_field vertisim_eccodes)
