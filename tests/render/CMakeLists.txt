find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc features2d)
lightnav_add_test(test_render_camera SOURCES test_renderer.cpp
  DEPS lightnav::render opencv_core opencv_imgproc opencv_features2d)
