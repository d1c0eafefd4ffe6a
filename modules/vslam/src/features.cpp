#include "lightnav/vslam/features.h"
#include "lightnav/vslam/prepared_frame.h"

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "lightnav/common/error.h"
#include "lightnav/common/stopwatch.h"

namespace lightnav::vslam {

// Two versions chosen when the library loads (GCC/clang function multi-versioning): the POPCNT
// instruction where the CPU has it, else the generic bit count (baseline x86-64 has no POPCNT, and
// without it __builtin_popcountll is a libgcc call, 3 % of a tracked frame). Not under
// ThreadSanitizer: the loader runs the version resolver before TSan's runtime is up, and the
// instrumented resolver crashes (scripts/tsan.sh).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("popcnt", "default")))
#endif
int hammingDistance(const Descriptor& a, const Descriptor& b) {
  int d = 0;
  for (int k = 0; k < 4; ++k) {
    std::uint64_t x, y;
    std::memcpy(&x, a.data() + 8 * k, 8);
    std::memcpy(&y, b.data() + 8 * k, 8);
    d += __builtin_popcountll(x ^ y);
  }
  return d;
}

int FeatureGrid::cellOf(double x, double y) const {
  if (!(x >= min_x && x < max_x && y >= min_y && y < max_y)) return -1;
  int c, r;
  cellCoords(x, y, c, r);
  return r * cols + c;
}

void FeatureGrid::cellCoords(double x, double y, int& c, int& r) const {
  c = std::clamp(int(std::floor((x - min_x) / cell_size)), 0, cols - 1);
  r = std::clamp(int(std::floor((y - min_y) / cell_size)), 0, rows - 1);
}

int FeatureSet::withDepth() const {
  int n = 0;
  for (const auto& k : keypoints) n += k.depth > 0;
  return n;
}

void assignGrid(FeatureSet& set, const FeatureGrid& layout) {
  set.grid = layout;
  set.grid.cells.assign(std::size_t(layout.cols) * layout.rows, {});
  set.grid_id.assign(set.keypoints.size(), -1);
  for (std::size_t i = 0; i < set.keypoints.size(); ++i) {
    int c, r;
    set.grid.cellCoords(set.keypoints[i].ux, set.keypoints[i].uy, c, r);
    const int id = r * set.grid.cols + c;
    set.grid_id[i] = id;
    set.grid.cells[std::size_t(id)].push_back(int(i));
  }
}

double depthAt(const RgbdInput& frame, double depthFactor, int c, int r, const ExtractorOptions& o) {
  if (c < 0 || r < 0 || c >= frame.width || r >= frame.height) return 0;
  if (frame.depth.size() != std::size_t(frame.width) * std::size_t(frame.height)) return 0;
  const std::uint16_t* d = frame.depth.data();
  const double z = d[std::size_t(r) * frame.width + c] / depthFactor;
  if (!(z >= o.min_depth && z <= o.max_depth)) return 0;
  if (o.depth_edge > 0) {
    std::uint16_t lo = 0xFFFF, hi = 0;
    for (int rr = std::max(0, r - 1); rr <= std::min(frame.height - 1, r + 1); ++rr)
      for (int cc = std::max(0, c - 1); cc <= std::min(frame.width - 1, c + 1); ++cc) {
        const std::uint16_t v = d[std::size_t(rr) * frame.width + cc];
        if (v == 0) return 0;  // a hole next to it: an edge of the sensor's coverage
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
    if ((hi - lo) / depthFactor > o.depth_edge * z) return 0;
  }
  return z;
}

void compensateDepthTiming(FeatureSet& set, const RgbdInput& frame, const RgbdCamera& cam, const Eigen::Vector3d& omega,
                           const ExtractorOptions& o) {
  if (frame.depth.size() != std::size_t(frame.width) * std::size_t(frame.height)) return;
  const double th = omega.norm() * frame.depth_time_offset;
  if (std::abs(th) < 1e-9) return;
  // X_depth = R X_colour with R = exp(-[omega] dt): the camera turned by omega dt in between.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-th, omega.normalized()).toRotationMatrix();
  for (Keypoint& k : set.keypoints) {
    const Eigen::Vector3d ray((k.ox - cam.cx) / cam.fx, (k.oy - cam.cy) / cam.fy, 1.0);
    const Eigen::Vector3d rd = R * ray;
    k.depth = 0;
    k.u_right = -1;
    if (!(rd.z() > 1e-6)) continue;
    const Eigen::Vector2d pd = cam.distort({cam.fx * rd.x() / rd.z() + cam.cx, cam.fy * rd.y() / rd.z() + cam.cy});
    const double zd = depthAt(frame, cam.depth_factor, int(std::lround(pd.x())), int(std::lround(pd.y())), o);
    if (!(zd > 0)) continue;
    const double z = (R.transpose() * (rd * (zd / rd.z()))).z();
    if (z >= o.min_depth && z <= o.max_depth) {
      k.depth = float(z);
      k.u_right = float(k.ux - cam.bf / z);
    }
  }
}

void correctRollingShutter(FeatureSet& set, const RgbdCamera& cam, const Eigen::Vector3d& omega) {
  for (Keypoint& k : set.keypoints) {
    const Eigen::Vector2d u = cam.rollingShutterCorrect({k.ox, k.oy}, k.y, omega);
    k.ux = float(u.x()), k.uy = float(u.y());
    if (k.depth > 0) k.u_right = float(k.ux - cam.bf / k.depth);
  }
  assignGrid(set, set.grid);
}

struct FeatureExtractor::Impl {
  RgbdCamera cam;
  ExtractorOptions opt;
  cv::Ptr<cv::ORB> orb;
  FeatureGrid grid;
  std::vector<double> scale, invSigma2;
};

FeatureExtractor::FeatureExtractor(const RgbdCamera& camera, const ExtractorOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.cam = camera;
  im.opt = options;
  const int candidates = std::max(options.features, int(std::lround(options.features * options.oversample)));
  // Edge threshold 19 and patch 31 as ORB-SLAM; Harris score ranks the candidates.
  im.orb = cv::ORB::create(candidates, float(options.scale), options.levels, 19, 0, 2, cv::ORB::HARRIS_SCORE, 31,
                           options.fast_threshold);
  for (int l = 0; l < options.levels; ++l) {
    im.scale.push_back(std::pow(options.scale, l));
    im.invSigma2.push_back(1.0 / (im.scale.back() * im.scale.back()));
  }
  // Undistorted image bounds: the extremes of the undistorted image border.
  FeatureGrid& g = im.grid;
  g.cell_size = options.cell_size;
  g.min_x = g.min_y = 1e300;
  g.max_x = g.max_y = -1e300;
  const int n = 32;
  for (int k = 0; k <= n; ++k) {
    const double fx = double(camera.width) * k / n, fy = double(camera.height) * k / n;
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(fx, 0), Eigen::Vector2d(fx, camera.height),
                                     Eigen::Vector2d(0, fy), Eigen::Vector2d(camera.width, fy)}) {
      const Eigen::Vector2d u = camera.undistort(p);
      g.min_x = std::min(g.min_x, u.x()), g.max_x = std::max(g.max_x, u.x());
      g.min_y = std::min(g.min_y, u.y()), g.max_y = std::max(g.max_y, u.y());
    }
  }
  g.cols = std::max(1, int(std::ceil((g.max_x - g.min_x) / g.cell_size)));
  g.rows = std::max(1, int(std::ceil((g.max_y - g.min_y) / g.cell_size)));
  g.cells.assign(std::size_t(g.cols) * g.rows, {});
}

FeatureExtractor::~FeatureExtractor() = default;
FeatureExtractor::FeatureExtractor(FeatureExtractor&&) noexcept = default;
FeatureExtractor& FeatureExtractor::operator=(FeatureExtractor&&) noexcept = default;

const FeatureGrid& FeatureExtractor::emptyGrid() const { return impl_->grid; }
const RgbdCamera& FeatureExtractor::camera() const { return impl_->cam; }
const ExtractorOptions& FeatureExtractor::options() const { return impl_->opt; }
double FeatureExtractor::levelScale(int level) const { return impl_->scale[std::size_t(level)]; }
double FeatureExtractor::levelInvSigma2(int level) const { return impl_->invSigma2[std::size_t(level)]; }

FeatureSet FeatureExtractor::extract(const RgbdInput& frame) const {
  const Impl& im = *impl_;
  const RgbdCamera& cam = im.cam;
  if (frame.width != cam.width || frame.height != cam.height ||
      frame.gray.size() != std::size_t(frame.width) * std::size_t(frame.height))
    throw Error("frame at t=" + std::to_string(frame.timestamp) + ": image is " + std::to_string(frame.width) + "x" +
                std::to_string(frame.height) + " (expected " + std::to_string(cam.width) + "x" +
                std::to_string(cam.height) + " as the camera '" + cam.name + "')");
  const bool hasDepth = frame.depth.size() == frame.gray.size();

  FeatureSet out;
  out.grid = im.grid;
  const cv::Mat img(frame.height, frame.width, CV_8U, const_cast<std::uint8_t*>(frame.gray.data()));
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  im.orb->detectAndCompute(img, cv::noArray(), kps, desc);
  if (kps.empty()) return out;

  // Bucket the candidates by cell (undistorted position), strongest first in each cell.
  std::vector<Eigen::Vector2d> und(kps.size());
  std::vector<std::vector<int>> buckets(out.grid.cells.size());
  for (std::size_t i = 0; i < kps.size(); ++i) {
    // cv::ORB reports a level-l corner at pixel p_l as p_l * s_l; with the pyramid's pixel-centre
    // aligned resizing the level-0 position of that pixel centre is (p_l + 0.5) s_l - 0.5.
    const int level = std::clamp(kps[i].octave, 0, im.opt.levels - 1);
    const float shift = float(0.5 * (im.scale[std::size_t(level)] - 1.0));
    kps[i].pt.x += shift;
    kps[i].pt.y += shift;
    und[i] = cam.undistort({kps[i].pt.x, kps[i].pt.y});
    const int id = out.grid.cellOf(und[i].x(), und[i].y());
    if (id >= 0) buckets[id].push_back(int(i));
  }
  for (auto& b : buckets)
    std::sort(b.begin(), b.end(), [&](int a, int c) {
      return kps[a].response != kps[c].response ? kps[a].response > kps[c].response : a < c;
    });
  std::vector<int> chosen;
  chosen.reserve(std::size_t(im.opt.features));
  for (std::size_t rank = 0; int(chosen.size()) < im.opt.features; ++rank) {
    bool any = false;
    for (const auto& b : buckets) {
      if (rank >= b.size()) continue;
      any = true;
      chosen.push_back(b[rank]);
      if (int(chosen.size()) >= im.opt.features) break;
    }
    if (!any) break;
  }

  out.keypoints.reserve(chosen.size());
  out.descriptors.reserve(chosen.size());
  out.grid_id.reserve(chosen.size());
  for (int i : chosen) {
    const cv::KeyPoint& k = kps[std::size_t(i)];
    Keypoint p;
    p.x = k.pt.x, p.y = k.pt.y;
    p.ox = p.ux = float(und[i].x());
    p.oy = p.uy = float(und[i].y());
    p.level = std::clamp(k.octave, 0, im.opt.levels - 1);
    p.angle = k.angle;
    p.response = k.response;
    if (hasDepth) {
      const int c = std::clamp(int(std::lround(k.pt.x)), 0, frame.width - 1);
      const int r = std::clamp(int(std::lround(k.pt.y)), 0, frame.height - 1);
      const double z = depthAt(frame, cam.depth_factor, c, r, im.opt);
      if (z > 0) {
        p.depth = float(z);
        p.u_right = float(p.ux - cam.bf / z);
      }
    }
    Descriptor d;
    std::memcpy(d.data(), desc.ptr<std::uint8_t>(i), 32);
    const int id = out.grid.cellOf(p.ux, p.uy);
    out.grid.cells[id].push_back(int(out.keypoints.size()));
    out.grid_id.push_back(id);
    out.keypoints.push_back(p);
    out.descriptors.push_back(d);
  }
  return out;
}

void prepareFeatures(const FeatureExtractor& extractor, PreparedFrame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  frame.features = extractor.extract(frame.input);
  frame.extract_ms = msSince(t0);
}

}  // namespace lightnav::vslam
