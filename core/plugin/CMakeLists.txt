# The plugin host: search path, Boost.DLL loading with the ABI handshake, plugin instances.
add_library(vertisim_plugin STATIC catalog.cpp host_log.cpp search_path.cpp)
target_include_directories(vertisim_plugin PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_plugin PUBLIC vertisim_sdk spdlog::spdlog PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})
target_compile_definitions(vertisim_plugin PRIVATE
  VERTISIM_BUILD_PLUGIN_DIR="${VERTISIM_BUILD_PLUGIN_DIR}"
  VERTISIM_INSTALLED_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/vertisim/plugins")
