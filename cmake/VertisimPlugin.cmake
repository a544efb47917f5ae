# vertisim_add_plugin(<name> SOURCES <src>... [MANIFEST <file>] [LIBRARIES <lib>...]
#                     [OUTPUT_DIRECTORY <dir>] [NO_INSTALL])
#
# Builds one plugin library lib<name>.so: a MODULE that links the SDK only (plus LIBRARIES, e.g.
# a solver), hides every symbol but the manifest hook, and lands in the build tree's plugin folder.
# The same function works in the VertiSim++ tree and, after find_package(vertisim), in a plugin
# project of its own.
#
# With MANIFEST, the model SOURCES also form a static library <name>_impl (what unit tests link
# to construct the plugin classes directly) and only the MANIFEST file, which holds the one
# VERTISIM_PLUGINS(...) line, goes into the module on top of it.
function(vertisim_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY;MANIFEST" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "vertisim_add_plugin(${name}): SOURCES is required")
  endif()
  if(TARGET vertisim_sdk)
    set(sdk_target vertisim_sdk)
  else()
    set(sdk_target vertisim::sdk)
  endif()

  if(ARG_MANIFEST)
    add_library(${name}_impl STATIC ${ARG_SOURCES})
    target_link_libraries(${name}_impl PUBLIC ${sdk_target} ${ARG_LIBRARIES})
    target_include_directories(${name}_impl PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
    set_target_properties(${name}_impl PROPERTIES
      CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON POSITION_INDEPENDENT_CODE ON
      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    add_library(${name} MODULE ${ARG_MANIFEST})
    target_link_libraries(${name} PRIVATE ${name}_impl)
  else()
    add_library(${name} MODULE ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${sdk_target} ${ARG_LIBRARIES})
  endif()

  set_target_properties(${name} PROPERTIES
    CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    PREFIX "lib")
  # Refuse undefined symbols at link time rather than at load time, and keep the symbols of
  # static libraries linked in (the SDK's) out of the export table: only the manifest hook shows.
  target_link_options(${name} PRIVATE "LINKER:--no-undefined" "LINKER:--exclude-libs,ALL")
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED VERTISIM_BUILD_PLUGIN_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${VERTISIM_BUILD_PLUGIN_DIR}")
  endif()
  if(NOT ARG_NO_INSTALL AND DEFINED VERTISIM_PLUGIN_INSTALL_DIR)
    install(TARGETS ${name} LIBRARY DESTINATION "${VERTISIM_PLUGIN_INSTALL_DIR}")
  endif()
  if(NOT ARG_NO_INSTALL)
    set_property(GLOBAL APPEND PROPERTY VERTISIM_SHIPPED_PLUGINS ${name})
  endif()
endfunction()
