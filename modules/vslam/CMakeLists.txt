# lightnav::vslam — the RGB-D tracker (docs/tracker.md): ORB features over a cell grid, grid matching,
# LK + RANSAC epipolar outlier culling, motion-only, local and full bundle adjustment, keyframes, the
# atlas (save/load) and relocalisation in it; TUM sequence reading and trajectory evaluation. OpenCV
# stays out of the public headers (Eigen is in them); MRPT only in mrpt_pose.h (CPose3DPDFGaussian
# conversion). TUM PNGs are inflated with libdeflate (src/png_decoder.h).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d video calib3d)
find_package(mrpt-poses REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

lightnav_add_module(vslam
  SOURCES
    src/se3.cpp src/camera.cpp src/features.cpp src/matching.cpp src/epipolar.cpp src/pose_optimizer.cpp
    src/map.cpp src/keyframe_culling.cpp src/local_ba.cpp src/full_ba.cpp src/pose_graph.cpp src/loop_closing.cpp src/atlas.cpp src/atlas_file.cpp src/relocalizer.cpp
    src/tracker_options.cpp src/tracker.cpp src/frame_pipeline.cpp src/tracker_stages.cpp src/tracker_keyframes.cpp
    src/tum_reader.cpp src/png_decoder.cpp src/trajectory.cpp src/trajectory_plot.cpp src/mrpt_pose.cpp
  PUBLIC_DEPS lightnav::common Eigen3::Eigen mrpt::poses
  PRIVATE_DEPS Threads::Threads opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d opencv_video opencv_calib3d ZLIB::ZLIB PkgConfig::LIBDEFLATE)
# The inner loops (projections, Hamming distances, normal equations) never read errno or FP flags.
target_compile_options(lightnav_vslam PRIVATE -fno-math-errno -fno-trapping-math)

# Rendered frames (and, through them, MRPT rawlogs) as tracker input, when the renderer is in the build.
if(TARGET lightnav_render)
  target_sources(lightnav_vslam PRIVATE src/render_frames.cpp src/rawlog_frames.cpp)
  target_link_libraries(lightnav_vslam PUBLIC lightnav::render)
endif()
