lightnav_add_test(test_nav
  SOURCES test_navigator.cpp test_local_obstacle_layer.cpp test_nav_options.cpp test_visual_localizer.cpp
          test_teb_controller.cpp test_depth_stop_check.cpp test_localized_robot.cpp
  DEPS lightnav::nav lightnav::vslam lightnav::world lightnav::render lightnav::sim)
