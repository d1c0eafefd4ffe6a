lightnav_add_bench(bench_vslam SOURCES bench_tracker.cpp DEPS lightnav::vslam opencv_core)

if(TARGET lightnav_render)
  add_executable(vslam_synthetic_study vslam_synthetic_study.cpp)
  target_link_libraries(vslam_synthetic_study PRIVATE lightnav::vslam lightnav::render lightnav::world)
  target_compile_definitions(vslam_synthetic_study PRIVATE LIGHTNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
