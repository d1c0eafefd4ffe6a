#pragma once
// Parameters of the RGB-D tracker, section [vslam] (docs/scenario-format.md, docs/tracker.md).
// Defaults follow ORB-SLAM's RGB-D settings for the TUM sequences where the paper gives no number.
#include "lightnav/common/config.h"
#include "lightnav/vslam/epipolar.h"
#include "lightnav/vslam/features.h"
#include "lightnav/vslam/matching.h"
#include "lightnav/vslam/pose_optimizer.h"

namespace lightnav::vslam {

// Relocalisation in an atlas (docs/tracker.md "Atlas and relocalisation").
struct RelocalizationOptions {
  int vocabulary = 512;          // words of the retrieval vocabulary (k-majority over the atlas descriptors)
  int candidates = 10;           // keyframes tried per frame, best retrieval score first
  int covisible = 4;             // each candidate's best covisible keyframes whose points are matched too
  int max_distance = 64;         // Hamming bound of a query-to-map-point match
  double ratio = 0.8;            // best < ratio * second best
  int ransac_iterations = 200;   // 3D-3D RANSAC hypotheses (fewer when the inlier ratio allows)
  int min_inliers = 30;          // inliers of the final motion-only BA needed to accept the pose
  // (m) the inliers' map points must be spread this far off their best plane (RMS): a repeated
  // texture on one plane (a tiled floor) matches at many poses shifted by its period, so a pose
  // held up by one plane alone is refused (the next view, e.g. turned, decides). 0: no check.
  double min_spread = 0.02;
  // The free-space check: a pose at which the query's depth image sees through (reads well beyond)
  // more than this share of the map points in view is refused and the next candidate tried: a pose
  // aliased onto a repeated part of the room. 1: no check.
  double max_see_through = 0.05;
};

// Loop closing on keyframe insertion (docs/tracker.md "Loop closing").
struct LoopClosingOptions {
  bool enabled = false;          // loop_closing
  int min_gap = 30;              // (keyframes) a loop candidate is at least this many keyframes older
  int candidates = 3;            // retrieval's best non-covisible keyframes verified per keyframe
  int min_inliers = 60;          // inliers of the 3D-3D RANSAC + BA check needed for a loop
  // Two keyframes at most `consistency_window` keyframes apart must find loops whose corrections
  // agree within these bounds before the loop is closed.
  int consistency_window = 2;
  double consistency_distance = 0.05;   // (m)
  double consistency_angle_deg = 2.0;   // (deg)
  // A loop whose correction exceeds what drift along the camera's path since the old keyframe can
  // explain is refused (an aliased place): at most max_correction + max_drift_rate * path (m), and
  // max_correction_deg + max_drift_rate_deg * path (deg), path in metres.
  double max_correction = 0.15;         // (m)
  double max_drift_rate = 0.02;         // (m per m of path)
  double max_correction_deg = 3.0;      // (deg)
  double max_drift_rate_deg = 0.1;      // (deg per m of path)
  int edge_min_shared = 100;     // shared points for a covisibility edge of the pose graph
  // Information weight of a loop edge (the others: 1). The RANSAC + BA pose is good to about a
  // centimetre while the chain has drifted by decimetres: the loop edges are near-hard constraints.
  double loop_edge_weight = 1000;
  int pose_graph_iterations = 20;
  bool full_ba = true;           // a full BA right after each correction
  // `lightnav map`: the revisit pass over the whole map after the drive (Atlas::closeRevisits). Off:
  // on the paper room's default route it finds 2 revisits and changes the map by noise (docs/tracker.md).
  bool revisit_pass = false;
};

struct TrackerOptions {
  ExtractorOptions extractor;       // features, levels, scale, fast_threshold, oversample, cell_size, min/max_depth

  // Frame-to-frame matching (previous frame's tracked features into the current frame).
  MatchOptions frame_match;         // ring, ratio, max_distance, mutual, direction check
  int frame_match_min = 20;         // fewer matches: search again with one more ring of cells
  // More than this fraction of the candidate matches failing the direction check means the motion
  // model was wrong: search again, wider and without the check.
  double direction_max_rejected = 0.2;
  bool temporary_points = true;
  // Rolling shutter: the angular rate at a frame extrapolated from the last two steps (else the
  // last step's mean rate).
  bool rate_extrapolation = false;
  // Depth read where the keypoint's scene point is in the depth image, which may be taken a few
  // milliseconds apart from the colour image (TUM: up to 11 ms), using the motion model's rate.
  bool depth_timing = true;     // match the last frame's untracked close depth features too (ORB-SLAM VO points)
  // Local-map matching (points of the covisible keyframes not matched frame to frame).
  MatchOptions map_match;
  int local_keyframes = 20;         // keyframes in the local map (covisible ones first)

  // Outlier culling by LK flow + RANSAC F + epipolar distance (paper III.C).
  bool epipolar_culling = true;
  double epipolar_threshold = 1.0;  // D limit (px at level 0, times 1.2^level for coarser features)
  FlowOptions flow;

  PoseOptimizerOptions pose;        // motion-only BA
  int min_inliers = 20;             // fewer inliers after the local-map optimisation: lost
  int min_features = 50;            // fewer ORB features: lost (no texture)
  int min_depth_features = 30;      // fewer features with a depth reading: lost (no depth)
  // A pose farther from the prediction (the motion model, or the last pose after a lost frame) than
  // these rates times the time since the last tracked frame is a wrong solution (an aliased view
  // matched), not motion: the frame is lost. At 30 Hz: 15 cm and 10 degrees a frame, where a car or
  // a hand-held camera moves millimetres and a degree or two. 0: no check.
  double max_jump_rate = 4.5;       // (m/s)
  double max_jump_rate_deg = 300;   // (deg/s)

  // Keyframes (ORB-SLAM criteria).
  double close_depth = 3.0;         // (m) "close" points: created from depth and counted below
  double keyframe_ratio = 0.75;     // insert when tracked < ratio * reference keyframe's points ...
  int keyframe_max_frames = 30;     // ... or this many frames since the last keyframe ...
  int keyframe_min_frames = 0;      // ... and never sooner than this
  // The reference keyframe's points counted for the ratio: those with at least this observation
  // weight (ORB-SLAM: 3; an RGB-D observation weighs 2, a monocular one 1).
  int keyframe_min_observations = 3;
  int keyframe_close_tracked = 100; // ... or too few close points tracked while many are untracked
  int keyframe_close_untracked = 70;
  // ... or fewer points than this tracked at all while more features with depth go untracked: a
  // view of far surfaces has no close points, and a keyframe of few points yields no ratio to fall
  // under, so without it the tracker could run for seconds on a few dozen points (0: off).
  int keyframe_min_tracked = 100;
  // ... or the camera's optical axis has turned this far from the last keyframe's (the last one this
  // tracker made, or after a relocalisation the one it was found in): a turn on the
  // spot keeps enough points tracked (the last frame's temporary points among them) to pass the
  // ratio long after the view has left the keyframe's, and two keyframes that share only their
  // images' edges give the local BA a weak link, which it bends (deg; 0: off).
  double keyframe_max_angle_deg = 30;
  int new_points_min = 100;         // a keyframe creates at least this many (closest) new points

  // Local bundle adjustment on keyframe insertion (paper eq. 8-9).
  bool local_ba = true;
  int local_ba_keyframes = 10;      // optimised keyframes: the new one and its best covisible ones
  int local_ba_iterations = 5;      // Gauss-Newton steps before and after removing outliers
  bool map_point_culling = true;    // drop new points seen by too few keyframes (ORB-SLAM)
  // Keyframe culling on keyframe insertion (ORB-SLAM's): a keyframe covisible with the new one is
  // dropped when more than `keyframe_culling_redundancy` of its close points are each seen by at
  // least `keyframe_culling_observers` other keyframes at the same or a finer scale. A camera that
  // looks around in the same place keeps making keyframes. Off: at lightnav's keyframe density (one
  // per 30 degrees of turn) it culls under 1 % of an exploring drive's keyframes (docs/tracker.md).
  bool keyframe_culling = false;
  double keyframe_culling_redundancy = 0.9;
  int keyframe_culling_observers = 3;
  // Once the map's bad points (culled, fused) outnumber its good ones, they are dropped from its
  // storage and the point ids renumbered; the results are the same either way (a test checks),
  // only the memory differs. false: keep every point ever made.
  bool compact_points = true;

  // Lost this many frames in a row: start a new map at the last pose or, with an atlas, relocalise in it.
  int lost_reset_frames = 5;
  RelocalizationOptions reloc;
  LoopClosingOptions loop;

  TrackerOptions();  // the defaults (map_match: radius 4 px, ratio 0.8, no direction check)

  // Reads and validates [vslam] (unknown keys are errors).
  static TrackerOptions load(const Config& config);
  static TrackerOptions loadFrom(ConfigSection& section);
};

}  // namespace lightnav::vslam
