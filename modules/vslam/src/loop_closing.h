#pragma once
// Loop closing (internal; docs/tracker.md "Loop closing"), after ORB-SLAM's LoopClosing for RGB-D
// (scale known: SE(3)). For each new keyframe K:
//   1. detection: the keyframe database (the relocaliser's vocabulary and inverted index) ranks the
//      earlier keyframes; those at least `min_gap` keyframes older and not covisible with K are
//      checked by the relocaliser's matching + 3D-3D RANSAC + BA (Relocalizer::verify) against the
//      candidate's group of old keyframes; `min_inliers` inliers make a detection. Its correction
//      G = T_loop^-1 T_K maps the drifted world onto the old map's frame.
//   2. consistency: a loop is closed only when two detections at most `consistency_window`
//      keyframes apart have corrections that agree (distance and angle bounds): a false match of
//      one keyframe rarely repeats with the same correction.
//   3. correction: an SE(3) pose graph over all keyframes (pose_graph.h: each keyframe to the one
//      before it, covisibility edges with at least `edge_min_shared` shared points, all at their
//      current relative poses, and the loop edges), the first keyframe fixed; every point moved with
//      its reference keyframe (eq. 5, unit scale); the loop keyframes' matched old points fused with
//      their duplicates; covisibility recounted; a full BA (full_ba.h) if `full_ba`.
// A correction smaller than the check's own noise (1 cm, 0.3 degrees) only fuses the points.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/tracker_options.h"
#include "map.h"
#include "relocalizer.h"

namespace lightnav::vslam::detail {

// What the loop step did for one keyframe.
struct LoopReport {
  bool detected = false;          // a verified loop candidate
  bool closed = false;            // the map was corrected
  int keyframe = -1, match = -1;  // K and the old keyframe it matched
  int inliers = 0;
  double correction_m = 0, correction_deg = 0;  // size of K's correction G
  int fused = 0;                  // duplicated points merged into the old ones
  double graph_cost_before = 0, graph_cost_after = 0;
};

class LoopCloser {
 public:
  LoopCloser(const RgbdCamera& camera, const TrackerOptions& options, const std::vector<double>& levelInvSigma2);
  // The loop step for the new keyframe `kf`; `database` indexes the map's keyframes up to kf.
  LoopReport process(Map& map, int kf, const Relocalizer& database, std::uint64_t seed);
  // The map's points were renumbered (Map::dropBadPoints): the pending detection's follow.
  void remapPoints(const std::vector<int>& newId);
  void reset() { previous_.reset(); }  // a new map: earlier detections are void
  // The revisit pass after a drive (Atlas::closeRevisits): every keyframe K is checked against the
  // `candidates` nearest keyframes (camera within 2 m, optical axes within 40 degrees: the map is off
  // by centimetres, and retrieval misses views the vocabulary ranks low) that are older by min_gap
  // and share no point with K, by Relocalizer::verify; the detections confirmed by a neighbour
  // (another one at most consistency_window keyframes away whose correction agrees) all go into one
  // pose-graph correction, then each is fused.
  // `check` supplies Relocalizer::verify (its vocabulary is not used).
  RevisitReport closeRevisits(Map& map, const Relocalizer& check, std::uint64_t seed) const;

 private:
  struct Detection {
    int keyframe = -1;
    RelocResult loop;                                             // K's pose in the old frame, matches
    Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();  // G = T_loop^-1 T_K
  };
  std::optional<Detection> detect(const Map& map, int kf, const Relocalizer& database, std::uint64_t seed) const;
  static Detection detection(const KeyFrame& K, RelocResult loop);  // K's verified match
  // The revisit pass's candidates for K, nearest first (see closeRevisits).
  std::vector<int> revisitCandidates(const Map& map, const KeyFrame& K) const;
  bool agree(const Detection& a, const Detection& b) const;
  // A correction no larger than the drift the camera's path since the old keyframe can explain
  // (loop_max_correction + loop_max_drift_rate * path, and the same for the angle): a match that
  // would move the map by more is an aliased place (repeated tables, a similar wall), not a loop.
  bool plausible(const Map& map, const Detection& d) const;
  // Pose graph and point correction; returns the graph's cost before and after.
  std::pair<double, double> correct(Map& map, const std::vector<Detection>& loops) const;
  // Merges the detection keyframe's points into the old points it matched; returns how many.
  int fuse(Map& map, const Detection& d) const;
  // fuse() for each, then every keyframe's covisibility recounted; returns the points merged.
  int fuseAll(Map& map, const std::vector<Detection>& loops) const;

  RgbdCamera cam_;
  TrackerOptions opt_;
  std::vector<double> invSigma2_;
  std::optional<Detection> previous_;
};

}  // namespace lightnav::vslam::detail
