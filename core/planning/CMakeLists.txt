# Planning inputs for the fleet-size optimizer, built from the scenario's models.
add_library(vertisim_planning STATIC planning_inputs.cpp plan_file.cpp plan_profile.cpp)
target_include_directories(vertisim_planning PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(vertisim_planning PUBLIC vertisim_sdk PRIVATE vertisim_config)
