# The `vertisim` command line and the run pipeline behind it.
# The templates of `vertisim new-plugin` are files under templates/, embedded into the binary at
# build time: a build-tree, installed or moved vertisim scaffolds the same project, with no
# template folder to find at run time.
file(GLOB_RECURSE vertisim_plugin_templates CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/templates/*")
add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/templates.cpp"
  COMMAND ${CMAKE_COMMAND} -DTEMPLATE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/templates
    -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/templates.cpp
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  DEPENDS ${vertisim_plugin_templates} ${CMAKE_CURRENT_SOURCE_DIR}/embed_templates.cmake
  COMMENT "Embedding the new-plugin templates")

add_library(vertisim_app STATIC commands.cpp compare_command.cpp flight_commands.cpp new_plugin_command.cpp output_folder.cpp output_volume.cpp plan_commands.cpp process_pool.cpp progress.cpp scenario_run.cpp study_command.cpp host_files.cpp sweep_command.cpp sweep_runs.cpp variant_scenario.cpp slurm_backend.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/templates.cpp")
target_include_directories(vertisim_app PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_app PUBLIC vertisim_sweep vertisim_study vertisim_config vertisim_plugin vertisim_network vertisim_planning vertisim_flight vertisim_geo vertisim_kernel
  spdlog::spdlog)

# The study finds its Python modules (figures, report) in the source tree when run from the
# build tree, and in <prefix>/share/vertisim when installed.
target_compile_definitions(vertisim_app PRIVATE VERTISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERTISIM_VERSION="${PROJECT_VERSION}")
install(FILES ${PROJECT_SOURCE_DIR}/python/vertisim_figures.py ${PROJECT_SOURCE_DIR}/python/vertisim_report.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/vertisim)

add_executable(vertisim main.cpp)
target_link_libraries(vertisim PRIVATE vertisim_app CLI11::CLI11)
target_compile_definitions(vertisim PRIVATE VERTISIM_VERSION="${PROJECT_VERSION}")
set_target_properties(vertisim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
# `vertisim` needs the shipped plugins to do anything useful; build them with it.
add_dependencies(vertisim vertisim_all_plugins)
install(TARGETS vertisim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
