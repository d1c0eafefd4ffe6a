# lightnav::rig — the simulated car and everything one scenario run needs around the navigator: the
# Box2D car with its rendered camera behind the RobotInterface seam, the camera localisation on it,
# the [faults], the run recorder, and runScenario (one `lightnav run`).
lightnav_add_module(rig
  SOURCES src/simulated_car.cpp src/simulated_rig.cpp src/scenario_run.cpp src/run_recorder.cpp
    src/camera_thumbnails.cpp src/map_faults.cpp
  # vslam is public: SimulatedRig takes the atlas to relocalise in and reports the tracker's poses;
  # planning: RunResult holds the planning problem, map_faults.h changes one.
  PUBLIC_DEPS lightnav::nav lightnav::sim lightnav::render lightnav::vslam lightnav::world lightnav::planning
  PRIVATE_DEPS lightnav::local lightnav::mapping)
