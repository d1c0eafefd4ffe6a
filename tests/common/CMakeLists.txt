lightnav_add_test(test_common SOURCES test_config.cpp test_text_and_output.cpp test_csv_reader.cpp test_geometry.cpp DEPS lightnav::common)
