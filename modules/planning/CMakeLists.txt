lightnav_add_module(planning
  SOURCES
    src/problem.cpp src/srp.cpp src/rollout.cpp src/scenario_problem.cpp src/grid_route.cpp src/shortest_path.cpp src/planner_registry.cpp src/scenario_sections.cpp
    src/qp/qp_problem.cpp src/qp/active_set_solver.cpp src/qp/ipopt_solver.cpp
    src/cbf/cbf_options.cpp src/cbf/clf_cbf_terms.cpp src/cbf/clf_cbf_qp.cpp src/cbf/cbf_planner.cpp
    src/apf/apf_options.cpp src/apf/apf_potential.cpp src/apf/apf_controller.cpp src/apf/apf_planner.cpp
    src/voronoi/voronoi_options.cpp src/voronoi/obstacle_grid.cpp src/voronoi/voronoi_diagram.cpp
    src/voronoi/voronoi_roadmap.cpp src/voronoi/path_follower.cpp src/voronoi/voronoi_planner.cpp
  PUBLIC_DEPS lightnav::world
  PRIVATE_DEPS Eigen3::Eigen PkgConfig::IPOPT lightnav::ipopt_ldl)
