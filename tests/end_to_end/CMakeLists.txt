lightnav_add_test(test_cli
  SOURCES test_cli_errors.cpp test_paper_room_runs.cpp test_bench.cpp test_record.cpp test_vslam_run.cpp test_map.cpp test_interrupt.cpp test_faults.cpp test_soak.cpp test_teb_run.cpp test_settings_ini.cpp cli_runner.cpp
  DEPS lightnav::planning lightnav::world lightnav::render lightnav::mapping)
target_include_directories(test_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../planning)
target_compile_definitions(test_cli PRIVATE LIGHTNAV_BINARY="$<TARGET_FILE:lightnav>")
add_dependencies(test_cli lightnav)
