lightnav_add_test(test_sim SOURCES test_simulator.cpp DEPS lightnav::sim)
