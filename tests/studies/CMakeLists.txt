lightnav_add_test(test_studies
  SOURCES test_mapping_route.cpp
  DEPS lightnav::studies lightnav::world)
