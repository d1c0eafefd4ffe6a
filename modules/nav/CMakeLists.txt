lightnav_add_module(nav
  SOURCES src/simulated_car.cpp src/navigator.cpp src/run_metrics.cpp src/scenario_run.cpp src/bench_runner.cpp
          src/run_recorder.cpp src/tum_export.cpp
  PUBLIC_DEPS lightnav::planning lightnav::sim
  PRIVATE_DEPS lightnav::render)
