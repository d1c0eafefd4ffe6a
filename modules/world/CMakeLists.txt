lightnav_add_module(world
  SOURCES src/obstacle.cpp src/scenario_loader.cpp
  PUBLIC_DEPS lightnav::common)
