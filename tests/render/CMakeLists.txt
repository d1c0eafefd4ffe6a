find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-serialization REQUIRED)

lightnav_add_test(test_render_camera SOURCES test_renderer.cpp
  DEPS lightnav::render opencv_core opencv_imgproc opencv_features2d)
lightnav_add_test(test_render_mrpt_observation SOURCES test_mrpt_observation.cpp
  DEPS lightnav::render mrpt::obs)
lightnav_add_test(test_render_rawlog SOURCES test_rawlog.cpp
  DEPS lightnav::render mrpt::obs mrpt::io mrpt::serialization)
lightnav_add_test(test_render_frame_faults SOURCES test_frame_faults.cpp DEPS lightnav::render)
