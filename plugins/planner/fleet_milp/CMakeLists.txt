# planner.fleet_milp: the fleet-size and charging MILP (paper §IV-B) solved in process by CBC.
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc osi-clp)
vertisim_add_plugin(vertisim_planner_fleet_milp
  SOURCES fleet_milp.cpp fleet_solve.cpp fleet_model.cpp plan_check.cpp fleet_bounds.cpp
          cbc_driver.cpp solver_deadline.cpp fractional_dive.cpp coarse_pass.cpp cbc_log.cpp
          planner_plugin.cpp
  MANIFEST manifest.cpp
  LIBRARIES PkgConfig::CBC)
