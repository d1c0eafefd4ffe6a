#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/system/datetime.h>

#include <Eigen/Geometry>

#include <cmath>

#include "image_file.h"
#include "lightnav/common/error.h"
#include "lightnav/render/camera_model.h"
#include "lightnav/render/depth_time.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/rawlog_reader.h"
#include "lightnav/render/recording_start.h"
#include "lightnav/vslam/render_frames.h"

namespace lightnav::vslam {
namespace {

// The tracker's model of the camera that took an observation. A log written by `lightnav import-tum`
// names its TUM camera (cameraParams.cameraName fr1, fr2 or fr3) with that camera's exact intrinsics
// and distortion: it is tracked with that camera (its virtual baseline, rolling shutter) as
// `track --tum` would. Any other camera: cameraFor (the rendered camera's model) with the log's
// distortion. The depth units are the log's.
RgbdCamera cameraOf(const render::RgbdObservation& o) {
  const render::PinholeIntrinsics& k = o.frame.intrinsics;
  const std::string& name = o.camera_name;
  if (name == "fr1" || name == "fr2" || name == "fr3") {
    RgbdCamera t = tumCamera(name);
    if (t.width == k.width && t.height == k.height && t.fx == k.fx && t.fy == k.fy && t.cx == k.cx && t.cy == k.cy &&
        t.k1 == o.k1 && t.k2 == o.k2 && t.p1 == o.p1 && t.p2 == o.p2 && t.k3 == o.k3) {
      t.depth_factor = o.depth_per_metre;
      return t;
    }
  }
  RgbdCamera c = cameraFor(k);
  c.k1 = o.k1, c.k2 = o.k2, c.p1 = o.p1, c.p2 = o.p2, c.k3 = o.k3;
  c.depth_factor = o.depth_per_metre;
  return c;
}

Eigen::Isometry3d bodyPose(const render::Pose3& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p.pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(p.roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x, p.y, p.z);
  return T;
}

}  // namespace

struct RawlogFrames::Impl {
  std::string path;
  render::RawlogReader reader;
  std::vector<StampedPose> truth;
  std::size_t frames = 0, objects = 0;
  bool haveIntrinsics = false;
  render::PinholeIntrinsics intrinsics;
  render::Pose3 lastSensorOnCar;
  double lastFrameTime = -1;
  std::optional<double> depthTime;  // of the next frame's depth image (import-tum's comment)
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
    const std::string where = im.path + ": observation " + std::to_string(im.objects);
    if (const auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(obs)) {
      const render::RgbdObservation o = render::readObservation(*scan, where, 0.0, /*decodeExternalIntensity=*/false);
      const render::RgbdFrame& f = o.frame;
      const render::PinholeIntrinsics& k = f.intrinsics;
      if (!im.haveIntrinsics) {
        im.intrinsics = k;
        im.haveIntrinsics = true;
      } else if (k.width != im.intrinsics.width || k.height != im.intrinsics.height || k.fx != im.intrinsics.fx ||
                 k.fy != im.intrinsics.fy || k.cx != im.intrinsics.cx || k.cy != im.intrinsics.cy) {
        throw Error(where + ": camera intrinsics differ from the first frame's (expected one camera per log)");
      }
      camera = cameraOf(o);
      frame = inputFromFrame(f);
      if (!o.intensity_file.empty()) {
        // An image file is read as the TUM reader reads its files: the same checks and pixels.
        int w = 0, h = 0;
        loadGreyImageFile(o.intensity_file, "intensity image of " + where, w, h, frame.gray);
        if (w != k.width || h != k.height)
          throw Error(o.intensity_file + " (intensity image of " + where + "): image is " + std::to_string(w) + "x" +
                      std::to_string(h) + " but the range image is " + std::to_string(k.width) + "x" +
                      std::to_string(k.height) + " (expected registered images of one size)");
      }
      if (!o.depth_native.empty()) frame.depth = o.depth_native;
      if (im.depthTime) frame.depth_time_offset = *im.depthTime - f.timestamp;
      im.depthTime.reset();
      im.lastSensorOnCar = f.sensor_on_car;
      im.lastFrameTime = f.timestamp;
      ++im.frames;
      return true;
    }
    if (const auto comment = std::dynamic_pointer_cast<mrpt::obs::CObservationComment>(obs)) {
      const auto start = render::parseRecordingStart(comment->text, where);
      if (start) im.knownStart = opticalPoseInWorld(render::composeOnCar(start->car_start, start->sensor_on_car));
      if (const auto t = render::parseDepthTime(comment->text, where)) im.depthTime = *t;
      continue;
    }
    if (const auto gt = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(obs)) {
      const double t = mrpt::Clock::toDouble(gt->timestamp);
      const auto& m = gt->pose.mean;
      const bool planar = m.z() == 0 && m.pitch() == 0 && m.roll() == 0;
      if (planar && im.lastFrameTime >= 0 && std::abs(t - im.lastFrameTime) <= 1e-4) {
        // lightnav's recordings: the car's pose at the frame before it.
        const Pose2 car{m.x(), m.y(), m.yaw()};
        im.truth.push_back({t, opticalPoseInWorld(render::composeOnCar(car, im.lastSensorOnCar))});
      } else if (!planar) {
        // A pose of the rig at its own time (a motion-capture trajectory, import-tum's ground truth):
        // the camera is it composed with the frames' sensor pose (the last frame's; none yet: the
        // rig's own pose, as the frames of import-tum have it).
        const render::Pose3 rig{m.x(), m.y(), m.z(), m.yaw(), m.pitch(), m.roll()};
        im.truth.push_back({t, bodyPose(rig) * opticalPoseInWorld(im.lastSensorOnCar)});
      }
    }
  }
  return false;
}

}  // namespace lightnav::vslam
