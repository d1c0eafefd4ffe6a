find_package(mrpt-maps REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-serialization REQUIRED)

lightnav_add_test(test_mapping_paper_room SOURCES test_paper_room_grid.cpp DEPS lightnav::mapping lightnav::render)
lightnav_add_test(test_mapping_grid_files SOURCES test_grid_files.cpp DEPS lightnav::mapping mrpt::maps mrpt::io mrpt::serialization)
lightnav_add_test(test_mapping_costmap_obstacles SOURCES test_costmap_obstacles.cpp DEPS lightnav::mapping)
lightnav_add_test(test_mapping_coverage SOURCES test_map_coverage.cpp DEPS lightnav::mapping)
lightnav_add_test(test_mapping_frontiers SOURCES test_frontiers.cpp DEPS lightnav::mapping)
