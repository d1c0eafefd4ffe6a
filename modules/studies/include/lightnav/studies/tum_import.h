#pragma once
// `lightnav import-tum`: a TUM RGB-D sequence folder (vslam/tum_reader.h) as an MRPT rawlog in the
// form MRPT's RGB-D grabbers and rawlog-edit --externalize give it, images stored outside the log:
//   LOG.rawlog          observations-only, gzip; per frame a CObservation3DRangeScan (label
//                       "KINECT", timestamp = the colour image's) whose intensity image is the TUM
//                       colour image and whose range image is the TUM depth image (depth, rangeUnits =
//                       1 / the camera's depth factor, so the 16-bit values are kept as they are);
//                       cameraParams = cameraParamsIntensity = the camera's intrinsics and lens
//                       distortion (plumb bob), cameraName the camera's name (fr1, fr2, fr3); sensorPose
//                       the identity (the rig is the camera). Before it, when the depth image was
//                       taken at another time, a comment with that time (render/depth_time.h). The
//                       ground truth as CObservationRobotPose (label "GROUND_TRUTH") at its own times:
//                       the camera in MRPT's body axes (x forward, y left, z up), zero covariance.
//   LOG_Images/         KINECT_<time>_INT.png (the TUM colour file, byte for byte) and
//                       KINECT_<time>_RANGES.bin (MRPT's external range image file: gzip, rows and
//                       columns, then the 16-bit values); the log names them relative to this folder.
// Objects are in time order. Both outputs appear only complete: the images folder is built under a
// temporary name and renamed, then the log; on any error neither is left (nor a folder created for
// them).
#include <cstddef>
#include <string>

#include "lightnav/vslam/camera.h"

namespace lightnav::studies {

struct TumImportSummary {
  std::size_t frames = 0;
  std::size_t ground_truth_poses = 0;
  std::string images_dir;  // LOG_Images
};

// Imports the first `maxFrames` frames (all if < 0). Throws lightnav::Error (one line naming the file)
// for a bad TUM folder or image, or an unwritable output.
TumImportSummary importTumToRawlog(const std::string& tumDir, const vslam::RgbdCamera& camera,
                                   const std::string& rawlogPath, long maxFrames = -1);

// "LOG_Images" for "LOG.rawlog" (the folder MRPT looks for next to a log).
std::string externalImagesDirFor(const std::string& rawlogPath);

}  // namespace lightnav::studies
