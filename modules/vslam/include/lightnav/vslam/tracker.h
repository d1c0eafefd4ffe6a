#pragma once
// The RGB-D tracker (ORB-SLAM style, with the paper's grid matching and LK epipolar culling).
// Per frame (docs/tracker.md):
//   1. ORB features over the cell grid (features.h), each with its grid ID and depth;
//   2. constant-velocity prediction of the pose; the previous frame's tracked map points projected
//      with it and matched in the same and neighbouring cells (matching.h: Hamming distance, ratio
//      test, mutual check, flow-direction check);
//   3. LK flow + RANSAC F; matches farther than the threshold from their epipolar line dropped
//      (epipolar.h, eq. 4);
//   4. motion-only BA (pose_optimizer.h, eq. 6-7);
//   5. the local map: points of the keyframes covisible with the current one, projected and matched,
//      then motion-only BA again over all matches; its Hessian gives the pose covariance;
//   6. keyframe decision (tracked-point ratio, frames since the last keyframe, close points); a new
//      keyframe creates map points from depth, then local BA over it and its covisible keyframes and
//      their points, with the other observers fixed (eq. 8-9); points too young to be in the BA move
//      with their reference keyframe (eq. 5, unit scale);
//   7. with [vslam] loop_closing: the new keyframe is looked up among the old ones, and a consistent
//      loop corrects the map (SE(3) pose graph, points, fusion, full BA; docs/tracker.md).
// A frame is lost when it has too few features (no texture), too few depth readings (no depth) or
// too few inliers; then the next frames are matched against the last tracked frame with a wider
// search, and after `lost_reset_frames` lost frames a new map starts at the last pose.
// With an atlas (atlas.h): the tracker starts relocalising in it (no start pose), and after
// `lost_reset_frames` lost frames it relocalises in it again instead of starting a new map; once
// relocalised it tracks against the atlas's points and adds keyframes and points to that map.
// Deterministic per (seed, input), whatever the state of OpenCV's global cv::theRNG(), which the
// tracker neither reads nor reseeds: its random draws come from generators of its own seeded by
// (seed, frame number) or (seed, keyframe) (common/random.h), and cv::findFundamentalMat's RANSAC
// uses a generator OpenCV seeds with a fixed value on each call (the LK pairs' order carries the seed).
// Not thread-safe; one Tracker per sequence.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>

#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/camera.h"
#include "lightnav/vslam/prepared_frame.h"
#include "lightnav/vslam/rgbd_input.h"
#include "lightnav/vslam/se3.h"
#include "lightnav/vslam/tracker_options.h"

namespace lightnav::vslam {

enum class TrackingState { Ok, Lost };
const char* toString(TrackingState s);  // "ok" | "lost"

// What happened to one frame.
struct FrameResult {
  double timestamp = 0;
  std::uint64_t index = 0;                // frame number from 0
  TrackingState state = TrackingState::Lost;
  // For lost frames: "no texture", "no depth", "too few inliers", or (with an atlas, until the frame
  // is found in it) "relocalizing".
  std::string reason;
  // The camera pose in the world (the first frame's camera, unless an initial pose was given):
  // X_w = T_wc X_c. For lost frames: the motion model's prediction (not a measurement).
  Eigen::Isometry3d T_wc = Eigen::Isometry3d::Identity();
  // Covariance of the right perturbation zeta of T_wc (true = T_wc exp(zeta)), zeta = (rho, phi):
  // the inverse of the motion-only BA Hessian (1 px noise at pyramid level 0). Zero when lost.
  Matrix6d covariance = Matrix6d::Zero();
  bool keyframe = false;                  // a keyframe was created from this frame
  // The keyframe this pose is anchored to (-1 when lost) and the pose relative to it,
  // T_wc = T_wc(keyframe) T_kc: a later loop correction moves the keyframe (keyframePose(), the
  // atlas's keyframePoses() in the same order) and with it, through T_kc, where this frame was.
  int reference_keyframe = -1;
  Eigen::Isometry3d T_kc = Eigen::Isometry3d::Identity();
  bool initialized_map = false;           // this frame started a (new) map
  bool relocalized = false;               // this frame was relocalised in the atlas (state ok)
  int reloc_candidates = 0;               // keyframes tried by the relocalisation this frame
  // Loop closing (this frame's keyframe; docs/tracker.md "Loop closing"): a verified loop candidate
  // (the old keyframe matched and the size of the correction it implies), and whether the map was
  // corrected (then T_wc is the corrected pose).
  bool loop_detected = false, loop_closed = false;
  int loop_keyframe = -1;
  double loop_correction_m = 0, loop_correction_deg = 0;
  int features = 0, features_with_depth = 0;
  int frame_matches = 0;                  // frame-to-frame matches after the checks
  int rejected_direction = 0;             // frame-to-frame matches dropped by the direction check
  int culled_epipolar = 0;                // dropped by the epipolar distance
  int flow_pairs = 0, flow_inliers = 0;   // LK pairs and RANSAC inliers of F (0: no F this frame)
  int map_matches = 0;                    // all matches entering the final optimisation
  int inliers = 0;                        // inliers of the final optimisation
  double chi2_per_inlier = 0;             // their mean chi^2 (level-weighted squared pixel error)
  double ms = 0;                          // wall time spent in track(), the extraction included (ms)
};

struct TrackerStats {
  std::size_t keyframes = 0, map_points = 0, maps_started = 0;  // keyframes: made, culled ones included
  std::size_t keyframes_culled = 0;       // keyframes dropped as redundant (keyframe_culling)
  std::size_t bad_points_dropped = 0;     // culled or fused points taken out of the map's storage
  double local_ba_ms_total = 0;
  std::size_t local_ba_runs = 0;
  std::size_t local_ba_dropped = 0;       // local BAs whose result was dropped (diverged: moved the new keyframe too far)
  std::size_t relocalizations = 0;        // frames relocalised in the atlas
  std::size_t reloc_attempts = 0;         // frames on which relocalisation was tried
  std::size_t loops_detected = 0;         // keyframes with a verified loop candidate
  std::size_t loop_closures = 0;          // map corrections
  double loop_ms_total = 0;               // time in the loop step (detection, correction, full BA)
};

class Tracker {
 public:
  // Throws lightnav::Error if the options are inconsistent with the camera (e.g. grid too coarse).
  Tracker(const RgbdCamera& camera, const TrackerOptions& options, std::uint64_t seed = 1,
          const Eigen::Isometry3d& initialPose = Eigen::Isometry3d::Identity());
  // Relocalising in `atlas` (copied): the first frames are matched against it until one gives a pose
  // (FrameResult::relocalized). Throws lightnav::Error if the atlas is empty or was built with
  // another camera (size, intrinsics) or pyramid (levels, scale) than `camera` and `options`.
  Tracker(const RgbdCamera& camera, const TrackerOptions& options, const Atlas& atlas, std::uint64_t seed = 1);
  ~Tracker();
  Tracker(Tracker&&) noexcept;
  Tracker& operator=(Tracker&&) noexcept;

  // Tracks one frame. Never throws for blank, textureless or depth-less frames (they are lost);
  // throws lightnav::Error if the frame's size differs from the camera's.
  FrameResult track(const RgbdInput& frame);
  // The same for a frame whose features were extracted beforehand (prepared_frame.h), possibly on
  // another thread: the same result as track(frame.input), FrameResult::ms counting
  // frame.extract_ms. Throws lightnav::Error if the size or the features' grid layout differs
  // from the camera's and options().extractor's.
  FrameResult track(const PreparedFrame& frame);

  TrackerStats stats() const;
  // The current map as an atlas (keyframes, good points, covisibility; camera and pyramid).
  Atlas atlas() const;
  // The same, with the map moved out instead of copied (a long drive's map is hundreds of MB): the
  // tracker is done after it. track() then throws lightnav::Error, keyframePose() knows no keyframe,
  // and stats() counts no map points.
  Atlas releaseAtlas();
  bool relocalizing() const;              // the next frame will be relocalised in the atlas
  // The current T_wc of keyframe `id` (FrameResult::reference_keyframe); throws lightnav::Error for
  // an id the map does not have.
  Eigen::Isometry3d keyframePose(int id) const;
  const RgbdCamera& camera() const;
  const TrackerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::vslam
