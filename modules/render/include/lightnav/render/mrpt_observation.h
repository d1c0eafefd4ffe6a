#pragma once
// Conversion between RgbdFrame and MRPT's RGB-D observation, mrpt::obs::CObservation3DRangeScan
// (forward-declared here; include <mrpt/obs/CObservation3DRangeScan.h> and link mrpt::obs to use it).
//
// The observation carries: range image as depth (range_is_depth = true) in rangeUnits 0.001 m, the
// colour image (RGB, same size), cameraParams = cameraParamsIntensity = the frame's intrinsics,
// relativePoseIntensityWRTDepth = the pure rotation (0,0,0,-90deg,0,-90deg) of coinciding cameras,
// sensorPose = the camera on the car (MRPT axes: x forward, y left, z up), maxRange, stdError and
// the timestamp (mrpt::Clock::fromDouble of the frame's timestamp in seconds).
#include <memory>
#include <string>

#include "lightnav/render/rgbd_frame.h"

namespace mrpt::obs {
class CObservation3DRangeScan;
}

namespace lightnav::render {

inline const char* const kDefaultRgbdSensorLabel = "RGBD";

// Fills `obs` from `frame`. maxRange (m) is stored as the observation's maxRange.
void toObservation(const RgbdFrame& frame, mrpt::obs::CObservation3DRangeScan& obs,
                   const std::string& sensorLabel = kDefaultRgbdSensorLabel, double maxRange = 10.0);
std::shared_ptr<mrpt::obs::CObservation3DRangeScan> makeObservation(
    const RgbdFrame& frame, const std::string& sensorLabel = kDefaultRgbdSensorLabel,
    double maxRange = 10.0);

// An RgbdFrame from any CObservation3DRangeScan (e.g. from a real camera's rawlog): depth in mm
// (ranges converted to z-depth when range_is_depth is false, rounded, 0 where invalid or beyond
// 65.535 m), colour as RGB (grey images replicated), intrinsics from cameraParams, sensor_on_car =
// sensor_in_world = sensorPose (an observation does not know the robot's pose), car_pose zero.
// Loads externally stored images. Throws lightnav::Error (prefixed with `context`, e.g. the file and
// observation number) if it has no range image, or its colour image differs in size from the range
// image, or an external image cannot be loaded.
RgbdFrame frameFromObservation(const mrpt::obs::CObservation3DRangeScan& obs,
                               const std::string& context = "observation");

}  // namespace lightnav::render
