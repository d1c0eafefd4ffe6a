lightnav_add_module(sim
  SOURCES src/simulator.cpp src/clearance.cpp
  PUBLIC_DEPS lightnav::world
  PRIVATE_DEPS box2d::box2d)
