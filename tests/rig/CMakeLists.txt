lightnav_add_test(test_rig
  SOURCES test_simulated_car.cpp test_simulated_rig.cpp test_local_planner_registry.cpp test_camera_thumbnails.cpp
    test_map_faults.cpp
  DEPS lightnav::rig lightnav::nav lightnav::world lightnav::sim lightnav::planning)
