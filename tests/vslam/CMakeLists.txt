find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)

lightnav_add_test(test_vslam_tum_reader SOURCES test_tum_reader.cpp DEPS lightnav::vslam opencv_core opencv_imgcodecs)
lightnav_add_test(test_vslam_trajectory SOURCES test_trajectory_eval.cpp DEPS lightnav::vslam)
lightnav_add_test(test_vslam_geometry SOURCES test_geometry.cpp DEPS lightnav::vslam)
lightnav_add_test(test_vslam_pose_optimizer SOURCES test_pose_optimizer.cpp DEPS lightnav::vslam)
lightnav_add_test(test_vslam_matching SOURCES test_matching.cpp DEPS lightnav::vslam opencv_core opencv_imgproc opencv_features2d)
lightnav_add_test(test_vslam_tracker SOURCES test_tracker.cpp DEPS lightnav::vslam opencv_core opencv_imgproc)
