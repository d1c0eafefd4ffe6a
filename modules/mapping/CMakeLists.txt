# lightnav::mapping — occupancy grid from depth frames at given camera poses (MRPT's
# COccupancyGridMap2D inside), ROS map_server PGM/YAML and MRPT .gridmap files, costmap_2d-style
# inflation with its PNG, obstacle extraction into oriented rectangles and SRP circle covers
# (docs/mapping.md). MRPT and OpenCV stay out of the public headers.
find_package(mrpt-maps REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-serialization REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ZLIB REQUIRED)

lightnav_add_module(mapping
  SOURCES
    src/occupancy_grid.cpp src/mapping_options.cpp src/grid_builder.cpp src/band_scan.cpp src/mrpt_grid.cpp
    src/enclosed_holes.cpp src/map_server_files.cpp src/gridmap_file.cpp
    src/costmap.cpp src/costmap_image.cpp src/obstacle_extraction.cpp src/circle_cover.cpp
    src/map_evaluation.cpp src/frontiers.cpp src/costmap_paths.cpp
  PUBLIC_DEPS lightnav::render
  PRIVATE_DEPS mrpt::maps mrpt::obs mrpt::io mrpt::serialization opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB)
# The per-pixel back-projection loop never reads errno or floating-point flags.
target_compile_options(lightnav_mapping PRIVATE -fno-math-errno -fno-trapping-math)
