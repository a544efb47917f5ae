# dispatch.first_available: serve waiting passengers with the first aircraft that can fly them.
vertisim_add_plugin(vertisim_dispatch_first_available
  SOURCES first_available.cpp
  MANIFEST manifest.cpp)
