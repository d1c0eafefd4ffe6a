#pragma once
// Matching by projection (paper III.B, eq. 2-3): features of a previous frame (or map points of the
// local map) are projected into the current image with the predicted pose; each looks for its match
// among the current features of the same and the neighbouring grid cells of its predicted position
// (optionally also within a radius), by the smallest Hamming distance of the ORB descriptors (the
// binary equivalent of the paper's Euclidean descriptor distance, eq. 2), then
//   - the distance must be at most `max_distance` and pass the ratio test best < ratio * second best;
//   - mutual (bidirectional) check: the current feature's own best among all sources predicted in
//     its neighbourhood must be the same source (so no two sources share a feature, and a feature
//     never takes a source that has a better feature);
//   - direction check (eq. 3): where the source has a previous image position, the angle between the
//     match's flow vector (current - previous) and the predicted flow (predicted - previous) must be
//     at most `max_direction_angle_deg`; flows shorter than `min_flow_px` are not judged.
#include <Eigen/Core>
#include <vector>

#include "lightnav/vslam/features.h"

namespace lightnav::vslam {

struct MatchSource {
  Eigen::Vector2d predicted;   // predicted undistorted position in the current image (px)
  int level = -1;              // predicted pyramid level; -1: any level
  Descriptor descriptor{};
  bool has_previous = false;   // previous undistorted position known (for the direction check)
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
};

struct MatchOptions {
  int ring = 1;                 // cells around the predicted cell that are searched (1: 3x3 cells)
  double radius = 0;            // > 0: candidates must also lie within radius * 1.2^level px
  double radius_scale = 1.2;    // per-level growth of the radius (the pyramid's scale factor)
  int level_window = 1;         // |level(candidate) - level(source)| <= level_window
  int max_distance = 100;       // Hamming
  double ratio = 0.9;           // best < ratio * second best (1: off)
  bool mutual = true;
  bool direction_check = true;
  double max_direction_angle_deg = 45;
  double min_flow_px = 3;
};

struct Match {
  int source = -1;
  int feature = -1;
  int distance = 0;
};

struct MatchStats {
  int sources = 0;
  int no_candidate = 0;         // nothing within the cells / radius / levels
  int rejected_distance = 0;
  int rejected_ratio = 0;
  int rejected_mutual = 0;
  int rejected_direction = 0;
  int matched = 0;
};

// Matches sources to current features. `taken` (optional, one flag per current feature) excludes
// features that are already matched. The result has at most one match per source and per feature,
// in source order.
std::vector<Match> matchByProjection(const std::vector<MatchSource>& sources, const FeatureSet& current,
                                     const MatchOptions& options, const std::vector<char>* taken = nullptr,
                                     MatchStats* stats = nullptr);

}  // namespace lightnav::vslam
