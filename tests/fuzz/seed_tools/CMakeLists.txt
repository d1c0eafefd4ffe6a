# Stand-alone (not part of the lightnav build): writes the rawlog seeds derived from a recording.
#   cmake -S tests/fuzz/seed_tools -B /tmp/seed_tools && cmake --build /tmp/seed_tools
#   (cd tests/fuzz/corpus/rawlog && /tmp/seed_tools/make_rawlog_seeds tiny_recording.rawlog.gz)
cmake_minimum_required(VERSION 3.16)
project(lightnav_fuzz_seed_tools CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-serialization REQUIRED)
add_executable(make_rawlog_seeds make_rawlog_seeds.cpp)
target_link_libraries(make_rawlog_seeds PRIVATE mrpt::obs mrpt::io mrpt::serialization)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
add_executable(make_image_seeds make_image_seeds.cpp)
target_link_libraries(make_image_seeds PRIVATE opencv_core opencv_imgcodecs)
