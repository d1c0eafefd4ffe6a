#pragma once
// ORB features spread over a cell grid (paper III.B "grid ID"; ORB-SLAM's distribution idea).
//
// cv::ORB detects and describes about `oversample` x `features` candidates on an image pyramid of
// `levels` levels `scale` apart; the candidates are then bucketed into square cells of `cell_size`
// pixels (in undistorted coordinates) and taken round-robin, the strongest (Harris response) of
// every cell first, then the second strongest of every cell, ..., until `features` are kept. Each
// kept feature carries its grid ID (cell index), the depth read at its pixel and, with a depth,
// its virtual right coordinate u_R = u - bf / z.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/rgbd_input.h"

namespace lightnav::vslam {

using Descriptor = std::array<std::uint8_t, 32>;  // 256-bit ORB descriptor

// Hamming distance of two ORB descriptors (0..256).
int hammingDistance(const Descriptor& a, const Descriptor& b);

struct Keypoint {
  float x = 0, y = 0;       // pixel position as detected (distorted image), level-0 pixels
  float ox = 0, oy = 0;     // undistorted position
  float ux = 0, uy = 0;     // undistorted and rolling-shutter corrected position (what the geometry uses)
  int level = 0;            // pyramid level (octave)
  float angle = 0;          // ORB orientation (deg, intensity centroid direction)
  float response = 0;       // Harris response
  float depth = 0;          // z-depth (m) at the pixel, 0 = none
  float u_right = -1;       // ux - bf / depth, or -1 without depth
};

// The cell grid over the undistorted image bounds. Cell (c, r) has grid ID r * cols + c.
struct FeatureGrid {
  double cell_size = 32;
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // undistorted image bounds
  int cols = 0, rows = 0;
  std::vector<std::vector<int>> cells;  // feature indices per grid ID

  // The grid ID of a position, or -1 if it lies outside the bounds.
  int cellOf(double x, double y) const;
  // Column and row of a position (clamped to the grid).
  void cellCoords(double x, double y, int& c, int& r) const;
};

struct FeatureSet {
  std::vector<Keypoint> keypoints;
  std::vector<Descriptor> descriptors;
  std::vector<int> grid_id;     // per keypoint
  FeatureGrid grid;
  int withDepth() const;        // keypoints with a depth reading
  std::size_t size() const { return keypoints.size(); }
};

struct ExtractorOptions {
  int features = 1000;        // kept per frame
  int levels = 8;             // pyramid levels
  double scale = 1.2;         // scale factor between levels
  int fast_threshold = 12;    // FAST threshold of the detector (grey levels)
  double oversample = 1.5;    // candidates detected per kept feature
  double cell_size = 32;      // grid cell (px)
  double min_depth = 0.1;     // depths outside [min_depth, max_depth] (m) count as none
  double max_depth = 10.0;
  // A depth whose 3x3 neighbourhood spans more than this fraction of it (an occlusion edge, where
  // the reading may belong to either surface) counts as none; 0: no check.
  double depth_edge = 0.0;
};

// The depth (m) at pixel (c, r) of a depth image, or 0: no reading, outside [min_depth, max_depth],
// outside the image, or (options.depth_edge > 0) on an occlusion edge.
double depthAt(const RgbdInput& frame, double depthFactor, int c, int r, const ExtractorOptions& options);

// Reuses the cv::ORB detector between frames (OpenCV stays in the .cpp).
class FeatureExtractor {
 public:
  FeatureExtractor(const RgbdCamera& camera, const ExtractorOptions& options);
  ~FeatureExtractor();
  FeatureExtractor(FeatureExtractor&&) noexcept;
  FeatureExtractor& operator=(FeatureExtractor&&) noexcept;

  // Features of one frame. A frame without texture gives an empty set; without depth, features
  // with depth 0. Throws lightnav::Error if the grey image does not match the camera's size.
  FeatureSet extract(const RgbdInput& frame) const;

  const FeatureGrid& emptyGrid() const;  // the grid layout every extracted set uses
  const RgbdCamera& camera() const;
  const ExtractorOptions& options() const;
  // Scale factor and inverse variance (1 / scale^(2 level)) of a pyramid level.
  double levelScale(int level) const;
  double levelInvSigma2(int level) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Rebuilds the grid lists of a feature set whose keypoints were filled by hand (tests, synthetic
// data): assigns every keypoint its grid ID on `layout`'s cells. Positions outside the grid's bounds
// are clamped into its border cells.
void assignGrid(FeatureSet& set, const FeatureGrid& layout);

// Re-reads every keypoint's depth where its scene point lies in a depth image taken
// frame.depth_time_offset seconds after the colour image by a camera turning at `omega` (rad/s,
// camera frame): the bearing of the keypoint's undistorted position (ox, oy) is rotated into the
// depth image's camera, the depth read there (nearest pixel) and the point rotated back, whose z is
// the keypoint's depth (read by depthAt). Keeps u_right in step.
void compensateDepthTiming(FeatureSet& set, const RgbdInput& frame, const RgbdCamera& camera, const Eigen::Vector3d& omega,
                           const ExtractorOptions& options);

// Sets every keypoint's geometric position (ux, uy, u_right) from its undistorted one (ox, oy) with
// the camera's rolling-shutter correction for a camera turning at `omega` (rad/s, camera frame),
// and rebuilds the grid lists.
void correctRollingShutter(FeatureSet& set, const RgbdCamera& camera, const Eigen::Vector3d& omega);

}  // namespace lightnav::vslam
