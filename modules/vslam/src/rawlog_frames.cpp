#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/system/datetime.h>

#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/render/camera_model.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/rawlog_reader.h"
#include "lightnav/render/recording_start.h"
#include "lightnav/vslam/render_frames.h"

namespace lightnav::vslam {

struct RawlogFrames::Impl {
  std::string path;
  render::RawlogReader reader;
  std::vector<StampedPose> truth;
  std::size_t frames = 0, objects = 0;
  bool haveIntrinsics = false;
  render::PinholeIntrinsics intrinsics;
  render::Pose3 lastSensorOnCar;
  double lastFrameTime = -1;
  std::optional<Eigen::Isometry3d> knownStart;
  explicit Impl(const std::string& p) : path(p), reader(p) {}
};

RawlogFrames::RawlogFrames(const std::string& path) : impl_(std::make_unique<Impl>(path)) {}
RawlogFrames::~RawlogFrames() = default;
RawlogFrames::RawlogFrames(RawlogFrames&&) noexcept = default;
RawlogFrames& RawlogFrames::operator=(RawlogFrames&&) noexcept = default;

const std::vector<StampedPose>& RawlogFrames::groundTruth() const { return impl_->truth; }
std::size_t RawlogFrames::frames() const { return impl_->frames; }
std::optional<Eigen::Isometry3d> RawlogFrames::knownStart() const { return impl_->knownStart; }

bool RawlogFrames::next(RgbdInput& frame, RgbdCamera& camera) {
  Impl& im = *impl_;
  while (const auto obs = im.reader.next()) {
    ++im.objects;
    if (const auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(obs)) {
      const render::RgbdFrame f = render::frameFromObservation(*scan, im.path + ": observation " + std::to_string(im.objects), 0.0);
      const render::PinholeIntrinsics& k = f.intrinsics;
      if (!im.haveIntrinsics) {
        im.intrinsics = k;
        im.haveIntrinsics = true;
      } else if (k.width != im.intrinsics.width || k.height != im.intrinsics.height || k.fx != im.intrinsics.fx ||
                 k.fy != im.intrinsics.fy || k.cx != im.intrinsics.cx || k.cy != im.intrinsics.cy) {
        throw Error(im.path + ": observation " + std::to_string(im.objects) +
                    ": camera intrinsics differ from the first frame's (expected one camera per log)");
      }
      camera = cameraFor(k);
      frame = inputFromFrame(f);
      im.lastSensorOnCar = f.sensor_on_car;
      im.lastFrameTime = f.timestamp;
      ++im.frames;
      return true;
    }
    if (const auto comment = std::dynamic_pointer_cast<mrpt::obs::CObservationComment>(obs)) {
      const auto start = render::parseRecordingStart(comment->text, im.path + ": observation " + std::to_string(im.objects));
      if (start) im.knownStart = opticalPoseInWorld(render::composeOnCar(start->car_start, start->sensor_on_car));
      continue;
    }
    if (const auto gt = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(obs)) {
      const double t = mrpt::Clock::toDouble(gt->timestamp);
      if (im.lastFrameTime < 0 || std::abs(t - im.lastFrameTime) > 1e-4) continue;
      const auto& m = gt->pose.mean;
      const Pose2 car{m.x(), m.y(), m.yaw()};
      im.truth.push_back({t, opticalPoseInWorld(render::composeOnCar(car, im.lastSensorOnCar))});
    }
  }
  return false;
}

}  // namespace lightnav::vslam
