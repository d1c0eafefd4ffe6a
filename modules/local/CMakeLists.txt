lightnav_add_module(local
  SOURCES
    src/local_problem.cpp src/teb_options.cpp src/scenario_sections.cpp src/teb_band.cpp src/teb_nlp.cpp src/ipopt_band_solver.cpp
    src/teb_planner.cpp
  PUBLIC_DEPS lightnav::planning
  PRIVATE_DEPS PkgConfig::IPOPT lightnav::ipopt_ldl)
