#include "lightnav/vslam/tracker.h"

#include <opencv2/core.hpp>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include "lightnav/common/error.h"
#include "lightnav/common/random.h"
#include "lightnav/vslam/epipolar.h"
#include "lightnav/vslam/features.h"
#include "lightnav/vslam/matching.h"
#include "lightnav/vslam/pose_optimizer.h"
#include "atlas_data.h"
#include "local_ba.h"
#include "loop_closing.h"
#include "map.h"
#include "relocalizer.h"

namespace lightnav::vslam {

const char* toString(TrackingState s) { return s == TrackingState::Ok ? "ok" : "lost"; }

namespace {

using detail::KeyFrame;
using detail::Map;
using detail::MapPoint;

struct Frame {
  long id = -1;
  double t = 0;
  FeatureSet features;
  std::vector<int> points;    // map point per keypoint, -1
  std::vector<char> outlier;  // per keypoint: its match was rejected by the last optimisation
  Eigen::Isometry3d T_cw = Eigen::Isometry3d::Identity();
};

std::uint64_t mix(std::uint64_t x) {  // splitmix64
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

struct Tracker::Impl {
  RgbdCamera cam;
  TrackerOptions opt;
  std::uint64_t seed = 1;
  Eigen::Isometry3d initialTcw = Eigen::Isometry3d::Identity();
  FeatureExtractor extractor;
  FlowEpipolarEstimator flow;
  long flowPrev = -1, flowCur = -1;  // frame numbers of the flow estimator's two images
  std::vector<double> invSigma2;

  Map map;
  Frame last;
  bool initialized = false;
  bool haveVelocity = false;
  Eigen::Isometry3d velocity = Eigen::Isometry3d::Identity();  // T_cw(cur) = velocity T_cw(last)
  double velocityDt = 0;                                          // the time step of `velocity` (s)
  int backfillKf = -1;  // a map's first keyframe, made before any angular rate was known
  Eigen::Vector3d lastOmega = Eigen::Vector3d::Zero();            // angular rate used for the last frame (rad/s)
  int lostInRow = 0;
  long frames = 0;
  long lastKfFrame = -1;
  int refKf = -1;
  std::vector<int> recentPoints;  // candidates for map-point culling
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

  Impl(const RgbdCamera& c, const TrackerOptions& o)
      : cam(c), opt(o), extractor(c, o.extractor), flow(c, o.flow), loopCloser(c, o, levelInvSigma2(extractor, o)) {
    invSigma2 = levelInvSigma2(extractor, o);
    indexBuildAt = std::size_t(o.loop.min_gap);
  }

  static std::vector<double> levelInvSigma2(const FeatureExtractor& e, const TrackerOptions& o) {
    std::vector<double> v;
    for (int l = 0; l < o.extractor.levels; ++l) v.push_back(e.levelInvSigma2(l));
    return v;
  }

  // Relocalisation of `cur` in the map, then the local map tracked from the pose found (as ORB-SLAM
  // does: the relocaliser's matches come from one keyframe group, the local map adds the rest of the
  // view and pins the pose). On success `cur` has its pose and matched points.
  bool relocalize(Frame& cur, const RgbdInput& in, FrameResult& res) {
    ++stats.reloc_attempts;
    const detail::RelocResult r = reloc->relocalize(map, cur.features, mix(seed ^ mix(std::uint64_t(cur.id) + 0x2545F491ull)), in);
    res.reloc_candidates = r.candidates_tried;
    if (!r.ok) return false;
    cur.T_cw = r.T_cw;
    cur.points = r.points;
    cur.outlier.assign(cur.features.size(), 0);
    refKf = r.keyframe;
    if (!trackLocalMap(cur, std::vector<char>(cur.features.size(), 0), {}, res)) return false;
    lastKfFrame = cur.id;
    haveVelocity = false;
    lastOmega = Eigen::Vector3d::Zero();
    backfillKf = -1;
    relocalizing = false;
    ++stats.relocalizations;
    return true;
  }

  int weight(const MapPoint& mp) const { return mp.observationWeight(map.keyframes); }

  // The loop step for keyframe kf, made from frame f (docs/tracker.md "Loop closing"). After a
  // correction the frame takes its keyframe's new pose and points (fused duplicates replaced); the
  // motion model, a relative step, stays valid.
  void closeLoop(Frame& f, int kf, FrameResult& res) {
    if (!hasAtlas && map.keyframes.size() >= indexBuildAt) {
      if (!reloc) reloc = std::make_unique<detail::Relocalizer>(cam, opt, invSigma2);
      reloc->build(map);
      indexBuildAt = 2 * map.keyframes.size();
    }
    if (!reloc || !reloc->built()) return;
    const auto t0 = std::chrono::steady_clock::now();
    const detail::LoopReport r = loopCloser.process(map, kf, *reloc, mix(seed ^ mix(std::uint64_t(kf) + 0x4C4F4F50ull)));
    stats.loops_detected += r.detected;
    res.loop_detected = r.detected;
    if (r.closed || r.fused > 0) {
      const KeyFrame& k = map.keyframes[std::size_t(kf)];
      f.T_cw = k.T_cw;
      for (std::size_t i = 0; i < f.points.size(); ++i) {
        if (k.points[i] >= 0) f.points[i] = k.points[i], f.outlier[i] = 0;
        else if (f.points[i] >= 0 && map.points[std::size_t(f.points[i])].bad) f.points[i] = -1;
      }
    }
    if (r.closed) {
      ++stats.loop_closures;
      res.loop_closed = true;
      res.loop_keyframe = r.match;
      res.loop_correction_m = r.correction_m;
      res.loop_correction_deg = r.correction_deg;
    }
    stats.loop_ms_total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  // The camera's angular rate (rad/s, camera frame) of a step T_cw(b) = step T_cw(a) taking dt.
  static Eigen::Vector3d angularRate(const Eigen::Isometry3d& step, double dt) {
    if (!(dt > 1e-4 && dt < 0.5)) return Eigen::Vector3d::Zero();
    return -logSO3(step.linear()) / dt;
  }

  PoseObservation observation(const Frame& f, int kp, const Eigen::Vector3d& X) const {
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

  // A new map with `f` as its first keyframe at pose T.
  void startMap(Frame& f, const Eigen::Isometry3d& T) {
    map.clear();
    recentPoints.clear();
    loopCloser.reset();
    if (!hasAtlas) reloc.reset();
    indexBuildAt = std::size_t(opt.loop.min_gap);
    f.T_cw = T;
    f.points.assign(f.features.size(), -1);
    f.outlier.assign(f.features.size(), 0);
    createKeyFrame(f, /*allDepthPoints=*/true);
    initialized = true;
    haveVelocity = false;
    ++stats.maps_started;
  }

  // Keyframe from frame f (its inlier matches become observations) plus new points from depth.
  int createKeyFrame(Frame& f, bool allDepthPoints) {
    KeyFrame kf;
    kf.id = int(map.keyframes.size());
    kf.frame = f.id;
    kf.timestamp = f.t;
    kf.T_cw = f.T_cw;
    kf.features = f.features;
    kf.points.assign(f.features.size(), -1);
    map.keyframes.push_back(std::move(kf));
    const int id = int(map.keyframes.size()) - 1;
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      const int p = f.points[i];
      if (p < 0 || f.outlier[i] || map.points[std::size_t(p)].bad) continue;
      map.addObservation(p, id, int(i));
      map.updateNormalAndDepth(p, opt.extractor.scale, opt.extractor.levels);
      map.updateDescriptor(p);
    }
    // New points from depth, closest first: all closer than close_depth, at least new_points_min.
    std::vector<std::pair<float, int>> byDepth;
    for (std::size_t i = 0; i < f.features.size(); ++i) {
      const Keypoint& k = f.features.keypoints[i];
      const bool free = f.points[i] < 0 || f.outlier[i] || map.points[std::size_t(f.points[i])].bad;
      if (k.depth > 0 && free) byDepth.emplace_back(k.depth, int(i));
    }
    std::sort(byDepth.begin(), byDepth.end());
    const Eigen::Isometry3d Twc = f.T_cw.inverse();
    int created = 0;
    for (const auto& [z, i] : byDepth) {
      if (!allDepthPoints && z > opt.close_depth && created >= opt.new_points_min) break;
      const Keypoint& k = f.features.keypoints[std::size_t(i)];
      MapPoint mp;
      mp.X = Twc * backProject(cam, k.ux, k.uy, z);
      mp.descriptor = f.features.descriptors[std::size_t(i)];
      mp.ref_kf = id;
      mp.first_kf = id;
      map.points.push_back(mp);
      const int pid = int(map.points.size()) - 1;
      map.addObservation(pid, id, i);
      map.updateNormalAndDepth(pid, opt.extractor.scale, opt.extractor.levels);
      f.points[std::size_t(i)] = pid;
      f.outlier[std::size_t(i)] = 0;
      recentPoints.push_back(pid);
      ++created;
    }
    map.updateCovisibility(id);
    if (reloc) reloc->addKeyFrame(map, id);
    lastKfFrame = f.id;
    refKf = id;
    stats.keyframes = map.keyframes.size();
    return id;
  }

  void cullMapPoints(int currentKf) {
    std::vector<int> keep;
    for (int p : recentPoints) {
      MapPoint& mp = map.points[std::size_t(p)];
      if (mp.bad) continue;
      const int age = currentKf - mp.first_kf;
      bool drop = false;
      if (double(mp.found) / double(std::max(mp.visible, 1)) < 0.25) drop = true;
      else if (age >= 2 && weight(mp) <= 3) drop = true;
      if (drop) {
        const auto obs = mp.observations;
        for (const auto& o : obs) map.eraseObservation(p, o.first);
        mp.bad = true;
      } else if (age < 3) {
        keep.push_back(p);
      }
    }
    recentPoints.swap(keep);
  }

  bool needKeyFrame(const Frame& f, int inliers) const {
    const int nKfs = int(map.keyframes.size());
    const int minObs = nKfs <= 2 ? std::min(2, opt.keyframe_min_observations) : opt.keyframe_min_observations;
    int refMatches = 0;
    if (refKf >= 0)
      for (int p : map.keyframes[std::size_t(refKf)].points)
        if (p >= 0 && !map.points[std::size_t(p)].bad && weight(map.points[std::size_t(p)]) >= minObs) ++refMatches;
    int trackedClose = 0, untrackedClose = 0;
    for (std::size_t i = 0; i < f.features.size(); ++i) {
      const float z = f.features.keypoints[i].depth;
      if (!(z > 0 && z < opt.close_depth)) continue;
      if (f.points[i] >= 0 && !f.outlier[i]) ++trackedClose;
      else ++untrackedClose;
    }
    const bool needClose = trackedClose < opt.keyframe_close_tracked && untrackedClose > opt.keyframe_close_untracked;
    const double ratio = nKfs < 2 ? 0.4 : opt.keyframe_ratio;
    const long since = f.id - lastKfFrame;
    const bool c1a = since >= opt.keyframe_max_frames;
    const bool c1b = since >= opt.keyframe_min_frames;
    const bool c1c = inliers < 0.25 * refMatches || needClose;
    const bool c2 = (inliers < ratio * refMatches || needClose) && inliers > 15;
    return (c1a || c1b || c1c) && c2;
  }

  // Frame-to-frame sources: the last frame's tracked map points and, as ORB-SLAM's "visual odometry"
  // points, its other close features with a depth reading (temporary points, never in the map),
  // projected with T. srcX: world position per source; srcPoint: map point id or -1 (temporary).
  void frameSources(const Eigen::Isometry3d& T, std::vector<MatchSource>& src, std::vector<int>& srcKp,
                    std::vector<Eigen::Vector3d>& srcX, std::vector<int>& srcPoint) const {
    src.clear();
    srcKp.clear();
    srcX.clear();
    srcPoint.clear();
    const auto add = [&](std::size_t i, const Eigen::Vector3d& X, int p) {
      const Eigen::Vector3d Xc = T * X;
      if (!(Xc.z() > 0.05)) return;
      const Eigen::Vector2d uv = projectPinhole(cam, Xc);
      if (!inBounds(uv)) return;
      const Keypoint& k = last.features.keypoints[i];
      MatchSource s;
      s.predicted = uv;
      s.level = k.level;
      s.descriptor = last.features.descriptors[i];
      s.has_previous = true;
      s.previous = {k.ux, k.uy};
      src.push_back(s);
      srcKp.push_back(int(i));
      srcX.push_back(X);
      srcPoint.push_back(p);
    };
    std::vector<std::pair<float, int>> temporary;
    for (std::size_t i = 0; i < last.points.size(); ++i) {
      const int p = last.points[i];
      if (p >= 0 && !last.outlier[i] && !map.points[std::size_t(p)].bad) {
        add(i, map.points[std::size_t(p)].X, p);
      } else if (opt.temporary_points && last.features.keypoints[i].depth > 0) {
        temporary.emplace_back(last.features.keypoints[i].depth, int(i));
      }
    }
    std::sort(temporary.begin(), temporary.end());
    const Eigen::Isometry3d Twc = last.T_cw.inverse();
    int n = 0;
    for (const auto& [z, i] : temporary) {
      if (z > opt.close_depth && n >= opt.new_points_min) break;
      const Keypoint& k = last.features.keypoints[std::size_t(i)];
      add(std::size_t(i), Twc * backProject(cam, k.ux, k.uy, z), -1);
      ++n;
    }
  }

  std::vector<int> localKeyFrames(const Frame& f) {
    std::unordered_map<int, int> counts;
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      const int p = f.points[i];
      if (p < 0 || f.outlier[i] || map.points[std::size_t(p)].bad) continue;
      for (const auto& o : map.points[std::size_t(p)].observations) ++counts[o.first];
    }
    std::vector<std::pair<int, int>> v;
    for (const auto& [k, c] : counts)
      if (!map.keyframes[std::size_t(k)].bad) v.emplace_back(c, k);
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second > b.second; });
    std::vector<int> out;
    for (const auto& [c, k] : v) {
      if (int(out.size()) >= opt.local_keyframes) break;
      out.push_back(k);
    }
    if (!out.empty()) refKf = out.front();
    // Add the best covisible neighbours of the strongest ones while there is room.
    for (std::size_t i = 0; i < out.size() && int(out.size()) < opt.local_keyframes; ++i)
      for (int n : map.bestCovisible(out[i], 10)) {
        if (int(out.size()) >= opt.local_keyframes) break;
        if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
      }
    if (out.empty() && refKf >= 0) out.push_back(refKf);
    return out;
  }

  // Step 4 of track(): the points of the local map (the covisible keyframes') projected and matched,
  // then the motion-only BA on all matches and `temporaryObs`. False: too few inliers (cur.T_cw kept).
  bool trackLocalMap(Frame& cur, const std::vector<char>& kpTemporary, const std::vector<PoseObservation>& temporaryObs,
                     FrameResult& res) {
    const long fid = cur.id;
    for (std::size_t i = 0; i < cur.points.size(); ++i)
      if (cur.points[i] >= 0) map.points[std::size_t(cur.points[i])].matched_in_frame = fid;
    const std::vector<int> localKfs = localKeyFrames(cur);
    const Eigen::Vector3d Ow = cur.T_cw.inverse().translation();
    std::vector<MatchSource> msrc;
    std::vector<int> msrcPoint;
    for (int k : localKfs)
      for (int p : map.keyframes[std::size_t(k)].points) {
        if (p < 0) continue;
        MapPoint& mp = map.points[std::size_t(p)];
        if (mp.bad || mp.matched_in_frame == fid || mp.local_map_frame == fid) continue;
        mp.local_map_frame = fid;
        const Eigen::Vector3d Xc = cur.T_cw * mp.X;
        if (!(Xc.z() > 0.05)) continue;
        const Eigen::Vector2d uv = projectPinhole(cam, Xc);
        if (!inBounds(uv)) continue;
        const Eigen::Vector3d ray = mp.X - Ow;
        const double dist = ray.norm();
        if (dist < 0.8 * mp.min_distance || dist > 1.2 * mp.max_distance) continue;
        if (ray.dot(mp.normal) < 0.5 * dist) continue;
        ++mp.visible;
        MatchSource s;
        s.predicted = uv;
        s.level = mp.predictedLevel(dist, opt.extractor);
        s.descriptor = mp.descriptor;
        msrc.push_back(s);
        msrcPoint.push_back(p);
      }
    std::vector<char> taken(cur.features.size(), 0);
    for (std::size_t i = 0; i < cur.points.size(); ++i) taken[i] = cur.points[i] >= 0 || kpTemporary[i];
    for (const Match& m : matchByProjection(msrc, cur.features, opt.map_match, &taken))
      cur.points[std::size_t(m.feature)] = msrcPoint[std::size_t(m.source)];
    std::vector<PoseObservation> obs;
    std::vector<int> obsKp;
    for (std::size_t i = 0; i < cur.points.size(); ++i) {
      if (cur.points[i] < 0) continue;
      obs.push_back(observation(cur, int(i), map.points[std::size_t(cur.points[i])].X));
      obsKp.push_back(int(i));
    }
    const std::size_t mapObs = obs.size();
    obs.insert(obs.end(), temporaryObs.begin(), temporaryObs.end());
    res.map_matches = int(obs.size());
    const PoseOptimizationResult po = optimizePose(cam, obs, cur.T_cw, opt.pose);
    res.inliers = po.inliers;
    res.chi2_per_inlier = po.inliers > 0 ? po.chi2 / po.inliers : 0;
    if (po.inliers < opt.min_inliers) return false;
    cur.T_cw = po.T_cw;
    for (std::size_t i = 0; i < mapObs; ++i) {
      const int kp = obsKp[i];
      if (po.inlier[i]) {
        ++map.points[std::size_t(cur.points[std::size_t(kp)])].found;
      } else {
        cur.outlier[std::size_t(kp)] = 1;
      }
    }
    const Eigen::LDLT<Matrix6d> ldlt(po.information);
    if (ldlt.info() == Eigen::Success && ldlt.isPositive()) res.covariance = ldlt.solve(Matrix6d::Identity());
    return true;
  }

  FrameResult track(const RgbdInput& in) {
    const auto t0 = std::chrono::steady_clock::now();
    FrameResult res;
    res.index = std::uint64_t(frames);
    res.timestamp = in.timestamp;
    const long fid = frames++;
    cv::theRNG().state = mix(seed ^ mix(std::uint64_t(fid)));

    Frame cur;
    cur.id = fid;
    cur.t = in.timestamp;
    cur.features = extractor.extract(in);  // throws only for a size mismatch
    cur.points.assign(cur.features.size(), -1);
    cur.outlier.assign(cur.features.size(), 0);
    res.features = int(cur.features.size());
    res.features_with_depth = cur.features.withDepth();
    // Rolling shutter: correct the keypoints with the motion model's angular rate (again below with
    // the measured one).
    const bool rollingShutter = cam.readout > 0;
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();
    if (initialized && haveVelocity) omega = angularRate(velocity, velocityDt);
    if (opt.depth_timing && in.depth_time_offset != 0 && haveVelocity) {
      compensateDepthTiming(cur.features, in, cam, omega, opt.extractor);
      res.features_with_depth = cur.features.withDepth();
    }
    if (rollingShutter && initialized && haveVelocity) correctRollingShutter(cur.features, cam, omega);
    if (opt.epipolar_culling) {
      flow.pushFrame(in);
      flowPrev = flowCur;
      flowCur = fid;
    }
    const Eigen::Isometry3d Tpred = !initialized ? initialTcw : haveVelocity ? velocity * last.T_cw : last.T_cw;
    const auto finish = [&](FrameResult& r) {
      r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      return r;
    };
    const auto lost = [&](const char* why) {
      res.state = TrackingState::Lost;
      res.reason = why;
      res.T_wc = Tpred.inverse();
      ++lostInRow;
      haveVelocity = false;
      return finish(res);
    };
    if (res.features < opt.min_features) return lost("no texture");
    if (res.features_with_depth < opt.min_depth_features) return lost("no depth");

    if (hasAtlas && (relocalizing || lostInRow >= opt.lost_reset_frames)) {
      relocalizing = true;
      if (!relocalize(cur, in, res)) return lost("relocalizing");
      res.state = TrackingState::Ok;
      res.relocalized = true;
      res.T_wc = cur.T_cw.inverse();
      lostInRow = 0;
      anchor(res);
      last = std::move(cur);
      return finish(res);
    }
    if (!initialized || lostInRow >= opt.lost_reset_frames) {
      startMap(cur, Tpred);
      lastOmega = Eigen::Vector3d::Zero();
      backfillKf = rollingShutter ? 0 : -1;  // corrected once the next frame measures the angular rate
      res.state = TrackingState::Ok;
      res.initialized_map = true;
      res.keyframe = true;
      res.T_wc = cur.T_cw.inverse();
      // A first map's pose is the given origin; a restarted one's is a guess (1 m^2, 1 rad^2).
      res.covariance = stats.maps_started > 1 ? Matrix6d(Matrix6d::Identity()) : Matrix6d(Matrix6d::Zero());
      lostInRow = 0;
      anchor(res);
      last = std::move(cur);
      return finish(res);
    }

    // 1. Frame to frame: prediction, grid search; a wider search (without the direction check, whose
    //    reference is the prediction) when too few matches pass or the direction check rejects many
    //    (then the motion model was wrong), and finally a zero-motion prediction.
    std::vector<MatchSource> src;
    std::vector<int> srcKp, srcPoint;
    std::vector<Eigen::Vector3d> srcX;
    std::vector<Match> matches;
    MatchStats mst;
    Eigen::Isometry3d Tsearch = Tpred;
    struct Attempt {
      bool velocityModel;
      int extraRing;
      bool directionCheck;
    };
    const int lostRing = lostInRow > 0 ? 1 : 0;
    const Attempt attempts[] = {{true, lostRing, true}, {true, lostRing + 1, false}, {false, 2, false}};
    for (const Attempt& a : attempts) {
      Tsearch = a.velocityModel ? Tpred : last.T_cw;
      frameSources(Tsearch, src, srcKp, srcX, srcPoint);
      MatchOptions mo = opt.frame_match;
      mo.ring += a.extraRing;
      mo.direction_check = mo.direction_check && a.directionCheck;
      if (a.extraRing > 0 && mo.radius > 0) mo.radius *= 2;
      matches = matchByProjection(src, cur.features, mo, nullptr, &mst);
      res.rejected_direction += mst.rejected_direction;
      const bool modelDoubtful = mst.rejected_direction > opt.direction_max_rejected * (mst.matched + mst.rejected_direction);
      if (int(matches.size()) >= opt.frame_match_min && !modelDoubtful) break;
    }

    // 2. Epipolar culling with LK flow + RANSAC F (eq. 4).
    std::vector<char> culled(matches.size(), 0);
    if (opt.epipolar_culling && flowPrev == last.id && !src.empty()) {
      // LK on an evenly strided subset of the sources (they are in grid round-robin order, so a
      // prefix would cover only the top of the image).
      // The order of the pairs is shuffled by the seed: cv::findFundamentalMat's RANSAC draws its
      // samples with a fixed internal generator, so the order is what makes runs seed-dependent.
      std::vector<Eigen::Vector2d> prevPx, guessPx;
      const std::size_t nLk = std::min(src.size(), std::size_t(opt.flow.max_points));
      std::vector<std::size_t> order(nLk);
      for (std::size_t j = 0; j < nLk; ++j) order[j] = j * src.size() / nLk;
      Random shuffle(mix(seed ^ mix(std::uint64_t(fid) + 0x5851F42Dull)));
      for (std::size_t j = nLk; j > 1; --j) std::swap(order[j - 1], order[std::size_t(shuffle.nextU64() % j)]);
      for (const std::size_t s : order) {
        const Keypoint& k = last.features.keypoints[std::size_t(srcKp[s])];
        prevPx.emplace_back(k.x, k.y);
        guessPx.push_back(cam.distort(src[s].predicted));
      }
      const Eigen::Vector3d prevOmega = lastOmega, curOmega = omega;
      const auto prevMap = [&](const Eigen::Vector2d& p) { return cam.rollingShutterCorrect(cam.undistort(p), p.y(), prevOmega); };
      const auto curMap = [&](const Eigen::Vector2d& p) { return cam.rollingShutterCorrect(cam.undistort(p), p.y(), curOmega); };
      const EpipolarGeometry geo = rollingShutter ? flow.estimate(prevPx, guessPx, prevMap, curMap) : flow.estimate(prevPx, guessPx);
      res.flow_pairs = geo.tracked;
      res.flow_inliers = geo.valid ? geo.inliers : 0;
      if (geo.valid) {
        for (std::size_t m = 0; m < matches.size(); ++m) {
          const Keypoint& k = cur.features.keypoints[std::size_t(matches[m].feature)];
          const double D = epipolarDistance(geo.F, src[std::size_t(matches[m].source)].previous, {k.ux, k.uy});
          if (D > opt.epipolar_threshold * extractor.levelScale(k.level)) culled[m] = 1, ++res.culled_epipolar;
        }
      }
    }

    // 3. Motion-only BA on the frame-to-frame matches (map points and temporary points).
    std::vector<PoseObservation> obs;
    std::vector<int> obsKp, obsPoint;
    for (std::size_t m = 0; m < matches.size(); ++m) {
      if (culled[m]) continue;
      const int kp = matches[m].feature, s = matches[m].source;
      PoseObservation o = observation(cur, kp, srcX[std::size_t(s)]);
      obs.push_back(o);
      obsKp.push_back(kp);
      obsPoint.push_back(srcPoint[std::size_t(s)]);
    }
    res.frame_matches = int(obs.size());
    PoseOptimizationResult po = optimizePose(cam, obs, Tsearch, opt.pose);
    if (po.inliers < std::max(10, opt.min_inliers / 2)) return lost("too few inliers");
    cur.T_cw = po.T_cw;
    if (rollingShutter) {  // the measured angular rate of this step
      // The step's mean rate belongs to the middle of the step; extrapolated by half a step with
      // the previous step's rate, it estimates the rate at this frame.
      const Eigen::Vector3d stepRate = angularRate(cur.T_cw * last.T_cw.inverse(), cur.t - last.t);
      const Eigen::Vector3d prevRate = haveVelocity ? angularRate(velocity, velocityDt) : stepRate;
      omega = opt.rate_extrapolation ? Eigen::Vector3d(stepRate + 0.5 * (stepRate - prevRate)) : stepRate;
      correctRollingShutter(cur.features, cam, omega);
      if (backfillKf >= 0) {
        // The map's first keyframe had no angular rate: correct it with this step's (the rate
        // changes little in one frame) and move the points it created accordingly.
        KeyFrame& kf0 = map.keyframes[std::size_t(backfillKf)];
        correctRollingShutter(kf0.features, cam, omega);
        const Eigen::Isometry3d Twc0 = kf0.T_cw.inverse();
        for (std::size_t i = 0; i < kf0.points.size(); ++i) {
          const int p = kf0.points[i];
          const Keypoint& k = kf0.features.keypoints[i];
          if (p < 0 || map.points[std::size_t(p)].ref_kf != backfillKf || k.depth <= 0) continue;
          map.points[std::size_t(p)].X = Twc0 * backProject(cam, k.ux, k.uy, k.depth);
        }
        backfillKf = -1;
      }
    }
    std::vector<PoseObservation> temporaryObs;  // inlier temporary matches stay in the final BA
    std::vector<char> kpTemporary(cur.features.size(), 0);
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (!po.inlier[i]) continue;
      if (obsPoint[i] >= 0) {
        cur.points[std::size_t(obsKp[i])] = obsPoint[i];
      } else {
        temporaryObs.push_back(observation(cur, obsKp[i], obs[i].X_w));
        kpTemporary[std::size_t(obsKp[i])] = 1;
      }
    }

    // 4. The local map: points of the covisible keyframes, projected and matched, then BA again.
    if (!trackLocalMap(cur, kpTemporary, temporaryObs, res)) return lost("too few inliers");

    // 5. Motion model, keyframe.
    velocity = cur.T_cw * last.T_cw.inverse();
    velocityDt = cur.t - last.t;
    haveVelocity = true;
    lastOmega = omega;
    lostInRow = 0;
    if (needKeyFrame(cur, res.inliers)) {
      const int kf = createKeyFrame(cur, false);
      res.keyframe = true;
      if (opt.local_ba) {
        const auto b0 = std::chrono::steady_clock::now();
        detail::LocalBaOptions lo;
        lo.max_keyframes = opt.local_ba_keyframes;
        lo.iterations = opt.local_ba_iterations;
        lo.chi2_mono = opt.pose.chi2_mono;
        lo.chi2_stereo = opt.pose.chi2_stereo;
        detail::localBundleAdjustment(map, kf, cam, invSigma2, opt.extractor.scale, opt.extractor.levels, lo);
        stats.local_ba_ms_total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - b0).count();
        ++stats.local_ba_runs;
        // The frame is the keyframe: it takes the corrected pose (the motion model keeps its step).
        cur.T_cw = map.keyframes[std::size_t(kf)].T_cw;
        for (std::size_t i = 0; i < cur.points.size(); ++i)
          if (cur.points[i] >= 0 && map.points[std::size_t(cur.points[i])].bad) cur.points[i] = -1;
      }
      if (opt.map_point_culling) cullMapPoints(kf);
      if (opt.loop.enabled) closeLoop(cur, kf, res);
    }
    res.state = TrackingState::Ok;
    res.T_wc = cur.T_cw.inverse();
    anchor(res);
    last = std::move(cur);
    return finish(res);
  }

  // FrameResult's keyframe anchor of a tracked frame's pose.
  void anchor(FrameResult& res) const {
    if (refKf < 0 || std::size_t(refKf) >= map.keyframes.size()) return;
    res.reference_keyframe = refKf;
    res.T_kc = map.keyframes[std::size_t(refKf)].T_cw * res.T_wc;
  }
};

Tracker::Tracker(const RgbdCamera& camera, const TrackerOptions& options, std::uint64_t seed, const Eigen::Isometry3d& initialPose)
    : impl_(std::make_unique<Impl>(camera, options)) {
  impl_->seed = seed;
  impl_->initialTcw = initialPose.inverse();
  const FeatureGrid& g = impl_->extractor.emptyGrid();
  if (g.cols < 2 || g.rows < 2)
    throw Error("[vslam] cell_size: " + std::to_string(options.extractor.cell_size) + " px gives a " + std::to_string(g.cols) +
                "x" + std::to_string(g.rows) + " grid for a " + std::to_string(camera.width) + "x" +
                std::to_string(camera.height) + " image (expected at least 2x2 cells)");
}
Tracker::Tracker(const RgbdCamera& camera, const TrackerOptions& options, const Atlas& atlas, std::uint64_t seed)
    : Tracker(camera, options, seed) {
  const detail::AtlasData& d = detail::AtlasAccess::data(atlas);
  const RgbdCamera& a = d.camera;
  if (atlas.keyframeCount() == 0) throw Error("atlas: no keyframes to relocalise in");
  if (a.width != camera.width || a.height != camera.height || a.fx != camera.fx || a.fy != camera.fy || a.cx != camera.cx ||
      a.cy != camera.cy)
    throw Error("atlas: built with another camera (" + std::to_string(a.width) + "x" + std::to_string(a.height) + ", fx " +
                std::to_string(a.fx) + ") than the tracker's (" + std::to_string(camera.width) + "x" +
                std::to_string(camera.height) + ", fx " + std::to_string(camera.fx) + ")");
  if (d.levels != options.extractor.levels || d.scale != options.extractor.scale)
    throw Error("atlas: built with " + std::to_string(d.levels) + " pyramid levels of scale " + std::to_string(d.scale) +
                "; [vslam] levels and scale must match");
  Impl& m = *impl_;
  m.map = d.map;
  m.hasAtlas = true;
  m.relocalizing = true;
  m.initialized = true;
  m.stats.keyframes = m.map.keyframes.size();
  m.reloc = std::make_unique<detail::Relocalizer>(camera, options, m.invSigma2);
  if (d.reloc_index && d.reloc_index->vocabulary == options.reloc.vocabulary) {
    m.reloc->use(*d.reloc_index);
  } else {
    m.reloc->build(m.map);
    d.reloc_index = std::make_shared<const detail::RelocIndex>(m.reloc->index());
  }
}
Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

FrameResult Tracker::track(const RgbdInput& frame) { return impl_->track(frame); }
TrackerStats Tracker::stats() const {
  TrackerStats s = impl_->stats;
  s.map_points = 0;
  for (const auto& p : impl_->map.points) s.map_points += !p.bad;
  return s;
}
const RgbdCamera& Tracker::camera() const { return impl_->cam; }
bool Tracker::relocalizing() const { return impl_->relocalizing; }
Eigen::Isometry3d Tracker::keyframePose(int id) const {
  const auto& kfs = impl_->map.keyframes;
  if (id < 0 || std::size_t(id) >= kfs.size())
    throw Error("tracker: no keyframe " + std::to_string(id) + " (the map has " + std::to_string(kfs.size()) + ")");
  return kfs[std::size_t(id)].T_cw.inverse();
}
Atlas Tracker::atlas() const {
  detail::AtlasData d;
  d.camera = impl_->cam;
  d.levels = impl_->opt.extractor.levels;
  d.scale = impl_->opt.extractor.scale;
  d.map = detail::compactMap(impl_->map);
  return detail::AtlasAccess::make(std::move(d));
}
const TrackerOptions& Tracker::options() const { return impl_->opt; }

}  // namespace lightnav::vslam
