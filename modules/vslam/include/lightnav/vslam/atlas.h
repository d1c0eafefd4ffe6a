#pragma once
// The atlas: a tracker's map kept after a sequence (docs/tracker.md, "Atlas and relocalisation") --
// its keyframes (pose, ORB features with level, depth and u_R, descriptors), map points (position,
// descriptor, observations, viewing direction, scale-invariance distances) and covisibility, with
// the camera and pyramid it was built with. A Tracker exports it (Tracker::atlas()), a full bundle
// adjustment refines it, it is saved to and loaded from a directory (one file, `atlas.bin`:
// versioned and CRC-32 checked; format in docs/tracker.md), and a Tracker constructed with it starts
// by relocalising in it (in the atlas's world frame: the mapping tracker's, i.e. its initialPose's).
// Not thread-safe: the first Tracker constructed from an Atlas stores the relocalisation index it
// builds in the atlas (shared by its copies), so construct trackers from one Atlas in one thread.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/features.h"
#include "lightnav/vslam/trajectory.h"

namespace lightnav::vslam {

class Tracker;
struct TrackerOptions;
namespace detail {
struct AtlasAccess;
}

struct GlobalBaOptions {
  int iterations = 10;              // Levenberg-Marquardt steps before and again after dropping outliers
  double chi2_mono = 5.991, chi2_stereo = 7.815;  // outlier bounds and Huber thresholds
};

// What Atlas::closeRevisits did.
struct RevisitReport {
  int keyframes_checked = 0;
  int detections = 0;   // keyframes with a verified match among the older, non-covisible ones
  int confirmed = 0;    // of those, agreeing with a neighbour's: the loop edges of the correction
  int fused = 0;        // duplicated points merged into the old ones
  bool corrected = false;  // the keyframes were moved (a correction above the check's noise)
  double graph_cost_before = 0, graph_cost_after = 0;
  double ms = 0;
};

struct GlobalBaReport {
  int keyframes = 0;                // optimised (all good keyframes but the origin)
  int fixed_keyframes = 0;          // 1: the origin keyframe
  int origin_keyframe = -1;         // its index in keyframePoses()
  int points = 0, observations = 0; // points seen by >= 2 keyframes, their observations
  int moved_with_reference = 0;     // points seen by one keyframe, moved with it
  int outliers_removed = 0;         // observations erased
  // Robust (Huber) reprojection cost: of all observations before, of the same after the first pass,
  // of the remaining inliers at the end.
  double cost_before = 0, cost_first_pass = 0, cost_after = 0;
  double ms = 0;
};

class Atlas {
 public:
  Atlas();  // empty (no keyframes)
  ~Atlas();
  Atlas(const Atlas&);
  Atlas& operator=(const Atlas&);
  Atlas(Atlas&&) noexcept;
  Atlas& operator=(Atlas&&) noexcept;

  static constexpr const char* kFileName = "atlas.bin";
  static constexpr std::uint32_t kFormatVersion = 2;

  std::size_t keyframeCount() const;  // keyframes kept (culled ones not counted)
  std::size_t pointCount() const;
  // Keyframe camera poses (timestamp of the frame, T_wc), in keyframe order (index = keyframe id,
  // FrameResult::reference_keyframe): every keyframe made, a culled one where it stands relative to
  // the keyframe that replaced it. For plots, checks and re-anchoring frames.
  std::vector<StampedPose> keyframePoses() const;
  std::vector<Eigen::Vector3d> pointPositions() const;   // world positions, in point order
  std::vector<Descriptor> pointDescriptors() const;      // in point order
  const RgbdCamera& camera() const;
  int pyramidLevels() const;
  double pyramidScale() const;

  // The robust reprojection cost of all observations (what the full BA minimises).
  double reprojectionCost(const GlobalBaOptions& options = {}) const;
  // The revisit pass, before the full BA of a mapping drive: every keyframe is checked against the
  // nearest older keyframes that look the same way and share no point with it, by the loop closer's
  // check (matching, 3D-3D RANSAC, BA: `options.loop`, `options.reloc`); the matches confirmed by a neighbouring
  // keyframe's agreeing one correct the keyframes in one pose graph, and their points are fused with
  // the old ones, so the full BA then ties the passes over a place together (docs/tracker.md).
  RevisitReport closeRevisits(const TrackerOptions& options, std::uint64_t seed = 1);
  // Full BA over all keyframes and points, the origin (first) keyframe fixed.
  GlobalBaReport globalBundleAdjustment(const GlobalBaOptions& options = {});

  // Writes DIR/atlas.bin (DIR is created; the file is replaced atomically). Throws lightnav::Error.
  void save(const std::string& dir) const;
  // Reads DIR/atlas.bin. A missing, truncated, corrupt (checksum) or inconsistent file or another
  // format version: lightnav::Error "DIR/atlas.bin: what is wrong" (one line).
  static Atlas load(const std::string& dir);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  friend class Tracker;
  friend struct detail::AtlasAccess;
};

}  // namespace lightnav::vslam
