# lightnav::nav — the navigation loop (docs/architecture.md): the navigator over the RobotInterface
# seam, the camera tracker as the robot's localisation, the TEB controller with its local obstacle
# layer, the map's obstacles for the planners, and the run metrics. Nothing here knows a simulator.
lightnav_add_module(nav
  SOURCES src/scenario_sections.cpp src/navigator.cpp src/run_metrics.cpp src/visual_localizer.cpp src/localized_robot.cpp
          src/mapped_obstacles.cpp src/local_obstacle_layer.cpp src/local_layer_options.cpp src/sparse_group_cover.cpp
          src/teb_controller.cpp src/teb_controller_options.cpp src/depth_stop_check.cpp src/depth_stop_options.cpp
          src/stop_checked_robot.cpp
          src/local_planner_registry.cpp src/global_controller_local_planner.cpp src/teb_local_planner.cpp
  # render is public: RobotInterface hands out render::RgbdFrame (a plain value type).
  PUBLIC_DEPS lightnav::planning lightnav::local lightnav::render lightnav::mapping
  PRIVATE_DEPS lightnav::vslam)
