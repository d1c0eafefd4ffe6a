#include "loop_closing.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "lightnav/common/random.h"
#include "lightnav/vslam/pose_graph.h"
#include "lightnav/vslam/se3.h"
#include "full_ba.h"

namespace lightnav::vslam::detail {
namespace {

constexpr double kDegPerRad = 57.29577951308232;
// Below these a correction is within the geometric check's noise: fuse, do not move the map.
constexpr double kNegligibleMetres = 0.01, kNegligibleDeg = 0.3;
// The revisit pass's candidates: cameras this near and looking this much alike (m, rad).
constexpr double kRevisitMaxDistance = 2.0, kRevisitMaxAngle = 0.7;

double angleDeg(const Eigen::Isometry3d& T) { return Eigen::AngleAxisd(T.linear()).angle() * kDegPerRad; }
bool negligible(const Eigen::Isometry3d& G) { return G.translation().norm() < kNegligibleMetres && angleDeg(G) < kNegligibleDeg; }

}  // namespace

LoopCloser::LoopCloser(const RgbdCamera& camera, const TrackerOptions& options, const std::vector<double>& levelInvSigma2)
    : cam_(camera), opt_(options), invSigma2_(levelInvSigma2) {}

std::optional<LoopCloser::Detection> LoopCloser::detect(const Map& map, int kf, const Relocalizer& database,
                                                         std::uint64_t seed) const {
  const LoopClosingOptions& lo = opt_.loop;
  const KeyFrame& K = map.keyframes[std::size_t(kf)];
  const int newestOld = kf - lo.min_gap;
  if (newestOld < 0) return std::nullopt;
  // Ranked keyframes; enough of them that the covisible and recent ones can be skipped.
  const std::size_t asked = std::size_t(lo.candidates) + K.covisibility.size() + std::size_t(lo.min_gap);
  Random rng(seed);
  int tried = 0;
  for (int c : database.candidates(K.features, asked)) {
    if (tried >= lo.candidates) break;
    if (c > newestOld || map.keyframes[std::size_t(c)].bad || K.covisibility.count(c)) continue;
    ++tried;
    RelocResult r = database.verify(map, K.features, c, newestOld, lo.min_inliers, rng);
    if (!r.ok) continue;
    Detection d = detection(K, std::move(r));
    if (plausible(map, d)) return d;
  }
  return std::nullopt;
}

bool LoopCloser::plausible(const Map& map, const Detection& d) const {
  // The camera's path between the two keyframes, along the chain of keyframes in between.
  double path = 0;
  const KeyFrame* last = nullptr;
  for (int k = d.loop.keyframe; k <= d.keyframe; ++k) {
    const KeyFrame& K = map.keyframes[std::size_t(k)];
    if (K.bad) continue;
    if (last) path += (K.T_cw.inverse().translation() - last->T_cw.inverse().translation()).norm();
    last = &K;
  }
  const LoopClosingOptions& lo = opt_.loop;
  return d.correction.translation().norm() <= lo.max_correction + lo.max_drift_rate * path &&
         angleDeg(d.correction) <= lo.max_correction_deg + lo.max_drift_rate_deg * path;
}

LoopCloser::Detection LoopCloser::detection(const KeyFrame& K, RelocResult loop) {
  Detection d;
  d.keyframe = K.id;
  d.correction = loop.T_cw.inverse() * K.T_cw;
  d.loop = std::move(loop);
  return d;
}

std::vector<int> LoopCloser::revisitCandidates(const Map& map, const KeyFrame& K) const {
  const Eigen::Isometry3d Kwc = K.T_cw.inverse();
  std::vector<std::pair<double, int>> near;
  for (const KeyFrame& c : map.keyframes) {
    if (c.bad || c.id > K.id - opt_.loop.min_gap || K.covisibility.count(c.id)) continue;
    const Eigen::Isometry3d Cwc = c.T_cw.inverse();
    const double d = (Cwc.translation() - Kwc.translation()).norm();
    const double cosAngle = Cwc.linear().col(2).dot(Kwc.linear().col(2));
    if (d < kRevisitMaxDistance && cosAngle > std::cos(kRevisitMaxAngle)) near.emplace_back(d + (1 - cosAngle), c.id);
  }
  std::sort(near.begin(), near.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < near.size() && int(i) < opt_.loop.candidates; ++i) out.push_back(near[i].second);
  return out;
}

bool LoopCloser::agree(const Detection& a, const Detection& b) const {
  const Eigen::Isometry3d D = a.correction.inverse() * b.correction;
  return D.translation().norm() <= opt_.loop.consistency_distance && angleDeg(D) <= opt_.loop.consistency_angle_deg;
}

void LoopCloser::remapPoints(const std::vector<int>& newId) {
  if (previous_) renumberPoints(previous_->loop.points, newId);
}

std::pair<double, double> LoopCloser::correct(Map& map, const std::vector<Detection>& loops) const {
  const LoopClosingOptions& lo = opt_.loop;
  const std::size_t n = map.keyframes.size();
  std::vector<Eigen::Isometry3d> poses(n);
  std::vector<char> fixed(n, 1);
  for (std::size_t k = 0; k < n; ++k) poses[k] = map.keyframes[k].T_cw;
  std::vector<PoseGraphEdge> edges;
  int previous = -1;
  for (const KeyFrame& k : map.keyframes) {
    if (k.bad) continue;
    if (previous < 0) {  // the origin: the gauge
      previous = k.id;
      continue;
    }
    fixed[std::size_t(k.id)] = 0;
    const auto relative = [&](int other) { return poses[std::size_t(k.id)] * poses[std::size_t(other)].inverse(); };
    edges.push_back({k.id, previous, relative(previous), 1.0});
    for (const auto& [other, shared] : k.covisibility)
      if (other < k.id && other != previous && shared >= lo.edge_min_shared && !map.keyframes[std::size_t(other)].bad)
        edges.push_back({k.id, other, relative(other), 1.0});
    previous = k.id;
  }
  for (const Detection& d : loops)
    edges.push_back({d.keyframe, d.loop.keyframe, d.loop.T_cw * poses[std::size_t(d.loop.keyframe)].inverse(), lo.loop_edge_weight});
  PoseGraphOptions po;
  po.iterations = lo.pose_graph_iterations;
  const std::vector<Eigen::Isometry3d> old = poses;
  const PoseGraphReport rep = optimizePoseGraph(poses, edges, fixed, po);
  for (std::size_t k = 0; k < n; ++k) map.keyframes[k].T_cw = poses[k];
  // Eq. 5 with unit scale: X' = T_rw'^-1 T_rw X, r the point's reference keyframe.
  for (MapPoint& mp : map.points) {
    if (mp.bad || mp.ref_kf < 0) continue;
    const std::size_t r = std::size_t(mp.ref_kf);
    mp.X = poses[r].inverse() * (old[r] * mp.X);
  }
  return {rep.cost_before, rep.cost_after};
}

int LoopCloser::fuse(Map& map, const Detection& d) const {
  int fused = 0;
  const int kf = d.keyframe;
  const std::vector<int>& matched = d.loop.points;  // old point per keypoint of kf
  for (std::size_t i = 0; i < matched.size(); ++i) {
    const int q = matched[i];
    if (q < 0 || map.points[std::size_t(q)].bad) continue;
    const int p = map.keyframes[std::size_t(kf)].points[i];
    if (p == q) continue;
    if (p >= 0) {  // the duplicate: its observers now see the old point
      const auto observers = map.points[std::size_t(p)].observations;
      for (const auto& [k, idx] : observers) {
        map.eraseObservation(p, k);
        bool seen = false;
        for (const auto& o : map.points[std::size_t(q)].observations) seen = seen || o.first == k;
        if (!seen) map.addObservation(q, k, idx);
      }
      map.points[std::size_t(p)].bad = true;
    } else {
      bool seen = false;
      for (const auto& o : map.points[std::size_t(q)].observations) seen = seen || o.first == kf;
      if (seen) continue;
      map.addObservation(q, kf, int(i));
    }
    map.updateNormalAndDepth(q, opt_.extractor.scale, opt_.extractor.levels);
    map.updateDescriptor(q);
    ++fused;
  }
  return fused;
}

int LoopCloser::fuseAll(Map& map, const std::vector<Detection>& loops) const {
  int fused = 0;
  for (const Detection& d : loops) fused += fuse(map, d);
  for (const KeyFrame& k : map.keyframes)
    if (!k.bad) map.updateCovisibility(k.id);
  return fused;
}

RevisitReport LoopCloser::closeRevisits(Map& map, const Relocalizer& check, std::uint64_t seed) const {
  RevisitReport rep;
  std::vector<Detection> found;
  const LoopClosingOptions& lo = opt_.loop;
  for (const KeyFrame& K : map.keyframes) {
    if (K.bad) continue;
    ++rep.keyframes_checked;
    Random rng(seed + std::uint64_t(K.id));
    for (int c : revisitCandidates(map, K)) {
      RelocResult r = check.verify(map, K.features, c, K.id - lo.min_gap, lo.min_inliers, rng);
      if (!r.ok) continue;
      Detection d = detection(K, std::move(r));
      if (!plausible(map, d)) continue;
      found.push_back(std::move(d));
      break;
    }
  }
  rep.detections = int(found.size());
  // A false match rarely repeats with the same correction at the next keyframes (as in process()).
  std::vector<Detection> confirmed;
  for (std::size_t i = 0; i < found.size(); ++i)
    for (std::size_t j = 0; j < found.size(); ++j)
      if (j != i && std::abs(found[i].keyframe - found[j].keyframe) <= opt_.loop.consistency_window && agree(found[i], found[j])) {
        confirmed.push_back(found[i]);
        break;
      }
  rep.confirmed = int(confirmed.size());
  if (confirmed.empty()) return rep;
  if (!std::all_of(confirmed.begin(), confirmed.end(), [](const Detection& d) { return negligible(d.correction); })) {
    std::tie(rep.graph_cost_before, rep.graph_cost_after) = correct(map, confirmed);
    rep.corrected = true;
  }
  rep.fused = fuseAll(map, confirmed);
  return rep;
}

LoopReport LoopCloser::process(Map& map, int kf, const Relocalizer& database, std::uint64_t seed) {
  LoopReport rep;
  rep.keyframe = kf;
  if (previous_ && kf - previous_->keyframe > opt_.loop.consistency_window) previous_.reset();
  std::optional<Detection> d = detect(map, kf, database, seed);
  if (!d) return rep;
  rep.detected = true;
  rep.match = d->loop.keyframe;
  rep.inliers = d->loop.inliers;
  rep.correction_m = d->correction.translation().norm();
  rep.correction_deg = angleDeg(d->correction);
  if (!previous_ || !agree(*previous_, *d)) {
    previous_ = std::move(d);
    return rep;
  }
  std::vector<Detection> loops = {*previous_, *d};
  previous_.reset();
  if (!negligible(loops.back().correction)) {
    std::tie(rep.graph_cost_before, rep.graph_cost_after) = correct(map, loops);
    rep.closed = true;
  }
  rep.fused = fuseAll(map, loops);
  if (rep.closed && opt_.loop.full_ba) {
    LocalBaOptions bo;
    bo.iterations = opt_.local_ba_iterations;
    bo.chi2_mono = opt_.pose.chi2_mono;
    bo.chi2_stereo = opt_.pose.chi2_stereo;
    fullBundleAdjustment(map, cam_, invSigma2_, opt_.extractor.scale, opt_.extractor.levels, bo);
  }
  return rep;
}

}  // namespace lightnav::vslam::detail
