#include "lightnav/studies/tum_import.h"

#include <mrpt/core/Clock.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/poses/CPose3D.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/render/depth_time.h"
#include "lightnav/render/rawlog_writer.h"
#include "lightnav/vslam/render_frames.h"
#include "lightnav/vslam/tum_reader.h"

namespace lightnav::studies {
namespace {

const char* const kLabel = "KINECT";
const char* const kGroundTruthLabel = "GROUND_TRUTH";

bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}

std::string parentOf(const std::string& p) {
  const auto slash = p.rfind('/');
  return slash == std::string::npos ? std::string() : p.substr(0, slash);
}

std::string extensionOf(const std::string& p) {
  const auto dot = p.rfind('.'), slash = p.rfind('/');
  return dot == std::string::npos || (slash != std::string::npos && dot < slash) ? std::string(".png") : p.substr(dot);
}

std::string stamp(double t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

mrpt::img::TCamera tcameraOf(const vslam::RgbdCamera& c) {
  mrpt::img::TCamera cam;
  cam.cameraName = c.name;
  cam.ncols = std::uint32_t(c.width);
  cam.nrows = std::uint32_t(c.height);
  cam.setIntrinsicParamsFromValues(c.fx, c.fy, c.cx, c.cy);
  if (c.hasDistortion()) {
    cam.distortion = mrpt::img::DistortionModel::plumb_bob;
    cam.dist.fill(0);
    cam.dist[0] = c.k1, cam.dist[1] = c.k2, cam.dist[2] = c.p1, cam.dist[3] = c.p2, cam.dist[4] = c.k3;
  } else {
    cam.distortion = mrpt::img::DistortionModel::none;
  }
  return cam;
}

void copyFile(const std::string& from, const std::string& to) {
  const std::string bytes = readWholeFile(from);
  std::ofstream out(to, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.close();
  if (!out) throw Error(to + ": cannot write (disk full or not writable?)");
}

// Everything into `images` (a temporary folder) and `writer`; the caller commits.
TumImportSummary importInto(const vslam::TumSequence& seq, const vslam::RgbdCamera& camera, const std::string& images,
                            render::RawlogWriter& writer, long maxFrames) {
  TumImportSummary s;
  const std::size_t n = maxFrames >= 0 ? std::min(seq.size(), std::size_t(maxFrames)) : seq.size();
  const std::vector<vslam::StampedPose>& truth = seq.groundTruth();
  const mrpt::img::TCamera cam = tcameraOf(camera);
  std::size_t g = 0;
  auto writeTruthUntil = [&](double t) {  // ground truth up to time t, in time order with the frames
    for (; g < truth.size() && truth[g].t <= t; ++g) {
      const render::Pose3 b = vslam::sensorPoseOfOptical(truth[g].T_wc);
      mrpt::obs::CObservationRobotPose gt;
      gt.sensorLabel = kGroundTruthLabel;
      gt.timestamp = mrpt::Clock::fromDouble(truth[g].t);
      gt.pose.mean = mrpt::poses::CPose3D(b.x, b.y, b.z, b.yaw, b.pitch, b.roll);
      gt.pose.cov.setZero();
      writer.write(gt);
      ++s.ground_truth_poses;
    }
  };
  vslam::RgbdInput in;
  for (std::size_t i = 0; i < n; ++i) {
    const vslam::TumFrameEntry& e = seq.frames()[i];
    seq.loadInto(i, camera, in);  // every check of `track --tum`: decodable, 16-bit depth, sizes
    writeTruthUntil(e.t_rgb);
    const std::string base = std::string(kLabel) + "_" + stamp(e.t_rgb);
    if (e.t_depth != e.t_rgb) writer.writeComment(e.t_rgb, render::formatDepthTime(e.t_depth), render::kDepthTimeLabel);

    mrpt::obs::CObservation3DRangeScan obs;
    obs.sensorLabel = kLabel;
    obs.timestamp = mrpt::Clock::fromDouble(e.t_rgb);
    obs.sensorPose = mrpt::poses::CPose3D();
    obs.maxRange = 10.0f;
    obs.hasRangeImage = true;
    obs.range_is_depth = true;
    obs.rangeUnits = float(1.0 / camera.depth_factor);
    obs.rangeImage_setSize(in.height, in.width);
    for (int r = 0; r < in.height; ++r)
      for (int c = 0; c < in.width; ++c) obs.rangeImage(r, c) = in.depth[std::size_t(r) * in.width + c];
    try {
      obs.rangeImage_convertToExternalStorage(base + "_RANGES.bin", images);  // MRPT writes the file
    } catch (const std::exception&) {
      throw Error(joinPath(images, base + "_RANGES.bin") + ": cannot write the range image");
    }
    const std::string intensityName = base + "_INT" + extensionOf(e.rgb_path);
    copyFile(e.rgb_path, joinPath(images, intensityName));
    obs.hasIntensityImage = true;
    obs.intensityImage.setExternalStorage(intensityName);
    obs.intensityImageChannel = mrpt::obs::CObservation3DRangeScan::CH_VISIBLE;
    obs.cameraParams = cam;
    obs.cameraParamsIntensity = cam;
    obs.relativePoseIntensityWRTDepth = mrpt::poses::CPose3D(0, 0, 0, -M_PI / 2, 0, -M_PI / 2);  // one camera
    writer.write(obs);
    ++s.frames;
  }
  writeTruthUntil(1e300);  // the rest of the ground truth
  return s;
}

}  // namespace

std::string externalImagesDirFor(const std::string& rawlogPath) {
  const auto slash = rawlogPath.rfind('/');
  const auto dot = rawlogPath.rfind('.');
  const bool hasExt = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (hasExt ? rawlogPath.substr(0, dot) : rawlogPath) + "_Images";
}

TumImportSummary importTumToRawlog(const std::string& tumDir, const vslam::RgbdCamera& camera,
                                   const std::string& rawlogPath, long maxFrames) {
  const vslam::TumSequence seq = vslam::TumSequence::open(tumDir);
  const std::string images = externalImagesDirFor(rawlogPath);
  const std::string parent = parentOf(rawlogPath);
  const bool makeParent = !parent.empty() && !exists(parent);
  const std::string tmpImages = temporaryPathFor(images), oldImages = temporaryPathFor(images) + "-old";
  auto cleanUp = [&] {
    removeTree(tmpImages);
    if (makeParent) removeTree(parent);
  };
  try {
    if (makeParent) makeDirectories(parent);
    makeDirectories(tmpImages);
    render::RawlogWriter writer(rawlogPath, 1, /*epoch=*/0.0);
    // MRPT's writers of external files resolve names against its global path base: keep it.
    const std::string savedBase = mrpt::img::CImage::getImagesPathBase();
    TumImportSummary s;
    try {
      s = importInto(seq, camera, tmpImages, writer, maxFrames);
    } catch (...) {
      mrpt::img::CImage::setImagesPathBase(savedBase);
      throw;
    }
    mrpt::img::CImage::setImagesPathBase(savedBase);
    // The images first, then the log that names them. A previous import's folder is replaced.
    const bool replacing = exists(images);
    if (replacing) commitTemporaryFile(images, oldImages);
    commitTemporaryFile(tmpImages, images);
    writer.close();
    if (replacing) removeTree(oldImages);
    s.images_dir = images;
    return s;
  } catch (...) {
    cleanUp();
    throw;
  }
}

}  // namespace lightnav::studies
