#pragma once
// Conversion between RgbdFrame and MRPT's RGB-D observation, mrpt::obs::CObservation3DRangeScan
// (forward-declared here; include <mrpt/obs/CObservation3DRangeScan.h> and link mrpt::obs to use it).
//
// The observation carries: range image as depth (range_is_depth = true) in rangeUnits 0.001 m, the
// colour image (RGB, same size), cameraParams = cameraParamsIntensity = the frame's intrinsics,
// relativePoseIntensityWRTDepth = the pure rotation (0,0,0,-90deg,0,-90deg) of coinciding cameras,
// sensorPose = the camera on the car (MRPT axes: x forward, y left, z up), maxRange and the
// timestamp (see kSimulationEpoch).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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
// (ranges converted to z-depth when range_is_depth is false, any rangeUnits honoured, rounded, 0
// where invalid or beyond 65.535 m), colour as RGB (grey images replicated; empty if the
// observation has none), intrinsics from cameraParams, sensor_on_car = sensor_in_world = sensorPose
// (an observation does not know the robot's pose), car_pose zero, timestamp = its UNIX time minus
// `epoch` (kSimulationEpoch gives back the simulated time of a lightnav recording; 0 keeps a real
// camera's UNIX time).
// Externally stored images (MRPT's delayed-load convention: relative names resolved against
// CImage::getImagesPathBase(), which RawlogReader sets to the log's "<name>_Images" folder) are
// loaded: the intensity image from its image file (PNG chunk chain and CRCs, JPEG markers checked
// before decoding, so a damaged file never reaches libpng's stderr), the range image from MRPT's
// ".bin" or ".txt" file. Throws lightnav::Error (prefixed with `context`, e.g. the file and
// observation number) if it has no range image, or its colour image differs in size from the range
// image; a missing or damaged external file is one line naming that file and `context`.
RgbdFrame frameFromObservation(const mrpt::obs::CObservation3DRangeScan& obs,
                               const std::string& context = "observation", double epoch = 0);

// What a camera's observation carries beyond an RgbdFrame, for readers that model the camera
// (vslam::RawlogFrames).
struct RgbdObservation {
  RgbdFrame frame;             // as frameFromObservation gives it (rgb empty: see decodeExternalIntensity)
  std::string camera_name;     // cameraParams.cameraName
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;  // cameraParams' lens distortion (plumb bob; 0 = none)
  std::string intensity_file;  // the externally stored intensity image's path, "" if none or inline
  // The z-depth in the observation's own units when its range image holds depths (range_is_depth)
  // in a whole number of units per metre other than 1000 (TUM's 5000: 1/rangeUnits), so that no
  // precision is lost to millimetres; empty (and depth_per_metre 1000) when depth_mm is exact.
  std::vector<std::uint16_t> depth_native;
  double depth_per_metre = 1000;
};

// frameFromObservation and the rest. With decodeExternalIntensity false an externally stored
// intensity image is only checked to exist (intensity_file names it, frame.rgb stays empty): the
// caller decodes the file itself.
RgbdObservation readObservation(const mrpt::obs::CObservation3DRangeScan& obs, const std::string& context,
                                double epoch = 0, bool decodeExternalIntensity = true);

}  // namespace lightnav::render
