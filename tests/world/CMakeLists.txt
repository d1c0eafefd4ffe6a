lightnav_add_test(test_world SOURCES test_scenario_loader.cpp DEPS lightnav::world)
