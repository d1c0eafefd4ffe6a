# lightnav::nav — the closed loop (DESIGN.md): the navigator over the RobotInterface seam, the
# simulated car (Box2D + rendered camera), the camera tracker as localisation, metrics, recording,
# the mapping drive.
lightnav_add_module(nav
  SOURCES src/simulated_car.cpp src/navigator.cpp src/run_metrics.cpp src/scenario_run.cpp src/bench_runner.cpp
          src/run_recorder.cpp src/tum_export.cpp src/visual_localizer.cpp src/localized_robot.cpp src/simulated_rig.cpp
          src/mapping_route.cpp src/mapping_drive.cpp src/mapped_obstacles.cpp
          src/local_obstacle_layer.cpp src/local_layer_options.cpp src/sparse_group_cover.cpp src/teb_controller.cpp src/teb_controller_options.cpp
  # render is public: RobotInterface hands out render::RgbdFrame (a plain value type).
  PUBLIC_DEPS lightnav::planning lightnav::local lightnav::sim lightnav::render lightnav::mapping
  PRIVATE_DEPS lightnav::vslam)
