// The tracker's keyframe decision and what a new keyframe sets off (tracker_impl.h): new map points
// from depth, local BA, map-point culling and the loop step; a new map's first keyframe.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "lightnav/common/geometry.h"
#include "lightnav/common/stopwatch.h"
#include "keyframe_culling.h"
#include "local_ba.h"
#include "tracker_impl.h"

namespace lightnav::vslam {

using detail::Frame;
using detail::KeyFrame;
using detail::MapPoint;

// ORB-SLAM's rule: enough frames since the last keyframe (or tracking getting weak), and fewer
// tracked points than a share of the reference keyframe's, or too few of the close points tracked;
// or the view turned keyframe_max_angle_deg from the last keyframe's.
bool Tracker::Impl::needKeyFrame(const Frame& f, int inliers) const {
  const int nKfs = int(map.keyframes.size());
  const int minObs = nKfs <= 2 ? std::min(2, opt.keyframe_min_observations) : opt.keyframe_min_observations;
  int refMatches = 0;
  if (refKf >= 0)
    for (int p : map.keyframes[std::size_t(refKf)].points)
      if (p >= 0 && !map.points[std::size_t(p)].bad && weight(map.points[std::size_t(p)]) >= minObs) ++refMatches;
  int trackedClose = 0, untrackedClose = 0, untracked = 0;
  for (std::size_t i = 0; i < f.features.size(); ++i) {
    const float z = f.features.keypoints[i].depth;
    if (!(z > 0)) continue;
    const bool tracked = f.points[i] >= 0 && !f.outlier[i];
    untracked += !tracked;
    if (!(z < opt.close_depth)) continue;
    if (tracked) ++trackedClose;
    else ++untrackedClose;
  }
  const bool needClose = trackedClose < opt.keyframe_close_tracked && untrackedClose > opt.keyframe_close_untracked;
  // A view of far surfaces: few points tracked at all while features with depth go unused.
  const bool starved = inliers < opt.keyframe_min_tracked && untracked > opt.keyframe_min_tracked;
  // The view turned away from the last keyframe's.
  bool turned = false;
  if (opt.keyframe_max_angle_deg > 0 && lastKf >= 0) {
    const Eigen::Vector3d axis = f.T_cw.linear().row(2).transpose(), kfAxis = map.keyframePose(lastKf).linear().row(2).transpose();
    turned = axis.dot(kfAxis) < std::cos(deg2rad(opt.keyframe_max_angle_deg));
  }
  const double ratio = nKfs < 2 ? 0.4 : opt.keyframe_ratio;
  const long since = f.id - lastKfFrame;
  const bool c1a = since >= opt.keyframe_max_frames;
  const bool c1b = since >= opt.keyframe_min_frames;
  const bool c1c = inliers < 0.25 * refMatches || needClose || starved || turned;
  const bool c2 = (inliers < ratio * refMatches || needClose || starved || turned) && inliers > 15;
  return (c1a || c1b || c1c) && c2;
}

// Keyframe from `cur`, then (as configured) local BA around it, map-point culling and the loop step.
void Tracker::Impl::insertKeyFrame(Frame& cur, FrameResult& res) {
  const int kf = createKeyFrame(cur, false);
  res.keyframe = true;
  if (opt.local_ba) localBundleAdjustment(cur, kf);
  if (opt.map_point_culling) cullMapPoints(kf);
  if (opt.keyframe_culling) cullKeyFrames(cur, kf);
  if (opt.compact_points) dropBadPoints(cur);
  if (opt.loop.enabled) closeLoop(cur, kf, res);
}

// Keyframe from frame f (its inlier matches become observations) plus new points from depth.
int Tracker::Impl::createKeyFrame(Frame& f, bool allDepthPoints) {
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
  lastKf = id;
  refKf = id;
  stats.keyframes = map.keyframes.size();
  return id;
}

// Local BA over keyframe kf, its covisible keyframes and their points (eq. 8-9).
void Tracker::Impl::localBundleAdjustment(Frame& cur, int kf) {
  const auto b0 = std::chrono::steady_clock::now();
  detail::LocalBaOptions lo;
  lo.max_keyframes = opt.local_ba_keyframes;
  lo.iterations = opt.local_ba_iterations;
  lo.chi2_mono = opt.pose.chi2_mono;
  lo.chi2_stereo = opt.pose.chi2_stereo;
  // What the BA may move, to put back if it diverges: the keyframes' poses and the points.
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(map.keyframes.size());
  for (const KeyFrame& k : map.keyframes) poses.push_back(k.T_cw);
  std::vector<Eigen::Vector3d> points;
  points.reserve(map.points.size());
  for (const MapPoint& p : map.points) points.push_back(p.X);
  detail::localBundleAdjustment(map, kf, cam, invSigma2, opt.extractor.scale, opt.extractor.levels, lo);
  // A local BA refines by millimetres; one that moves the new keyframe farther than a frame's
  // plausible jump (max_jump_rate over one 30 Hz frame) has diverged on a weak configuration (few
  // points, most of them far): its result is dropped.
  if (fartherThanMotion(map.keyframes[std::size_t(kf)].T_cw, poses[std::size_t(kf)], 1.0 / 30.0)) {
    for (std::size_t k = 0; k < poses.size(); ++k) map.keyframes[k].T_cw = poses[k];
    for (std::size_t i = 0; i < points.size(); ++i) map.points[i].X = points[i];
    ++stats.local_ba_dropped;
  }
  stats.local_ba_ms_total += msSince(b0);
  ++stats.local_ba_runs;
  // The frame is the keyframe: it takes the corrected pose (the motion model keeps its step).
  cur.T_cw = map.keyframes[std::size_t(kf)].T_cw;
  unlinkBadPoints(cur);
}

// Recent points found in too few of the frames that should have seen them, or observed by too few
// keyframes once two keyframes old, are dropped; points three keyframes old are no longer checked.
void Tracker::Impl::cullMapPoints(int currentKf) {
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

void Tracker::Impl::cullKeyFrames(Frame& f, int currentKf) {
  detail::KeyFrameCullingOptions co;
  co.redundancy = opt.keyframe_culling_redundancy;
  co.observers = opt.keyframe_culling_observers;
  co.close_depth = opt.close_depth;
  // Kept whatever their points: the map's first keyframe (the gauge; the one the rolling-shutter
  // backfill corrects). The new keyframe, the tracker's reference, is not among its covisible ones.
  std::vector<int> candidates;
  for (const auto& [other, shared] : map.keyframes[std::size_t(currentKf)].covisibility)
    if (other != 0 && other != backfillKf) candidates.push_back(other);
  const std::size_t before = stats.keyframes_culled;
  for (int k : candidates) {
    if (map.keyframes[std::size_t(k)].bad || !detail::redundantKeyFrame(map, k, co)) continue;
    const std::vector<int> best = map.bestCovisible(k, 1);
    if (reloc) reloc->removeKeyFrame(map, k);
    map.cullKeyFrame(k, best.empty() ? currentKf : best.front());
    ++stats.keyframes_culled;
  }
  if (stats.keyframes_culled > before) unlinkBadPoints(f);
}

void Tracker::Impl::unlinkBadPoints(Frame& f) const {
  for (int& p : f.points)
    if (p >= 0 && map.points[std::size_t(p)].bad) p = -1;
}

void Tracker::Impl::dropBadPoints(Frame& f) {
  // Amortised: a pass over the points when their number has doubled since the good ones were counted.
  if (map.points.size() < 2 * std::max<std::size_t>(goodPointsAtDrop, 1000)) return;
  const std::size_t bad = map.badPoints();
  goodPointsAtDrop = map.points.size() - bad;
  if (bad < goodPointsAtDrop) return;
  const std::vector<int> newId = map.dropBadPoints();
  stats.bad_points_dropped += bad;
  detail::renumberPoints(f.points, newId);
  detail::renumberPoints(last.points, newId);
  detail::renumberPoints(recentPoints, newId);
  recentPoints.erase(std::remove(recentPoints.begin(), recentPoints.end(), -1), recentPoints.end());
  loopCloser.remapPoints(newId);
}

// The loop step for keyframe kf, made from frame f (docs/tracker.md "Loop closing"). After a
// correction the frame takes its keyframe's new pose and points (fused duplicates replaced); the
// motion model, a relative step, stays valid.
void Tracker::Impl::closeLoop(Frame& f, int kf, FrameResult& res) {
  if (!hasAtlas && map.keyframes.size() >= indexBuildAt) {
    if (!reloc) reloc = std::make_unique<detail::Relocalizer>(cam, opt, invSigma2);
    reloc->build(map);
    indexBuildAt = 2 * map.keyframes.size();
  }
  if (!reloc || !reloc->built()) return;
  const auto t0 = std::chrono::steady_clock::now();
  const detail::LoopReport r = loopCloser.process(map, kf, *reloc, detail::mix(seed ^ detail::mix(std::uint64_t(kf) + 0x4C4F4F50ull)));
  stats.loops_detected += r.detected;
  res.loop_detected = r.detected;
  if (r.detected) {
    res.loop_keyframe = r.match;
    res.loop_correction_m = r.correction_m;
    res.loop_correction_deg = r.correction_deg;
  }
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
  }
  stats.loop_ms_total += msSince(t0);
}

// A new map with `f` as its first keyframe at pose T.
void Tracker::Impl::startMap(Frame& f, const Eigen::Isometry3d& T) {
  map.clear();
  recentPoints.clear();
  goodPointsAtDrop = 0;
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

}  // namespace lightnav::vslam
