#pragma once
// Tracker::Impl: the tracker's state and its per-frame stages, shared by
//   tracker.cpp            the public API and track(), which runs the stages in order, plus the
//                          frames that end early (lost, relocalised, a new map);
//   tracker_stages.cpp     predict, match (last frame, epipolar culling, local map), optimise;
//   tracker_keyframes.cpp  the keyframe decision and what a new keyframe sets off (new points,
//                          local BA, map-point culling, the loop step).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "lightnav/vslam/epipolar.h"
#include "lightnav/vslam/features.h"
#include "lightnav/vslam/matching.h"
#include "lightnav/vslam/pose_optimizer.h"
#include "lightnav/vslam/tracker.h"
#include "loop_closing.h"
#include "map.h"
#include "relocalizer.h"

namespace lightnav::vslam {
namespace detail {

struct Frame {
  long id = -1;
  double t = 0;
  FeatureSet features;
  std::vector<int> points;    // map point per keypoint, -1
  std::vector<char> outlier;  // per keypoint: its match was rejected by the last optimisation
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
};

inline std::uint64_t mix(std::uint64_t x) {  // splitmix64
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The predict stage's output: the pose to search from and the angular rate the keypoints were
// corrected with (zero without a motion model).
struct Prediction {
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
};

// Frame-to-frame matches: the last frame's points projected with T_search (frameSources) and matched.
struct FrameMatches {
  std::vector<MatchSource> src;
  std::vector<int> srcKp;              // the last frame's keypoint per source
  std::vector<Eigen::Vector3d> srcX;   // world position per source
  std::vector<int> srcPoint;           // map point per source, -1: temporary (depth only)
  std::vector<Match> matches;
  Eigen::Isometry3d T_search = Eigen::Isometry3d::Identity();
};

// The matches that enter the frame-to-frame motion-only BA, one entry per observation.
struct FrameObservations {
  std::vector<PoseObservation> obs;
  std::vector<int> kp, point;  // the current frame's keypoint; map point or -1 (temporary)
};

// The temporary (depth-only) matches the frame-to-frame BA kept; they stay in the final BA.
struct TemporaryMatches {
  std::vector<PoseObservation> obs;
  std::vector<char> kp;  // per keypoint of the current frame
};

}  // namespace detail

struct Tracker::Impl {
  using Clock = std::chrono::steady_clock;

  RgbdCamera cam;
  TrackerOptions opt;
  std::uint64_t seed = 1;
  Eigen::Isometry3d initialTcw = Eigen::Isometry3d::Identity();
  FeatureExtractor extractor;
  FlowEpipolarEstimator flow;
  long flowPrev = -1, flowCur = -1;  // frame numbers of the flow estimator's two images
  std::vector<double> invSigma2;

  detail::Map map;
  detail::Frame last;
  bool initialized = false;
  bool haveVelocity = false;
  Eigen::Isometry3d velocity = Eigen::Isometry3d::Identity();  // T_cw(cur) = velocity T_cw(last)
  double velocityDt = 0;                                          // the time step of `velocity` (s)
  int backfillKf = -1;  // a map's first keyframe, made before any angular rate was known
  Eigen::Vector3d lastOmega = Eigen::Vector3d::Zero();            // angular rate used for the last frame (rad/s)
  int lostInRow = 0;
  long frames = 0;
  long lastKfFrame = -1;
  int lastKf = -1;  // the keyframe this tracker made last (or relocalised against): the angle rule's
  int refKf = -1;
  std::vector<int> recentPoints;  // candidates for map-point culling
  std::size_t goodPointsAtDrop = 0;  // good points when dropBadPoints last counted
  TrackerStats stats;
  // With an atlas: relocalise in `map` (instead of starting a new one) when lost.
  bool hasAtlas = false;
  bool relocalizing = false;
  std::unique_ptr<detail::Relocalizer> reloc;
  // Loop closing: `reloc` is also its keyframe database; without an atlas it is built from the map
  // once it has `indexBuildAt` keyframes and rebuilt each time the map doubles (the words and their
  // idf then describe the whole map, not only its first keyframes).
  detail::LoopCloser loopCloser;
  std::size_t indexBuildAt = 0;
  bool released = false;  // the map was moved out (Tracker::releaseAtlas)

  Impl(const RgbdCamera& c, const TrackerOptions& o);
  static std::vector<double> levelInvSigma2(const FeatureExtractor& e, const TrackerOptions& o);

  // --- tracker.cpp: one frame, start to end ---
  // `features` were extracted from `in`; t0: when the frame's time started (its extraction).
  FrameResult track(const RgbdInput& in, FeatureSet features, Clock::time_point t0);
  detail::Frame frameOf(const RgbdInput& in, FeatureSet features, long fid, FrameResult& res) const;
  // Throws if a prepared frame's features were not extracted on this tracker's camera and grid.
  void checkPrepared(const PreparedFrame& frame) const;
  void checkNotReleased() const;
  // An atlas of this tracker's camera and pyramid holding `compacted` (detail::compactMap's).
  Atlas atlasOf(detail::Map compacted) const;
  FrameResult trackedFrame(detail::Frame& cur, FrameResult& res, Clock::time_point t0);
  // T_cw is farther from `reference` than motion over dt seconds explains (max_jump_rate*).
  bool fartherThanMotion(const Eigen::Isometry3d& T_cw, const Eigen::Isometry3d& reference, double dt) const;
  // cur's optimised pose is farther from the prediction than motion explains (max_jump_rate*).
  bool implausibleJump(const detail::Frame& cur, const Eigen::Isometry3d& predicted) const;
  FrameResult lostFrame(FrameResult& res, const detail::Prediction& pred, const char* why, Clock::time_point t0);
  FrameResult relocalizedFrame(detail::Frame& cur, const RgbdInput& in, const detail::Prediction& pred, FrameResult& res,
                               Clock::time_point t0);
  FrameResult newMapFrame(detail::Frame& cur, const detail::Prediction& pred, FrameResult& res, Clock::time_point t0);
  bool relocalize(detail::Frame& cur, const RgbdInput& in, FrameResult& res);
  void anchor(FrameResult& res) const;

  // --- tracker_stages.cpp: predict ---
  detail::Prediction predict(detail::Frame& cur, const RgbdInput& in, FrameResult& res);
  void correctFeatureTiming(detail::Frame& cur, const RgbdInput& in, const Eigen::Vector3d& omega, FrameResult& res) const;
  void pushFlowFrame(const RgbdInput& in, long fid);
  // --- match: the last frame ---
  detail::FrameMatches matchLastFrame(const detail::Frame& cur, const Eigen::Isometry3d& Tpred, FrameResult& res) const;
  void frameSources(const Eigen::Isometry3d& T, detail::FrameMatches& fm) const;
  std::vector<char> cullEpipolar(const detail::Frame& cur, const detail::FrameMatches& fm, const Eigen::Vector3d& omega,
                                 FrameResult& res);
  // --- optimise: frame to frame ---
  detail::FrameObservations frameObservations(const detail::Frame& cur, const detail::FrameMatches& fm,
                                              const std::vector<char>& culled) const;
  Eigen::Vector3d measuredAngularRate(const detail::Frame& cur) const;
  void backfillFirstKeyFrame(const Eigen::Vector3d& omega);
  detail::TemporaryMatches keepFrameInliers(detail::Frame& cur, const detail::FrameObservations& fo,
                                            const PoseOptimizationResult& po) const;
  // --- match and optimise: the local map ---
  bool trackLocalMap(detail::Frame& cur, const detail::TemporaryMatches& temporary, FrameResult& res);
  std::vector<int> localKeyFrames(const detail::Frame& f);
  void matchLocalMap(detail::Frame& cur, const std::vector<char>& kpTemporary);
  bool optimizeWithLocalMap(detail::Frame& cur, const std::vector<PoseObservation>& temporaryObs, FrameResult& res);
  void updateMotionModel(const detail::Frame& cur, const Eigen::Vector3d& omega);

  // --- tracker_keyframes.cpp ---
  bool needKeyFrame(const detail::Frame& f, int inliers) const;
  void insertKeyFrame(detail::Frame& cur, FrameResult& res);
  int createKeyFrame(detail::Frame& f, bool allDepthPoints);
  void localBundleAdjustment(detail::Frame& cur, int kf);
  void cullMapPoints(int currentKf);
  // Culls the keyframes covisible with `currentKf` that are redundant (keyframe_culling); frame f's
  // points that turned bad with them are unlinked.
  void cullKeyFrames(detail::Frame& f, int currentKf);
  // Frame f's links to points that turned bad (culled, fused) are cleared.
  void unlinkBadPoints(detail::Frame& f) const;
  // Once most of the map's points are bad (culled, fused, merged), drops them and renumbers every
  // point id the tracker holds (frame f's, the last frame's, the recent points, the loop closer's):
  // a long drive's map would otherwise keep every point it ever made.
  void dropBadPoints(detail::Frame& f);
  void closeLoop(detail::Frame& f, int kf, FrameResult& res);
  void startMap(detail::Frame& f, const Eigen::Isometry3d& T);

  // --- small helpers ---
  int weight(const detail::MapPoint& mp) const { return mp.observationWeight(map.keyframes); }

  // The camera's angular rate (rad/s, camera frame) of a step T_cw(b) = step T_cw(a) taking dt.
  static Eigen::Vector3d angularRate(const Eigen::Isometry3d& step, double dt) {
    if (!(dt > 1e-4 && dt < 0.5)) return Eigen::Vector3d::Zero();
    return -logSO3(step.linear()) / dt;
  }

  PoseObservation observation(const detail::Frame& f, int kp, const Eigen::Vector3d& X) const {
    const Keypoint& k = f.features.keypoints[std::size_t(kp)];
    PoseObservation o;
    o.X_w = X;
    o.uv = {k.ux, k.uy};
    o.u_right = k.u_right;
    o.inv_sigma2 = invSigma2[std::size_t(k.level)];
    return o;
  }

  bool inBounds(const Eigen::Vector2d& uv) const {
    const FeatureGrid& g = extractor.emptyGrid();
    return uv.x() >= g.min_x && uv.x() < g.max_x && uv.y() >= g.min_y && uv.y() < g.max_y;
  }
};

}  // namespace lightnav::vslam
