# vertisim_add_plugin(<name> SOURCES <src>... [LIBRARIES <lib>...] [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
#
# Builds one plugin library: a MODULE that links the SDK only (plus LIBRARIES, e.g. a solver),
# hides every symbol but the manifest hook, and is named lib<name>.so. The same function works in
# the VertiSim++ tree and, after find_package(vertisim), in a plugin project of its own.
function(vertisim_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "vertisim_add_plugin(${name}): SOURCES is required")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET vertisim_sdk)
    target_link_libraries(${name} PRIVATE vertisim_sdk ${ARG_LIBRARIES})
  else()
    target_link_libraries(${name} PRIVATE vertisim::sdk ${ARG_LIBRARIES})
  endif()
  set_target_properties(${name} PROPERTIES
    CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    PREFIX "lib")
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED VERTISIM_BUILD_PLUGIN_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${VERTISIM_BUILD_PLUGIN_DIR}")
  endif()
  if(NOT ARG_NO_INSTALL AND DEFINED VERTISIM_PLUGIN_INSTALL_DIR)
    install(TARGETS ${name} LIBRARY DESTINATION "${VERTISIM_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()
