#The network model on the kernel : passengers, aircraft, chargers, dispatch commands, audit.
add_library(vertisim_network STATIC day_simulation.cpp)
    target_include_directories(vertisim_network PUBLIC ${PROJECT_SOURCE_DIR} / core)
        target_link_libraries(
            vertisim_network PUBLIC vertisim_sdk vertisim_kernel vertisim_plugin spdlog::spdlog)
