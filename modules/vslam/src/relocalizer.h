#pragma once
// Relocalisation in a map (internal; docs/tracker.md "Atlas and relocalisation"), ORB-SLAM style
// without DBoW2 (not in Debian):
//   1. retrieval: a flat vocabulary of `vocabulary` binary words built from the map points'
//      descriptors by k-majority (k-means for Hamming space: nearest word, then a bitwise majority
//      vote per word); every keyframe is a tf-idf weighted bag of its keypoints' words, and the
//      query frame's bag is scored against them through an inverted index (DBoW2's L1 score); the
//      `candidates` best keyframes are tried in turn;
//   2. matching: every query feature against the map points of the candidate and its best
//      covisible keyframes by brute-force Hamming distance (at most `max_distance`, ratio test);
//   3. pose: RANSAC over 3D-3D correspondences (the query's depth back-projected, Horn/Umeyama on
//      3 matches), inliers by the reprojection chi^2; the motion-only BA (pose_optimizer.h) on the
//      inliers; then the candidate group's points projected and matched (matching.h) and the BA
//      again; accepted with at least `min_inliers` inliers.
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "lightnav/common/random.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/features.h"
#include "lightnav/vslam/rgbd_input.h"
#include "lightnav/vslam/tracker_options.h"
#include "map.h"

namespace lightnav::vslam::detail {

struct RelocResult {
  bool ok = false;
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
  std::vector<int> points;   // map point per query keypoint (inliers), -1
  int keyframe = -1;         // the candidate that gave the pose
  int candidates_tried = 0;
  int inliers = 0;
};

// The free-space check of a relocalised pose: of the map points in view at the pose (in the image,
// in the depth range) where the depth image has a reading, how many it sees through, i.e. every
// reading around the point's projection lies beyond it. At the right pose the map's surfaces are
// where the depth image sees them; a pose aliased onto a repeated part of the room (a grid of
// alike tables) matches those features but looks through the map's walls and furniture elsewhere.
struct SeeThroughCount {
  int checked = 0;
  int seen_through = 0;
  double share() const { return checked > 0 ? double(seen_through) / double(checked) : 0.0; }
};

// The retrieval index: the vocabulary, the words' idf and the inverted file of the keyframes' bags.
// Built once per atlas (AtlasData caches it: building takes about a second for a room) and copied
// into each tracker, which extends it with its new keyframes.
struct RelocIndex {
  int vocabulary = 0;                                          // the option it was built for
  std::vector<Descriptor> words;
  std::vector<double> idf;
  std::vector<std::vector<std::pair<int, double>>> inverted;  // word -> (keyframe, weight)
};

class Relocalizer {
 public:
  Relocalizer(const RgbdCamera& camera, const TrackerOptions& options, const std::vector<double>& levelInvSigma2);
  // Builds the vocabulary from the map's points and indexes its keyframes.
  void build(const Map& map);
  // Takes an index built before for this map (and options.reloc.vocabulary).
  void use(const RelocIndex& index) { ix_ = index; }
  const RelocIndex& index() const { return ix_; }
  // Indexes a keyframe added after build() (same vocabulary).
  void addKeyFrame(const Map& map, int kf);
  // Takes keyframe `kf` out of the index (before it is culled: its features give its words).
  void removeKeyFrame(const Map& map, int kf);
  bool built() const { return !ix_.words.empty(); }
  // Keyframes ranked by retrieval score, best first (at most n).
  std::vector<int> candidates(const FeatureSet& query, std::size_t n) const;
  // Tries the `candidates` best keyframes in turn (verify()); the first that passes gives the pose.
  // A pose the free-space check refutes against `frame`, the query's depth image (seeThrough() share
  // above options.reloc.max_see_through), goes on to the next candidate.
  RelocResult relocalize(const Map& map, const FeatureSet& query, std::uint64_t seed, const RgbdInput& frame) const;
  SeeThroughCount seeThrough(const Map& map, const Eigen::Isometry3d& T_cw, const RgbdInput& frame) const;
  // Steps 2-3 for one candidate keyframe `kf`: its group (it and its best covisible keyframes with
  // ids up to `newestGroupKeyframe`), matching, RANSAC, BA; ok with at least `minInliers` inliers.
  // The RANSAC samples are drawn from `rng`. Also the loop closer's geometric check (loop_closing.h).
  RelocResult verify(const Map& map, const FeatureSet& query, int kf, int newestGroupKeyframe, int minInliers,
                     Random& rng) const;

 private:
  struct Bag {
    std::vector<std::pair<int, double>> words;  // (word, weight), sorted by word, L1-normalised
  };
  int wordOf(const Descriptor& d) const;
  Bag bagOf(const FeatureSet& f) const;

  RgbdCamera cam_;
  TrackerOptions opt_;
  std::vector<double> invSigma2_;
  RelocIndex ix_;
};

}  // namespace lightnav::vslam::detail
