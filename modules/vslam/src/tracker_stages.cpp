// The tracker's per-frame stages before the keyframe decision (tracker_impl.h): predict, match
// (the last frame, the epipolar culling, the local map) and optimise.
#include <Eigen/Cholesky>

#include <algorithm>
#include <unordered_map>

#include "lightnav/common/random.h"
#include "tracker_impl.h"

namespace lightnav::vslam {

using detail::Frame;
using detail::FrameMatches;
using detail::FrameObservations;
using detail::MapPoint;
using detail::Prediction;
using detail::TemporaryMatches;

// ---- Predict -------------------------------------------------------------------------------------

// The pose to search from (constant velocity, else the last pose; a first frame: the initial pose),
// the keypoints corrected with the motion model's angular rate, and the image handed to the flow.
Prediction Tracker::Impl::predict(Frame& cur, const RgbdInput& in, FrameResult& res) {
  Prediction p;
  if (initialized && haveVelocity) p.omega = angularRate(velocity, velocityDt);
  correctFeatureTiming(cur, in, p.omega, res);
  pushFlowFrame(in, cur.id);
  p.T_cw = !initialized ? initialTcw : haveVelocity ? velocity * last.T_cw : last.T_cw;
  return p;
}

// Depth read at another time than the image, and rolling shutter: both need the angular rate, so
// only with a motion model (the rolling shutter again after the optimisation, with the measured one).
void Tracker::Impl::correctFeatureTiming(Frame& cur, const RgbdInput& in, const Eigen::Vector3d& omega, FrameResult& res) const {
  if (opt.depth_timing && in.depth_time_offset != 0 && haveVelocity) {
    compensateDepthTiming(cur.features, in, cam, omega, opt.extractor);
    res.features_with_depth = cur.features.withDepth();
  }
  if (cam.readout > 0 && initialized && haveVelocity) correctRollingShutter(cur.features, cam, omega);
}

// Every frame goes to the flow estimator, lost ones too: the culling needs the previous image.
void Tracker::Impl::pushFlowFrame(const RgbdInput& in, long fid) {
  if (!opt.epipolar_culling) return;
  flow.pushFrame(in);
  flowPrev = flowCur;
  flowCur = fid;
}

// ---- Match: the last frame -----------------------------------------------------------------------

// Prediction, grid search; a wider search (without the direction check, whose reference is the
// prediction) when too few matches pass or the direction check rejects many (then the motion model
// was wrong), and finally a zero-motion prediction.
FrameMatches Tracker::Impl::matchLastFrame(const Frame& cur, const Eigen::Isometry3d& Tpred, FrameResult& res) const {
  FrameMatches fm;
  fm.T_search = Tpred;
  MatchStats mst;
  struct Attempt {
    bool velocityModel;
    int extraRing;
    bool directionCheck;
  };
  const int lostRing = lostInRow > 0 ? 1 : 0;
  const Attempt attempts[] = {{true, lostRing, true}, {true, lostRing + 1, false}, {false, 2, false}};
  for (const Attempt& a : attempts) {
    fm.T_search = a.velocityModel ? Tpred : last.T_cw;
    frameSources(fm.T_search, fm);
    MatchOptions mo = opt.frame_match;
    mo.ring += a.extraRing;
    mo.direction_check = mo.direction_check && a.directionCheck;
    if (a.extraRing > 0 && mo.radius > 0) mo.radius *= 2;
    fm.matches = matchByProjection(fm.src, cur.features, mo, nullptr, &mst);
    res.rejected_direction += mst.rejected_direction;
    const bool modelDoubtful = mst.rejected_direction > opt.direction_max_rejected * (mst.matched + mst.rejected_direction);
    if (int(fm.matches.size()) >= opt.frame_match_min && !modelDoubtful) break;
  }
  return fm;
}

// Frame-to-frame sources: the last frame's tracked map points and, as ORB-SLAM's "visual odometry"
// points, its other close features with a depth reading (temporary points, never in the map),
// projected with T.
void Tracker::Impl::frameSources(const Eigen::Isometry3d& T, FrameMatches& fm) const {
  fm.src.clear();
  fm.srcKp.clear();
  fm.srcX.clear();
  fm.srcPoint.clear();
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
    fm.src.push_back(s);
    fm.srcKp.push_back(int(i));
    fm.srcX.push_back(X);
    fm.srcPoint.push_back(p);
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

// Epipolar culling with LK flow + RANSAC F (eq. 4): per match, 1 if it lies farther than the
// threshold from its epipolar line. Needs the last frame's image in the flow estimator.
std::vector<char> Tracker::Impl::cullEpipolar(const Frame& cur, const FrameMatches& fm, const Eigen::Vector3d& omega,
                                              FrameResult& res) {
  std::vector<char> culled(fm.matches.size(), 0);
  if (!(opt.epipolar_culling && flowPrev == last.id && !fm.src.empty())) return culled;
  // LK on an evenly strided subset of the sources (they are in grid round-robin order, so a prefix
  // would cover only the top of the image).
  // The order of the pairs is shuffled by the seed: cv::findFundamentalMat's RANSAC draws its samples
  // from a generator it seeds with a fixed value on every call (not cv::theRNG()), so the order is
  // what makes runs seed-dependent.
  std::vector<Eigen::Vector2d> prevPx, guessPx;
  const std::size_t nLk = std::min(fm.src.size(), std::size_t(opt.flow.max_points));
  std::vector<std::size_t> order(nLk);
  for (std::size_t j = 0; j < nLk; ++j) order[j] = j * fm.src.size() / nLk;
  Random shuffle(detail::mix(seed ^ detail::mix(std::uint64_t(cur.id) + 0x5851F42Dull)));
  for (std::size_t j = nLk; j > 1; --j) std::swap(order[j - 1], order[std::size_t(shuffle.nextU64() % j)]);
  for (const std::size_t s : order) {
    const Keypoint& k = last.features.keypoints[std::size_t(fm.srcKp[s])];
    prevPx.emplace_back(k.x, k.y);
    guessPx.push_back(cam.distort(fm.src[s].predicted));
  }
  const Eigen::Vector3d prevOmega = lastOmega, curOmega = omega;
  const auto prevMap = [&](const Eigen::Vector2d& p) { return cam.rollingShutterCorrect(cam.undistort(p), p.y(), prevOmega); };
  const auto curMap = [&](const Eigen::Vector2d& p) { return cam.rollingShutterCorrect(cam.undistort(p), p.y(), curOmega); };
  const EpipolarGeometry geo = cam.readout > 0 ? flow.estimate(prevPx, guessPx, prevMap, curMap) : flow.estimate(prevPx, guessPx);
  res.flow_pairs = geo.tracked;
  res.flow_inliers = geo.valid ? geo.inliers : 0;
  if (!geo.valid) return culled;
  for (std::size_t m = 0; m < fm.matches.size(); ++m) {
    const Keypoint& k = cur.features.keypoints[std::size_t(fm.matches[m].feature)];
    const double D = epipolarDistance(geo.F, fm.src[std::size_t(fm.matches[m].source)].previous, {k.ux, k.uy});
    if (D > opt.epipolar_threshold * extractor.levelScale(k.level)) culled[m] = 1, ++res.culled_epipolar;
  }
  return culled;
}

// ---- Optimise: frame to frame --------------------------------------------------------------------

FrameObservations Tracker::Impl::frameObservations(const Frame& cur, const FrameMatches& fm,
                                                   const std::vector<char>& culled) const {
  FrameObservations fo;
  for (std::size_t m = 0; m < fm.matches.size(); ++m) {
    if (culled[m]) continue;
    const int kp = fm.matches[m].feature, s = fm.matches[m].source;
    fo.obs.push_back(observation(cur, kp, fm.srcX[std::size_t(s)]));
    fo.kp.push_back(kp);
    fo.point.push_back(fm.srcPoint[std::size_t(s)]);
  }
  return fo;
}

// The angular rate at this frame, measured by the optimised step: the step's mean rate belongs to
// the middle of the step; extrapolated by half a step with the previous step's rate, it estimates
// the rate at this frame.
Eigen::Vector3d Tracker::Impl::measuredAngularRate(const Frame& cur) const {
  const Eigen::Vector3d stepRate = angularRate(cur.T_cw * last.T_cw.inverse(), cur.t - last.t);
  const Eigen::Vector3d prevRate = haveVelocity ? angularRate(velocity, velocityDt) : stepRate;
  return opt.rate_extrapolation ? Eigen::Vector3d(stepRate + 0.5 * (stepRate - prevRate)) : stepRate;
}

// The map's first keyframe had no angular rate: correct it with this step's (the rate changes
// little in one frame) and move the points it created accordingly.
void Tracker::Impl::backfillFirstKeyFrame(const Eigen::Vector3d& omega) {
  if (backfillKf < 0) return;
  detail::KeyFrame& kf0 = map.keyframes[std::size_t(backfillKf)];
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

// The inliers of the frame-to-frame BA: map points become the frame's matches; temporary points
// are kept as observations for the final BA (their keypoints are not matched again).
TemporaryMatches Tracker::Impl::keepFrameInliers(Frame& cur, const FrameObservations& fo, const PoseOptimizationResult& po) const {
  TemporaryMatches t;
  t.kp.assign(cur.features.size(), 0);
  for (std::size_t i = 0; i < fo.obs.size(); ++i) {
    if (!po.inlier[i]) continue;
    if (fo.point[i] >= 0) {
      cur.points[std::size_t(fo.kp[i])] = fo.point[i];
    } else {
      t.obs.push_back(observation(cur, fo.kp[i], fo.obs[i].X_w));
      t.kp[std::size_t(fo.kp[i])] = 1;
    }
  }
  return t;
}

// ---- Match and optimise: the local map -----------------------------------------------------------

// The points of the local map (the covisible keyframes') projected and matched, then the motion-only
// BA on all matches and the temporary ones. False: too few inliers (cur.T_cw kept).
bool Tracker::Impl::trackLocalMap(Frame& cur, const TemporaryMatches& temporary, FrameResult& res) {
  matchLocalMap(cur, temporary.kp);
  return optimizeWithLocalMap(cur, temporary.obs, res);
}

// The keyframes observing the frame's matched points, most shared points first, then their best
// covisible neighbours while there is room; the first becomes the reference keyframe.
std::vector<int> Tracker::Impl::localKeyFrames(const Frame& f) {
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

// The local map's points not matched yet, visible from cur.T_cw (in front, in the image, within
// their scale range and viewing angle), matched to the keypoints still free.
void Tracker::Impl::matchLocalMap(Frame& cur, const std::vector<char>& kpTemporary) {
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
}

// The final motion-only BA over the frame's map-point matches and `temporaryObs`: the pose, the
// outliers, the points' found counts and the pose covariance (the inverse Hessian).
bool Tracker::Impl::optimizeWithLocalMap(Frame& cur, const std::vector<PoseObservation>& temporaryObs, FrameResult& res) {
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

// The step from the last frame, for the next frame's prediction, and the rate its keypoints used.
void Tracker::Impl::updateMotionModel(const Frame& cur, const Eigen::Vector3d& omega) {
  velocity = cur.T_cw * last.T_cw.inverse();
  velocityDt = cur.t - last.t;
  haveVelocity = true;
  lastOmega = omega;
}

}  // namespace lightnav::vslam
