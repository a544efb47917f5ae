# dispatch.on_demand: the paper's on-demand heuristic (seat fill or maximum wait, charge first,
# reposition, opportunistic top-up).
vertisim_add_plugin(vertisim_dispatch_on_demand
  SOURCES on_demand.cpp
  MANIFEST manifest.cpp)
