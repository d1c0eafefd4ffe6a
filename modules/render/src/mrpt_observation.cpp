#include "lightnav/render/mrpt_observation.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

#include "lightnav/common/error.h"

namespace lightnav::render {
namespace {

mrpt::poses::CPose3D toCPose3D(const Pose3& p) { return mrpt::poses::CPose3D(p.x, p.y, p.z, p.yaw, p.pitch, p.roll); }

Pose3 fromCPose3D(const mrpt::poses::CPose3D& p) { return Pose3{p.x(), p.y(), p.z(), p.yaw(), p.pitch(), p.roll()}; }

mrpt::img::TCamera cameraOf(const PinholeIntrinsics& k) {
  mrpt::img::TCamera cam;
  cam.ncols = std::uint32_t(k.width);
  cam.nrows = std::uint32_t(k.height);
  cam.setIntrinsicParamsFromValues(k.fx, k.fy, k.cx, k.cy);
  cam.distortion = mrpt::img::DistortionModel::none;
  return cam;
}

// MRPT deserialises a bool by reading one byte into it, so a damaged rawlog can leave any value in
// hasRangeImage and the like, and reading such a bool is undefined behaviour (found by fuzzing):
// look at its byte instead. Any non-zero byte counts as true, as MRPT's own code takes it.
bool flagOf(const bool& b) {
  unsigned char byte = 0;
  std::memcpy(&byte, &b, 1);
  return byte != 0;
}

}  // namespace

void toObservation(const RgbdFrame& frame, mrpt::obs::CObservation3DRangeScan& obs, const std::string& sensorLabel,
                   double maxRange, double epoch) {
  const int W = frame.width(), H = frame.height();
  obs.sensorLabel = sensorLabel;
  obs.timestamp = mrpt::Clock::fromDouble(epoch + frame.timestamp);
  obs.sensorPose = toCPose3D(frame.sensor_on_car);
  obs.maxRange = float(maxRange);

  obs.hasRangeImage = true;
  obs.range_is_depth = true;
  obs.rangeUnits = 0.001f;
  obs.rangeImage_setSize(H, W);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) obs.rangeImage(r, c) = frame.depth_mm[std::size_t(r) * W + c];

  // MRPT images are BGR, like OpenCV's.
  const cv::Mat rgb(H, W, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  obs.hasIntensityImage = true;
  obs.intensityImage = mrpt::img::CImage(bgr, mrpt::img::DEEP_COPY);
  obs.intensityImageChannel = mrpt::obs::CObservation3DRangeScan::CH_VISIBLE;

  // One camera gives both images: same intrinsics, and the intensity camera (optical axes, z
  // forward) is the depth camera (MRPT axes, x forward) rotated by (-90, 0, -90) deg.
  obs.cameraParams = cameraOf(frame.intrinsics);
  obs.cameraParamsIntensity = obs.cameraParams;
  obs.relativePoseIntensityWRTDepth = mrpt::poses::CPose3D(0, 0, 0, -M_PI / 2, 0, -M_PI / 2);
}

std::shared_ptr<mrpt::obs::CObservation3DRangeScan> makeObservation(const RgbdFrame& frame, const std::string& sensorLabel,
                                                                    double maxRange, double epoch) {
  auto obs = std::make_shared<mrpt::obs::CObservation3DRangeScan>();
  toObservation(frame, *obs, sensorLabel, maxRange, epoch);
  return obs;
}

RgbdFrame frameFromObservation(const mrpt::obs::CObservation3DRangeScan& obs, const std::string& context, double epoch) {
  try {
    obs.load();  // externally stored range and intensity images
  } catch (const std::exception&) {
    throw Error(context + ": cannot load the externally stored images of this 3D range scan (expected them in the "
                          "rawlog's <name>_Images folder)");
  }
  if (!flagOf(obs.hasRangeImage) || obs.rangeImage.rows() == 0)
    throw Error(context + ": 3D range scan has no range image (expected a depth camera observation)");
  RgbdFrame f;
  const int W = int(obs.rangeImage.cols()), H = int(obs.rangeImage.rows());
  f.intrinsics.width = W;
  f.intrinsics.height = H;
  f.intrinsics.fx = obs.cameraParams.fx();
  f.intrinsics.fy = obs.cameraParams.fy();
  f.intrinsics.cx = obs.cameraParams.cx();
  f.intrinsics.cy = obs.cameraParams.cy();
  f.timestamp = mrpt::Clock::toDouble(obs.timestamp) - epoch;
  f.sensor_on_car = fromCPose3D(obs.sensorPose);
  f.sensor_in_world = f.sensor_on_car;

  f.depth_mm.resize(std::size_t(W) * H);
  const double toMetres = obs.rangeUnits;
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      double z = obs.rangeImage(r, c) * toMetres;
      if (!flagOf(obs.range_is_depth)) {  // a range along the pixel's ray: divide by the ray's length per unit depth
        const double x = (c - f.intrinsics.cx) / f.intrinsics.fx, y = (r - f.intrinsics.cy) / f.intrinsics.fy;
        z /= std::sqrt(1 + x * x + y * y);
      }
      const double mm = std::round(z * 1000);
      f.depth_mm[std::size_t(r) * W + c] = (mm > 0 && mm <= 65535) ? std::uint16_t(mm) : std::uint16_t(0);
    }
  }

  if (flagOf(obs.hasIntensityImage)) {
    const cv::Mat& img = obs.intensityImage.asCvMatRef();
    if (img.cols != W || img.rows != H)
      throw Error(context + ": colour image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                  " but the range image is " + std::to_string(W) + "x" + std::to_string(H) +
                  " (expected registered images of one size)");
    cv::Mat rgb;
    if (img.type() == CV_8UC3) cv::cvtColor(img, rgb, cv::COLOR_BGR2RGB);
    else if (img.type() == CV_8UC1) cv::cvtColor(img, rgb, cv::COLOR_GRAY2RGB);
    else
      throw Error(context + ": colour image has an unsupported pixel format (expected 8-bit grey or colour)");
    f.rgb.assign(rgb.data, rgb.data + std::size_t(W) * H * 3);
  }
  return f;
}

}  // namespace lightnav::render
