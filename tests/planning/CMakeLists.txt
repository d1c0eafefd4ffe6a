lightnav_add_test(test_planning
  SOURCES test_clf_cbf_terms.cpp test_qp_solvers.cpp test_cbf_planner.cpp test_srp.cpp test_grid_route.cpp test_cbf_guide.cpp test_shortest_path.cpp
    test_apf_planner.cpp test_voronoi_diagram.cpp test_voronoi_planner.cpp baseline_test_support.cpp
  DEPS lightnav::planning)
