lightnav_add_test(test_mapping_paper_room SOURCES test_paper_room_grid.cpp DEPS lightnav::mapping lightnav::render)
