#include "lightnav/render/mrpt_observation.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <zlib.h>

#include <sys/stat.h>

#include <cmath>
#include <cstring>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/render/image_file_check.h"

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

// The "externally stored" flags of a range scan and of an image are protected members read the same
// way: a derived type may name them, and the pointer to member it forms applies to any object.
struct RangeScanFlags : mrpt::obs::CObservation3DRangeScan {
  static bool rangeImageExternal(const mrpt::obs::CObservation3DRangeScan& obs) {
    return flagOf(obs.*(&RangeScanFlags::m_rangeImage_external_stored));
  }
};
struct ImageFlags : mrpt::img::CImage {
  static bool external(const mrpt::img::CImage& img) { return flagOf(img.*(&ImageFlags::m_imgIsExternalStorage)); }
};

// MRPT asserts (an mrpt::ExceptionWithCallBack, not a lightnav::Error) on external names of fewer
// than three characters when it makes them absolute; a damaged rawlog can hold any name.
void requireExternalName(const std::string& name, const std::string& what, const std::string& context) {
  if (name.size() < 3)
    throw Error(context + ": " + what + " is marked as stored in an external file but names '" + name +
                "' (expected a file name)");
}

bool isRegularFile(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::uint32_t littleEndian32(const std::string& b, std::size_t at) {
  return std::uint32_t(static_cast<unsigned char>(b[at])) | std::uint32_t(static_cast<unsigned char>(b[at + 1])) << 8 |
         std::uint32_t(static_cast<unsigned char>(b[at + 2])) << 16 | std::uint32_t(static_cast<unsigned char>(b[at + 3])) << 24;
}

// Inflates a whole gzip file (or reads a plain one) into `out`; "" or what is wrong with it.
std::string gzipFileProblem(const std::string& file, std::string& out) {
  gzFile f = ::gzopen(file.c_str(), "rb");
  if (!f) return "cannot open it";
  char buf[1 << 16];
  int n = 0;
  while ((n = ::gzread(f, buf, sizeof buf)) > 0) out.append(buf, std::size_t(n));
  int err = Z_OK;
  ::gzerror(f, &err);
  const int closed = ::gzclose_r(f);
  if (n < 0 || err != Z_OK || closed != Z_OK)
    return err == Z_BUF_ERROR || closed == Z_BUF_ERROR ? "truncated gzip data" : "damaged gzip data";
  return "";
}

// The externally stored intensity image, decoded (8-bit grey, BGR or BGRA as in the file).
cv::Mat decodeExternalImage(const std::string& file, const std::string& context) {
  std::string bytes;
  try {
    readWholeFile(file, bytes);
  } catch (const Error&) {
    throw Error(file + ": cannot read the external intensity image of " + context);
  }
  const std::string problem = imageFileProblem(bytes);
  if (!problem.empty()) throw Error(file + ": damaged external intensity image of " + context + ": " + problem);
  cv::Mat img;
  try {
    img = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, bytes.data()), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty()) throw Error(file + ": damaged external intensity image of " + context + ": cannot decode it");
  return img;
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

RgbdObservation readObservation(const mrpt::obs::CObservation3DRangeScan& obs, const std::string& context, double epoch,
                                bool decodeExternalIntensity) {
  if (flagOf(obs.hasRangeImage) && RangeScanFlags::rangeImageExternal(obs)) {
    requireExternalName(obs.rangeImage_getExternalStorageFile(""), "range image", context);
    const std::string file = obs.rangeImage_getExternalStorageFileAbsolutePath("");
    if (!isRegularFile(file)) throw Error(file + ": missing external range image of " + context);
    const bool text = file.size() > 4 && file.compare(file.size() - 4, 4, ".txt") == 0;
    // MRPT reads a truncated gzip range file without complaint (the missing ranges stay zero): the
    // stream is checked whole first, and its length against the size it declares after loading.
    std::string bytes;
    if (!text) {
      const std::string problem = gzipFileProblem(file, bytes);
      if (!problem.empty()) throw Error(file + ": damaged external range image of " + context + ": " + problem);
    }
    try {
      obs.load();  // MRPT reads its own ".bin" (gzip) or ".txt" range files
    } catch (const std::exception&) {
      throw Error(file + ": damaged external range image of " + context +
                  " (expected MRPT's range image file: its size, then the 16-bit ranges)");
    }
    const std::size_t rows = std::size_t(obs.rangeImage.rows()), cols = std::size_t(obs.rangeImage.cols());
    if (!text && bytes.size() >= 8 && littleEndian32(bytes, 0) == rows && littleEndian32(bytes, 4) == cols &&
        bytes.size() != 8 + 2 * rows * cols)
      throw Error(file + ": damaged external range image of " + context + ": " + std::to_string(bytes.size() - 8) +
                  " bytes of ranges for " + std::to_string(cols) + "x" + std::to_string(rows) + " (expected " +
                  std::to_string(2 * rows * cols) + ")");
  }
  if (!flagOf(obs.hasRangeImage) || obs.rangeImage.rows() == 0)
    throw Error(context + ": 3D range scan has no range image (expected a depth camera observation)");
  RgbdObservation out;
  RgbdFrame& f = out.frame;
  const int W = int(obs.rangeImage.cols()), H = int(obs.rangeImage.rows());
  f.intrinsics.width = W;
  f.intrinsics.height = H;
  f.intrinsics.fx = obs.cameraParams.fx();
  f.intrinsics.fy = obs.cameraParams.fy();
  f.intrinsics.cx = obs.cameraParams.cx();
  f.intrinsics.cy = obs.cameraParams.cy();
  out.camera_name = obs.cameraParams.cameraName;
  if (obs.cameraParams.distortion == mrpt::img::DistortionModel::plumb_bob) {
    out.k1 = obs.cameraParams.k1(), out.k2 = obs.cameraParams.k2(), out.p1 = obs.cameraParams.p1();
    out.p2 = obs.cameraParams.p2(), out.k3 = obs.cameraParams.k3();
  }
  f.timestamp = mrpt::Clock::toDouble(obs.timestamp) - epoch;
  f.sensor_on_car = fromCPose3D(obs.sensorPose);
  f.sensor_in_world = f.sensor_on_car;

  f.depth_mm.resize(std::size_t(W) * H);
  const double toMetres = obs.rangeUnits;
  const bool isDepth = flagOf(obs.range_is_depth);
  for (int r = 0; r < H; ++r) {
    for (int c = 0; c < W; ++c) {
      double z = obs.rangeImage(r, c) * toMetres;
      if (!isDepth) {  // a range along the pixel's ray: divide by the ray's length per unit depth
        const double x = (c - f.intrinsics.cx) / f.intrinsics.fx, y = (r - f.intrinsics.cy) / f.intrinsics.fy;
        z /= std::sqrt(1 + x * x + y * y);
      }
      const double mm = std::round(z * 1000);
      f.depth_mm[std::size_t(r) * W + c] = (mm > 0 && mm <= 65535) ? std::uint16_t(mm) : std::uint16_t(0);
    }
  }
  // Depth in its own units: 1/rangeUnits a whole number (float rangeUnits: 0.0002f is 1/4999.99987).
  const double perMetre = toMetres > 0 ? 1.0 / toMetres : 0;
  if (isDepth && perMetre >= 1 && perMetre <= 1e6 && std::abs(perMetre - std::round(perMetre)) < 1e-4 * perMetre &&
      std::round(perMetre) != 1000) {
    out.depth_per_metre = std::round(perMetre);
    out.depth_native.resize(std::size_t(W) * H);
    for (int r = 0; r < H; ++r)
      for (int c = 0; c < W; ++c) out.depth_native[std::size_t(r) * W + c] = obs.rangeImage(r, c);
  }

  if (!flagOf(obs.hasIntensityImage)) return out;
  cv::Mat external;
  const cv::Mat* img = nullptr;
  if (ImageFlags::external(obs.intensityImage)) {
    requireExternalName(obs.intensityImage.getExternalStorageFile(), "colour image", context);
    out.intensity_file = obs.intensityImage.getExternalStorageFileAbsolutePath();
    if (!isRegularFile(out.intensity_file)) throw Error(out.intensity_file + ": missing external intensity image of " + context);
    if (!decodeExternalIntensity) return out;
    external = decodeExternalImage(out.intensity_file, context);
    img = &external;
  } else {
    img = &obs.intensityImage.asCvMatRef();
  }
  if (img->cols != W || img->rows != H)
    throw Error(context + ": colour image is " + std::to_string(img->cols) + "x" + std::to_string(img->rows) +
                " but the range image is " + std::to_string(W) + "x" + std::to_string(H) +
                " (expected registered images of one size)");
  cv::Mat rgb;
  if (img->type() == CV_8UC3) cv::cvtColor(*img, rgb, cv::COLOR_BGR2RGB);
  else if (img->type() == CV_8UC4) cv::cvtColor(*img, rgb, cv::COLOR_BGRA2RGB);
  else if (img->type() == CV_8UC1) cv::cvtColor(*img, rgb, cv::COLOR_GRAY2RGB);
  else
    throw Error(context + ": colour image has an unsupported pixel format (expected 8-bit grey or colour)");
  f.rgb.assign(rgb.data, rgb.data + std::size_t(W) * H * 3);
  return out;
}

RgbdFrame frameFromObservation(const mrpt::obs::CObservation3DRangeScan& obs, const std::string& context, double epoch) {
  return readObservation(obs, context, epoch).frame;
}

}  // namespace lightnav::render
