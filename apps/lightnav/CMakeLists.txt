add_executable(lightnav main.cpp cli_args.cpp scenario_args.cpp output_dir.cpp command_run.cpp command_plan.cpp)
target_link_libraries(lightnav PRIVATE lightnav::report lightnav::nav lightnav::planning)
target_compile_definitions(lightnav PRIVATE LIGHTNAV_VERSION="${PROJECT_VERSION}")
