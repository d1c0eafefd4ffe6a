lightnav_add_test(test_nav
  SOURCES test_navigator.cpp test_mapping_route.cpp test_local_obstacle_layer.cpp test_nav_options.cpp
  DEPS lightnav::nav lightnav::world lightnav::render)
