# Plan time per metre of path as rooms grow at constant density (9 -> 576 tables).
lightnav_add_bench(bench_scaling SOURCES bench_scaling.cpp DEPS lightnav::planning)
# The log-log figure and table of docs/RESULTS.md (a measurement tool, not a unit benchmark).
add_executable(scaling_study scaling_study.cpp)
target_link_libraries(scaling_study PRIVATE lightnav::planning opencv_core opencv_imgproc opencv_imgcodecs)
