# lightnav::render — the synthetic RGB-D camera (docs/rendering.md), its MRPT observation and rawlog
# reading/writing. MRPT and OpenCV stay out of the public headers (MRPT types are forward-declared).
find_package(mrpt-obs REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-serialization REQUIRED)
find_package(mrpt-img REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

lightnav_add_module(render
  SOURCES
    src/camera_model.cpp src/render_options.cpp src/scenario_sections.cpp src/scene_geometry.cpp
    src/texture.cpp src/gaussian_table.cpp src/decoration.cpp src/scene.cpp
    src/ray_caster.cpp src/surface_shading.cpp src/sensor_model.cpp src/renderer.cpp
    src/frame_images.cpp src/mrpt_observation.cpp src/frame_faults.cpp
    src/gz_stream.cpp src/rawlog_writer.cpp src/rawlog_reader.cpp src/rawlog_probe.cpp src/recording_start.cpp src/depth_time.cpp
    src/image_file_check.cpp
  # mrpt::obs is public: the API hands out MRPT observations (forward-declared in the headers).
  PUBLIC_DEPS lightnav::world mrpt::obs
  PRIVATE_DEPS mrpt::io mrpt::serialization mrpt::img opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB
               PkgConfig::LIBDEFLATE Threads::Threads)
# The per-pixel loops: without errno handling sqrt stays one instruction, and without trapping
# semantics the compiler may if-convert (and so vectorise) loops with float-to-int conversions.
# Neither changes any result: lightnav never reads errno or floating-point exception flags.
target_compile_options(lightnav_render PRIVATE -fno-math-errno -fno-trapping-math)

# Writes the documentation's example frames (docs/images/render_rgb.png, render_depth.png).
add_executable(lightnav_render_snapshot tools/render_snapshot.cpp)
target_link_libraries(lightnav_render_snapshot PRIVATE lightnav::render)
