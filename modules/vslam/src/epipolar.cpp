#include "lightnav/vslam/epipolar.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/video/tracking.hpp>

#include <cmath>
#include <limits>

namespace lightnav::vslam {

double epipolarDistance(const Eigen::Matrix3d& F, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
  const Eigen::Vector3d L = F * Eigen::Vector3d(p1.x(), p1.y(), 1.0);
  const double n = std::hypot(L.x(), L.y());
  if (!(n > 0)) return std::numeric_limits<double>::infinity();
  return std::abs(p2.x() * L.x() + p2.y() * L.y() + L.z()) / n;
}

EpipolarGeometry fundamentalFromPairs(const std::vector<Eigen::Vector2d>& p1, const std::vector<Eigen::Vector2d>& p2,
                                      const FlowOptions& o, std::vector<char>* inlierMask) {
  EpipolarGeometry g;
  g.tracked = int(p1.size());
  if (inlierMask) inlierMask->assign(p1.size(), 0);
  if (int(p1.size()) < std::max(8, o.min_pairs) || p1.size() != p2.size()) return g;
  std::vector<cv::Point2f> a, b;
  a.reserve(p1.size()), b.reserve(p1.size());
  for (std::size_t k = 0; k < p1.size(); ++k) a.emplace_back(float(p1[k].x()), float(p1[k].y())), b.emplace_back(float(p2[k].x()), float(p2[k].y()));
  std::vector<uchar> mask;
  cv::Mat F;
  try {
    F = cv::findFundamentalMat(a, b, cv::FM_RANSAC, o.ransac_threshold, o.ransac_confidence, o.ransac_iterations, mask);
  } catch (const cv::Exception&) {
    return g;
  }
  if (F.rows != 3 || F.cols != 3) return g;  // degenerate or several solutions
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g.F(r, c) = F.at<double>(r, c);
  for (std::size_t k = 0; k < mask.size(); ++k) {
    g.inliers += mask[k] != 0;
    if (inlierMask) (*inlierMask)[k] = mask[k] != 0;
  }
  g.valid = g.inliers >= o.min_pairs;
  return g;
}

struct FlowEpipolarEstimator::Impl {
  RgbdCamera cam;
  FlowOptions opt;
  std::vector<cv::Mat> prevPyr, curPyr;
  cv::Mat prevImg, curImg;  // owned copies (the pyramids may refer to them)
};

FlowEpipolarEstimator::FlowEpipolarEstimator(const RgbdCamera& camera, const FlowOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->cam = camera;
  impl_->opt = options;
}
FlowEpipolarEstimator::~FlowEpipolarEstimator() = default;
FlowEpipolarEstimator::FlowEpipolarEstimator(FlowEpipolarEstimator&&) noexcept = default;
FlowEpipolarEstimator& FlowEpipolarEstimator::operator=(FlowEpipolarEstimator&&) noexcept = default;

void FlowEpipolarEstimator::pushFrame(const RgbdInput& frame) {
  Impl& im = *impl_;
  std::swap(im.prevPyr, im.curPyr);
  std::swap(im.prevImg, im.curImg);
  const cv::Mat view(frame.height, frame.width, CV_8U, const_cast<std::uint8_t*>(frame.gray.data()));
  view.copyTo(im.curImg);
  // Built over the previous-but-one frame's pyramid: same sizes, so its levels are reused, not reallocated.
  cv::buildOpticalFlowPyramid(im.curImg, im.curPyr, cv::Size(im.opt.window, im.opt.window), im.opt.levels, true);
}

void FlowEpipolarEstimator::reset() {
  impl_->prevPyr.clear();
  impl_->prevImg.release();
}

EpipolarGeometry FlowEpipolarEstimator::estimate(const std::vector<Eigen::Vector2d>& previous,
                                                 const std::vector<Eigen::Vector2d>& guess, const PixelMap& prevMap,
                                                 const PixelMap& curMap) {
  Impl& im = *impl_;
  EpipolarGeometry g;
  if (im.prevPyr.empty() || im.curPyr.empty() || previous.size() != guess.size() || int(previous.size()) < im.opt.min_pairs)
    return g;
  std::vector<cv::Point2f> p0, p1;
  p0.reserve(previous.size()), p1.reserve(previous.size());
  for (std::size_t k = 0; k < previous.size(); ++k) {
    p0.emplace_back(float(previous[k].x()), float(previous[k].y()));
    p1.emplace_back(float(guess[k].x()), float(guess[k].y()));
  }
  std::vector<uchar> status;
  std::vector<float> err;
  cv::calcOpticalFlowPyrLK(im.prevPyr, im.curPyr, p0, p1, status, err, cv::Size(im.opt.window, im.opt.window), im.opt.levels,
                           cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, im.opt.iterations, 0.03),
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  std::vector<Eigen::Vector2d> a, b;
  const double W = im.cam.width, H = im.cam.height;
  for (std::size_t k = 0; k < p0.size(); ++k) {
    if (!status[k] || err[k] > im.opt.max_error) continue;
    if (!(p1[k].x >= 0 && p1[k].x < W && p1[k].y >= 0 && p1[k].y < H)) continue;
    const Eigen::Vector2d q0(p0[k].x, p0[k].y), q1(p1[k].x, p1[k].y);
    a.push_back(prevMap ? prevMap(q0) : im.cam.undistort(q0));
    b.push_back(curMap ? curMap(q1) : im.cam.undistort(q1));
  }
  return fundamentalFromPairs(a, b, im.opt);
}

}  // namespace lightnav::vslam
