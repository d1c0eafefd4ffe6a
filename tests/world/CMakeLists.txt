lightnav_add_test(test_world SOURCES test_scenario_loader.cpp test_room_generator.cpp test_faults.cpp DEPS lightnav::world)
