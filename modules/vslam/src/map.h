#pragma once
// The tracker's map (internal): keyframes with their features and the map points created from their
// depth readings, with observations and covisibility. Indices are ids; nothing is ever erased (bad
// entries are flagged), so ids stay valid.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "lightnav/vslam/features.h"

namespace lightnav::vslam::detail {

struct KeyFrame;

struct MapPoint {
  Eigen::Vector3d X = Eigen::Vector3d::Zero();  // world position
  Descriptor descriptor{};                      // the most distinctive of its observations
  std::vector<std::pair<int, int>> observations; // (keyframe id, keypoint index)
  int ref_kf = -1;                              // the keyframe that created it
  int first_kf = -1;                            // id of the keyframe when it was created
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // mean viewing direction (unit)
  double min_distance = 0, max_distance = 0;    // scale-invariance range (m)
  int visible = 1, found = 1;                   // in the frustum / matched, over tracked frames
  bool bad = false;
  // Per-frame scratch of the tracker (frame numbers).
  long matched_in_frame = -1;
  long local_map_frame = -1;

  int observationWeight(const std::vector<KeyFrame>& kfs) const;
  // The pyramid level it should be detected at from `distance` (m) away (ORB-SLAM's
  // PredictScale), in [0, levels - 1].
  int predictedLevel(double distance, const ExtractorOptions& extractor) const {
    return std::clamp(int(std::ceil(std::log(max_distance / distance) / std::log(extractor.scale))), 0, extractor.levels - 1);
  }
};

struct KeyFrame {
  int id = -1;
  long frame = -1;                 // frame number it came from
  double timestamp = 0;
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
  FeatureSet features;
  std::vector<int> points;         // map point id per keypoint, -1 if none
  std::map<int, int> covisibility; // keyframe id -> number of shared points
  bool bad = false;                // culled as redundant (Map::cullKeyFrame): no features, no points
  // A culled keyframe's pose follows the keyframe that stood in for it: T_cw = T_cp T_cw(parent),
  // so frames anchored to it move with later corrections (Map::keyframePose). -1: its own T_cw.
  int parent = -1;
  Eigen::Isometry3d T_cp = Eigen::Isometry3d::Identity();

  Eigen::Vector3d center() const { return T_cw.inverse().translation(); }
  int trackedPoints(const std::vector<MapPoint>& mps, int minObservations) const;
};

// Point ids renumbered by Map::dropBadPoints' table: each id >= 0 takes its new id (-1: dropped).
void renumberPoints(std::vector<int>& ids, const std::vector<int>& newId);

struct Map {
  std::vector<KeyFrame> keyframes;
  std::vector<MapPoint> points;

  void clear() { keyframes.clear(); points.clear(); }
  // Adds (kf, idx) to the point's observations and updates the keyframe's slot.
  void addObservation(int point, int kf, int idx);
  void eraseObservation(int point, int kf);
  // Mean viewing direction and scale-invariance distances from the point's observations.
  void updateNormalAndDepth(int point, double scaleFactor, int levels);
  // The observation descriptor with the least median distance to the others.
  void updateDescriptor(int point);
  // Recounts the covisibility of `kf` with every keyframe sharing a point (both directions).
  void updateCovisibility(int kf);
  // Keyframes sharing points with `kf`, most shared first.
  std::vector<int> bestCovisible(int kf, std::size_t n) const;
  // Marks `kf` bad: its observations and covisibility links are removed (points left without an
  // observation turn bad), its features released, and its pose tied to `parent` (a good keyframe).
  void cullKeyFrame(int kf, int parent);
  // T_cw of keyframe `kf`; a culled one's through its chain of parents.
  Eigen::Isometry3d keyframePose(int kf) const;
  // Drops the bad points, the good ones keeping their order, and renumbers the keyframes' slots.
  // Returns the new id per old id (-1: dropped): point ids held outside the map must follow it.
  std::vector<int> dropBadPoints();
  std::size_t badPoints() const;
};

}  // namespace lightnav::vslam::detail
