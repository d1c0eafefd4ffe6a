#pragma once
// Conversion between RgbdFrame and MRPT's RGB-D observation, mrpt::obs::CObservation3DRangeScan
// (forward-declared here; include <mrpt/obs/CObservation3DRangeScan.h> and link mrpt::obs to use it).
//
// The observation carries: range image as depth (range_is_depth = true) in rangeUnits 0.001 m, the
// colour image (RGB, same size), cameraParams = cameraParamsIntensity = the frame's intrinsics,
// relativePoseIntensityWRTDepth = the pure rotation (0,0,0,-90deg,0,-90deg) of coinciding cameras,
// sensorPose = the camera on the car (MRPT axes: x forward, y left, z up), maxRange and the
// timestamp (see kSimulationEpoch).
#include <memory>
#include <string>

#include "lightnav/render/rgbd_frame.h"

namespace mrpt::obs {
class CObservation3DRangeScan;
}

namespace lightnav::render {

inline const char* const kDefaultRgbdSensorLabel = "RGBD";

// MRPT reads a zero timestamp as "no timestamp" (INVALID_TIMESTAMP), so simulated time t (s) goes
// into MRPT observations and rawlogs as the UNIX time kSimulationEpoch + t (2001-09-09 01:46:40 UTC
// plus t): a run's first frame at t = 0 keeps a valid timestamp in rawlog-edit and RawLogViewer.
inline constexpr double kSimulationEpoch = 1.0e9;

// Fills `obs` from `frame`: timestamp = UNIX time epoch + frame.timestamp; maxRange (m) is stored as
// the observation's maxRange.
void toObservation(const RgbdFrame& frame, mrpt::obs::CObservation3DRangeScan& obs,
                   const std::string& sensorLabel = kDefaultRgbdSensorLabel, double maxRange = 10.0,
                   double epoch = kSimulationEpoch);
std::shared_ptr<mrpt::obs::CObservation3DRangeScan> makeObservation(
    const RgbdFrame& frame, const std::string& sensorLabel = kDefaultRgbdSensorLabel,
    double maxRange = 10.0, double epoch = kSimulationEpoch);

// An RgbdFrame from any CObservation3DRangeScan (e.g. from a real camera's rawlog): depth in mm
// (ranges converted to z-depth when range_is_depth is false, rounded, 0 where invalid or beyond
// 65.535 m), colour as RGB (grey images replicated; empty if the observation has none), intrinsics
// from cameraParams, sensor_on_car = sensor_in_world = sensorPose (an observation does not know the
// robot's pose), car_pose zero, timestamp = its UNIX time minus `epoch` (kSimulationEpoch gives
// back the simulated time of a lightnav recording; 0 keeps a real camera's UNIX time).
// Loads externally stored images. Throws lightnav::Error (prefixed with `context`, e.g. the file and
// observation number) if it has no range image, or its colour image differs in size from the range
// image, or an external image cannot be loaded.
RgbdFrame frameFromObservation(const mrpt::obs::CObservation3DRangeScan& obs,
                               const std::string& context = "observation", double epoch = 0);

}  // namespace lightnav::render
