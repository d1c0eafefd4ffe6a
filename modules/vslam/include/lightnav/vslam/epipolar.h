#pragma once
// Outlier culling by the epipolar constraint (paper III.C, eq. 4). Pyramidal Lucas-Kanade flow
// carries a spread subset of the previous frame's features into the current image (started at the
// positions the motion model predicts); a RANSAC fundamental matrix F is fitted to these flow pairs;
// then every feature match (p1 in the previous image, p2 in the current one) whose distance D from
// p2 to the epipolar line L1 = F p1,
//     D = |p2^T F p1| / sqrt(L1_1^2 + L1_2^2),
// exceeds the threshold is dropped before the pose optimisation. (The paper's denominator names "the
// first and second rows of F"; the point-to-line distance it describes divides by the norm of the
// line's first two coefficients, (F p1)_1 and (F p1)_2.) Coordinates are undistorted pixels.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/rgbd_input.h"

namespace lightnav::vslam {

// D of eq. 4 (px). Infinite if F p1 has no line part (degenerate F).
double epipolarDistance(const Eigen::Matrix3d& F, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2);

struct FlowOptions {
  int max_points = 150;        // LK-tracked points per frame (spread over the image)
  int window = 15;             // LK window (px, odd)
  int levels = 2;              // LK pyramid levels above the base image
  int iterations = 10;         // LK iterations per level
  double max_error = 30;       // LK pairs with a larger mean patch difference are dropped (grey levels)
  double ransac_threshold = 1.0;  // RANSAC inlier distance for F (px)
  double ransac_confidence = 0.99;
  int ransac_iterations = 300;
  int min_pairs = 20;          // fewer LK pairs (or RANSAC inliers): no F, nothing culled
};

struct EpipolarGeometry {
  bool valid = false;
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero();  // p_cur^T F p_prev = 0 (undistorted px)
  int tracked = 0;   // LK pairs used for RANSAC
  int inliers = 0;   // RANSAC inliers
};

// Keeps the LK pyramids of the last two frames (OpenCV stays in the .cpp).
class FlowEpipolarEstimator {
 public:
  FlowEpipolarEstimator(const RgbdCamera& camera, const FlowOptions& options);
  ~FlowEpipolarEstimator();
  FlowEpipolarEstimator(FlowEpipolarEstimator&&) noexcept;
  FlowEpipolarEstimator& operator=(FlowEpipolarEstimator&&) noexcept;

  // Makes `frame` the current image (the former current one becomes the previous image).
  void pushFrame(const RgbdInput& frame);
  // Drops the previous image (after a frame that could not be used).
  void reset();

  // Fits F between the previous and the current image: LK from `previous` (distorted pixel
  // positions in the previous image) started at `guess` (distorted positions predicted in the
  // current one), then RANSAC on the flow pairs mapped to geometric coordinates by `prevToGeometry`
  // and `curToGeometry` (default: the camera's undistortion). Invalid without two images.
  using PixelMap = std::function<Eigen::Vector2d(const Eigen::Vector2d&)>;
  EpipolarGeometry estimate(const std::vector<Eigen::Vector2d>& previous, const std::vector<Eigen::Vector2d>& guess,
                            const PixelMap& prevToGeometry = {}, const PixelMap& curToGeometry = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// RANSAC fundamental matrix of undistorted point pairs (cv::findFundamentalMat, FM_RANSAC);
// `inlierMask` (optional) receives one flag per pair. Invalid with fewer than `min_pairs` pairs.
// OpenCV's RANSAC samples from a cv::RNG it seeds with a fixed value on every call, not from
// cv::theRNG(): the result depends on the pairs and their order only.
EpipolarGeometry fundamentalFromPairs(const std::vector<Eigen::Vector2d>& p1, const std::vector<Eigen::Vector2d>& p2,
                                      const FlowOptions& options, std::vector<char>* inlierMask = nullptr);

}  // namespace lightnav::vslam
