#dispatch.optimized : flies the fleet plan(paper §IV - C) : a system manager assigns aircraft to
#the planned flights and charge sessions by location and SoC.
vertisim_add_plugin(
    vertisim_dispatch_optimized SOURCES optimized.cpp plan_itineraries.cpp MANIFEST manifest.cpp)
