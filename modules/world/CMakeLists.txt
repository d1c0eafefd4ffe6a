lightnav_add_module(world
  SOURCES src/obstacle.cpp src/scenario_loader.cpp src/scenario_writer.cpp src/room_generator.cpp src/faults.cpp src/random_walk.cpp
  PUBLIC_DEPS lightnav::common)
