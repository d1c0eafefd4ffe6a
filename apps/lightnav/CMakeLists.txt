add_executable(lightnav main.cpp cli_args.cpp scenario_args.cpp output_dir.cpp command_run.cpp command_plan.cpp
  command_bench.cpp command_generate.cpp random_rooms_args.cpp progress_bar.cpp command_track.cpp
  command_export_tum.cpp command_import_tum.cpp tum_args.cpp command_map.cpp map_making.cpp)
target_link_libraries(lightnav PRIVATE lightnav::report lightnav::studies lightnav::rig lightnav::nav lightnav::local lightnav::mapping lightnav::planning lightnav::render lightnav::vslam opencv_core)
target_compile_definitions(lightnav PRIVATE LIGHTNAV_VERSION="${PROJECT_VERSION}")
