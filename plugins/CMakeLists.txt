# The shipped plugins: one folder per family (wind, aircraft, charger, demand, dispatch, output,
# planner), and in it one folder per plugin library, each with its own CMakeLists.txt calling
# vertisim_add_plugin (cmake/VertisimPlugin.cmake). A folder without a CMakeLists.txt is skipped
# (aircraft/constant_power, the minimal reference plugin, is maintained separately). Helpers
# that are not plugins live beside them: wind/field is a static library of space-time
# interpolation of gridded u/v data, linked into the gridded, synthetic and GRIB2 wind plugins
# (not into the host).

# Adds every subfolder of `family` (relative to this folder) that has a CMakeLists.txt, in sorted
# order, so a new plugin folder needs no edit here.
function(vertisim_add_plugin_family family)
  set(folder "${CMAKE_CURRENT_SOURCE_DIR}/${family}")
  file(GLOB children LIST_DIRECTORIES true RELATIVE "${folder}" CONFIGURE_DEPENDS "${folder}/*")
  list(SORT children)
  foreach(child IN LISTS children)
    if(EXISTS "${folder}/${child}/CMakeLists.txt")
      add_subdirectory("${family}/${child}")
    endif()
  endforeach()
endfunction()

foreach(family wind aircraft charger demand dispatch output planner)
  vertisim_add_plugin_family(${family})
endforeach()
