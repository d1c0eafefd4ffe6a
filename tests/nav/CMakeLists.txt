lightnav_add_test(test_nav
  SOURCES test_navigator.cpp
  DEPS lightnav::nav lightnav::world)
