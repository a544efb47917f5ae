# The plugin host: search path, Boost.DLL loading with the ABI handshake, plugin instances.
add_library(vertisim_plugin STATIC catalog.cpp plugin_activity.cpp guarded_models.cpp host_log.cpp search_path.cpp)
target_include_directories(vertisim_plugin PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_plugin PUBLIC vertisim_sdk spdlog::spdlog PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})

# An installed binary finds its plugins relative to itself (<bin>/../lib/vertisim/plugins), so
# the prefix given to `cmake --install --prefix` is the one searched, wherever it is moved later.
# Only an absolute VERTISIM_PLUGIN_INSTALL_DIR (or CMAKE_INSTALL_BINDIR) pins the folder.
if(IS_ABSOLUTE "${VERTISIM_PLUGIN_INSTALL_DIR}")
  set(plugin_dir_from_bindir "${VERTISIM_PLUGIN_INSTALL_DIR}")
elseif(IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}")
  set(plugin_dir_from_bindir "${CMAKE_INSTALL_PREFIX}/${VERTISIM_PLUGIN_INSTALL_DIR}")
else()
  file(RELATIVE_PATH plugin_dir_from_bindir "/prefix/${CMAKE_INSTALL_BINDIR}"
    "/prefix/${VERTISIM_PLUGIN_INSTALL_DIR}")
endif()
target_compile_definitions(vertisim_plugin PRIVATE
  VERTISIM_BUILD_DIR="${PROJECT_BINARY_DIR}"
  VERTISIM_BUILD_PLUGIN_DIR="${VERTISIM_BUILD_PLUGIN_DIR}"
  VERTISIM_PLUGIN_DIR_FROM_BINDIR="${plugin_dir_from_bindir}")
