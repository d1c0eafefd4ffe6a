#include "lightnav/studies/tum_export.h"

#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/system/datetime.h>

#include <cstdio>
#include <sys/stat.h>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/rig/run_recorder.h"
#include "lightnav/render/camera_model.h"
#include "lightnav/render/frame_images.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/rawlog_reader.h"

namespace lightnav::studies {
namespace {
std::string stamp(double t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}
}  // namespace

namespace {
TumExportSummary exportInto(const std::string& rawlogPath, const std::string& dir) {
  render::RawlogReader reader(rawlogPath);
  makeDirectories(joinPath(dir, "rgb"));
  makeDirectories(joinPath(dir, "depth"));
  TumExportSummary summary;
  std::string rgbIndex = "# color images\n# timestamp filename\n", depthIndex = "# depth maps\n# timestamp filename\n";
  std::string groundTruth = "# ground truth of the camera (optical frame): timestamp tx ty tz qx qy qz qw\n";
  render::Pose3 lastSensorOnCar;
  double lastFrameTime = -1;
  std::size_t index = 0;
  while (const auto obs = reader.next()) {
    ++index;
    if (const auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(obs)) {
      const render::RgbdFrame frame =
          render::frameFromObservation(*scan, rawlogPath + ": observation " + std::to_string(index), 0.0);
      const std::string name = stamp(frame.timestamp) + ".png";
      if (!frame.rgb.empty()) {
        render::saveRgbPng(frame, joinPath(dir, "rgb/" + name));
        rgbIndex += stamp(frame.timestamp) + " rgb/" + name + "\n";
      }
      render::saveDepthTumPng(frame, joinPath(dir, "depth/" + name));
      depthIndex += stamp(frame.timestamp) + " depth/" + name + "\n";
      lastSensorOnCar = frame.sensor_on_car;
      lastFrameTime = frame.timestamp;
      ++summary.frames;
    } else if (const auto gt = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(obs)) {
      const double t = mrpt::Clock::toDouble(gt->timestamp);
      const auto& m = gt->pose.mean;
      if (m.z() == 0 && m.pitch() == 0 && m.roll() == 0) {
        // lightnav's recordings: the car's true pose at the frame just before it; the camera is that
        // pose composed with the frame's sensor pose on the car.
        if (lastFrameTime < 0 || std::abs(t - lastFrameTime) > 1e-4) continue;
        const Pose2 car{m.x(), m.y(), m.yaw()};
        groundTruth += rig::tumPoseLine(t, render::composeOnCar(car, lastSensorOnCar));
      } else {
        // A pose of the rig at its own time (import-tum's ground truth, a motion-capture trajectory),
        // as `track --rawlog` reads it: the camera is it composed with the frames' sensor pose (the
        // last frame's; none yet: the rig's own pose, as the frames of import-tum have it).
        const mrpt::poses::CPose3D sensor(lastSensorOnCar.x, lastSensorOnCar.y, lastSensorOnCar.z, lastSensorOnCar.yaw,
                                          lastSensorOnCar.pitch, lastSensorOnCar.roll);
        const mrpt::poses::CPose3D camera = m + sensor;
        groundTruth += rig::tumPoseLine(t, {camera.x(), camera.y(), camera.z(), camera.yaw(), camera.pitch(), camera.roll()});
      }
      ++summary.ground_truth_poses;
    }
  }
  if (summary.frames == 0) throw Error(rawlogPath + ": no RGB-D observation (expected CObservation3DRangeScan frames)");
  if (summary.ground_truth_poses > 0) writeFileAtomically(joinPath(dir, "groundtruth.txt"), groundTruth);
  writeFileAtomically(joinPath(dir, "depth.txt"), depthIndex);
  writeFileAtomically(joinPath(dir, "rgb.txt"), rgbIndex);
  return summary;
}
}  // namespace

TumExportSummary exportRawlogToTum(const std::string& rawlogPath, const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) == 0) return exportInto(rawlogPath, dir);  // an existing folder: fill it
  // A new folder is built under a temporary name and renamed when complete, so a failed export
  // (a damaged log, a full disk) leaves nothing behind.
  const std::string tmp = temporaryPathFor(dir);
  try {
    const TumExportSummary s = exportInto(rawlogPath, tmp);
    commitTemporaryFile(tmp, dir);
    return s;
  } catch (...) {
    removeTree(tmp);
    throw;
  }
}

}  // namespace lightnav::studies
