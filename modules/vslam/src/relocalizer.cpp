#include "relocalizer.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "lightnav/common/random.h"
#include "lightnav/vslam/matching.h"
#include "lightnav/vslam/pose_optimizer.h"

namespace lightnav::vslam::detail {
namespace {

// RMS distance of the points from their least-squares plane (the smallest principal axis's spread).
double planeSpread(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) cov += (p - mean) * (p - mean).transpose();
  cov /= double(points.size());
  return std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov, Eigen::EigenvaluesOnly).eigenvalues()(0)));
}

// Bitwise majority of descriptors (ties: 0).
Descriptor majority(const std::vector<const Descriptor*>& ds) {
  Descriptor out{};
  int counts[256] = {};
  for (const Descriptor* d : ds)
    for (int b = 0; b < 256; ++b) counts[b] += ((*d)[std::size_t(b >> 3)] >> (b & 7)) & 1;
  for (int b = 0; b < 256; ++b)
    if (2 * counts[b] > int(ds.size())) out[std::size_t(b >> 3)] |= std::uint8_t(1u << (b & 7));
  return out;
}

}  // namespace

Relocalizer::Relocalizer(const RgbdCamera& camera, const TrackerOptions& options, const std::vector<double>& levelInvSigma2)
    : cam_(camera), opt_(options), invSigma2_(levelInvSigma2) {}

int Relocalizer::wordOf(const Descriptor& d) const {
  int best = 0, bestD = 1 << 30;
  for (std::size_t w = 0; w < ix_.words.size(); ++w) {
    const int h = hammingDistance(d, ix_.words[w]);
    if (h < bestD) bestD = h, best = int(w);
  }
  return best;
}

Relocalizer::Bag Relocalizer::bagOf(const FeatureSet& f) const {
  std::unordered_map<int, double> tf;
  for (const Descriptor& d : f.descriptors) {
    const int w = wordOf(d);
    tf[w] += ix_.idf[std::size_t(w)];
  }
  Bag b;
  double sum = 0;
  for (const auto& [w, v] : tf) b.words.emplace_back(w, v), sum += v;
  std::sort(b.words.begin(), b.words.end());
  if (sum > 0)
    for (auto& [w, v] : b.words) v /= sum;
  return b;
}

void Relocalizer::build(const Map& map) {
  // Vocabulary: k-majority over the good points' descriptors, seeded with evenly strided ones.
  // Trained on at most kTrain of them, evenly strided (the words are then used for all).
  constexpr std::size_t kTrain = 20000;
  std::vector<const Descriptor*> all, data;
  for (const MapPoint& p : map.points)
    if (!p.bad) all.push_back(&p.descriptor);
  for (std::size_t i = 0, n = std::min(all.size(), kTrain); i < n; ++i) data.push_back(all[i * all.size() / n]);
  ix_ = RelocIndex();
  ix_.vocabulary = opt_.reloc.vocabulary;
  if (data.empty()) return;
  const std::size_t K = std::min<std::size_t>(std::size_t(opt_.reloc.vocabulary), data.size());
  for (std::size_t k = 0; k < K; ++k) ix_.words.push_back(*data[k * data.size() / K]);
  std::vector<int> assign(data.size(), -1);
  for (int it = 0; it < 6; ++it) {
    bool changed = false;
    for (std::size_t i = 0; i < data.size(); ++i) {
      const int w = wordOf(*data[i]);
      changed = changed || w != assign[i];
      assign[i] = w;
    }
    if (!changed) break;
    std::vector<std::vector<const Descriptor*>> members(K);
    for (std::size_t i = 0; i < data.size(); ++i) members[std::size_t(assign[i])].push_back(data[i]);
    for (std::size_t k = 0; k < K; ++k)
      if (!members[k].empty()) ix_.words[k] = majority(members[k]);
  }
  // idf over the keyframes' keypoints.
  std::vector<int> kfWordCount(K, 0);
  std::vector<std::vector<int>> kfWords(map.keyframes.size());
  for (const KeyFrame& k : map.keyframes) {
    if (k.bad) continue;
    std::vector<char> has(K, 0);
    for (const Descriptor& d : k.features.descriptors) has[std::size_t(wordOf(d))] = 1;
    for (std::size_t w = 0; w < K; ++w)
      if (has[w]) ++kfWordCount[w];
  }
  std::size_t kept = 0;
  for (const KeyFrame& k : map.keyframes) kept += !k.bad;
  const double nKf = double(std::max<std::size_t>(1, kept));
  ix_.idf.assign(K, 0);
  for (std::size_t w = 0; w < K; ++w) ix_.idf[w] = std::log(nKf / double(std::max(1, kfWordCount[w])));
  ix_.inverted.assign(K, {});
  for (const KeyFrame& k : map.keyframes) addKeyFrame(map, k.id);
}

void Relocalizer::addKeyFrame(const Map& map, int kf) {
  if (ix_.words.empty() || kf < 0 || std::size_t(kf) >= map.keyframes.size() || map.keyframes[std::size_t(kf)].bad) return;
  for (const auto& [w, v] : bagOf(map.keyframes[std::size_t(kf)].features).words) ix_.inverted[std::size_t(w)].emplace_back(kf, v);
}

void Relocalizer::removeKeyFrame(const Map& map, int kf) {
  if (ix_.words.empty() || kf < 0 || std::size_t(kf) >= map.keyframes.size()) return;
  for (const auto& [w, v] : bagOf(map.keyframes[std::size_t(kf)].features).words) {
    (void)v;
    auto& list = ix_.inverted[std::size_t(w)];
    list.erase(std::remove_if(list.begin(), list.end(), [kf](const auto& e) { return e.first == kf; }), list.end());
  }
}

std::vector<int> Relocalizer::candidates(const FeatureSet& query, std::size_t n) const {
  if (ix_.words.empty()) return {};
  const Bag q = bagOf(query);
  // DBoW2's L1 score over the common words: sum |q| + |k| - |q - k|, halved.
  std::unordered_map<int, double> score;
  for (const auto& [w, qv] : q.words)
    for (const auto& [kf, kv] : ix_.inverted[std::size_t(w)]) score[kf] += qv + kv - std::abs(qv - kv);
  std::vector<std::pair<double, int>> v;
  for (const auto& [kf, s] : score) v.emplace_back(s * 0.5, kf);
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  std::vector<int> out;
  for (std::size_t i = 0; i < v.size() && i < n; ++i) out.push_back(v[i].second);
  return out;
}

RelocResult Relocalizer::relocalize(const Map& map, const FeatureSet& query, std::uint64_t seed, const RgbdInput& frame) const {
  RelocResult best;
  Random rng(seed);
  for (int kf : candidates(query, std::size_t(opt_.reloc.candidates))) {
    ++best.candidates_tried;
    RelocResult r = verify(map, query, kf, std::numeric_limits<int>::max(), opt_.reloc.min_inliers, rng);
    if (!r.ok) continue;
    if (opt_.reloc.max_see_through < 1.0 && seeThrough(map, r.T_cw, frame).share() > opt_.reloc.max_see_through) continue;
    r.candidates_tried = best.candidates_tried;
    return r;  // the first candidate that passes (candidates come best first)
  }
  return best;
}

SeeThroughCount Relocalizer::seeThrough(const Map& map, const Eigen::Isometry3d& T_cw, const RgbdInput& frame) const {
  // A reading "beyond" the point: farther than 0.1 m + 10 % of its depth. The share covers the
  // floor seen at a grazing angle, where half a degree of pose error moves a point's projection onto
  // readings 20-50 % farther (measured at right poses of the paper room: at most 2 % of the points
  // then seen through; at the table-grid aliases 12-14 %, 2.5-3 m beyond). The readings within
  // kWindow px count (any of them at or before the point clears it): a corner on a silhouette
  // projects next to the background it was seen against.
  constexpr int kWindow = 2;
  const auto margin = [](double z) { return 0.1 + 0.1 * z; };
  const ExtractorOptions& eo = opt_.extractor;
  SeeThroughCount n;
  for (const MapPoint& mp : map.points) {
    if (mp.bad) continue;
    const Eigen::Vector3d Xc = T_cw * mp.X;
    if (!(Xc.z() >= eo.min_depth && Xc.z() <= eo.max_depth)) continue;
    Eigen::Vector2d uv = projectPinhole(cam_, Xc);
    if (cam_.hasDistortion()) uv = cam_.distort(uv);
    const int c = int(std::lround(uv.x())), r = int(std::lround(uv.y()));
    if (c < kWindow || r < kWindow || c >= frame.width - kWindow || r >= frame.height - kWindow) continue;
    bool reading = false, cleared = false;
    for (int dr = -kWindow; dr <= kWindow && !cleared; ++dr)
      for (int dc = -kWindow; dc <= kWindow && !cleared; ++dc) {
        const double d = depthAt(frame, cam_.depth_factor, c + dc, r + dr, eo);
        if (d <= 0) continue;
        reading = true;
        cleared = d <= Xc.z() + margin(Xc.z());
      }
    if (!reading) continue;
    ++n.checked;
    n.seen_through += !cleared;
  }
  return n;
}

RelocResult Relocalizer::verify(const Map& map, const FeatureSet& query, int kf, int newestGroupKeyframe, int minInliers,
                                Random& rng) const {
  RelocResult best;
  const RelocalizationOptions& ro = opt_.reloc;
  const auto observation = [&](int kp, const Eigen::Vector3d& X) {
    const Keypoint& k = query.keypoints[std::size_t(kp)];
    PoseObservation o;
    o.X_w = X;
    o.uv = {k.ux, k.uy};
    o.u_right = k.u_right;
    o.inv_sigma2 = invSigma2_[std::size_t(k.level)];
    return o;
  };
  // The candidate group's points.
  std::vector<int> group = {kf};
  for (int k : map.bestCovisible(kf, std::size_t(ro.covisible)))
    if (k <= newestGroupKeyframe) group.push_back(k);
  std::vector<int> pts;
  std::vector<char> inGroup(map.points.size(), 0);
  for (int k : group)
    for (int p : map.keyframes[std::size_t(k)].points)
      if (p >= 0 && !map.points[std::size_t(p)].bad && !inGroup[std::size_t(p)]) inGroup[std::size_t(p)] = 1, pts.push_back(p);
  if (int(pts.size()) < ro.min_inliers) return best;
  // Brute-force matches query -> points, ratio test, one query feature per point (the closest).
  std::vector<int> matchOfPoint(map.points.size(), -1), distOfPoint(map.points.size(), 1 << 30);
  for (std::size_t i = 0; i < query.size(); ++i) {
    int b1 = 1 << 30, b2 = 1 << 30, bp = -1;
    for (int p : pts) {
      const int h = hammingDistance(query.descriptors[i], map.points[std::size_t(p)].descriptor);
      if (h < b1) b2 = b1, b1 = h, bp = p;
      else if (h < b2) b2 = h;
    }
    if (bp < 0 || b1 > ro.max_distance || double(b1) >= ro.ratio * double(b2)) continue;
    if (b1 < distOfPoint[std::size_t(bp)]) distOfPoint[std::size_t(bp)] = b1, matchOfPoint[std::size_t(bp)] = int(i);
  }
  std::vector<std::pair<int, int>> m;  // (query keypoint, point)
  for (int p : pts)
    if (matchOfPoint[std::size_t(p)] >= 0) m.emplace_back(matchOfPoint[std::size_t(p)], p);
  if (int(m.size()) < ro.min_inliers / 2) return best;
  // 3D-3D RANSAC on the matches whose query keypoint has a depth.
  std::vector<int> withDepth;
  std::vector<Eigen::Vector3d> Pc(m.size());
  for (std::size_t j = 0; j < m.size(); ++j) {
    const Keypoint& k = query.keypoints[std::size_t(m[j].first)];
    if (k.depth > 0) Pc[j] = backProject(cam_, k.ux, k.uy, k.depth), withDepth.push_back(int(j));
  }
  if (withDepth.size() < 3) return best;
  const auto inliersOf = [&](const Eigen::Isometry3d& T, std::vector<char>* flags) {
    int n = 0;
    for (std::size_t j = 0; j < m.size(); ++j) {
      const Keypoint& k = query.keypoints[std::size_t(m[j].first)];
      const Eigen::Vector3d Xc = T * map.points[std::size_t(m[j].second)].X;
      bool in = false;
      if (Xc.z() > 0.05) {
        const Eigen::Vector3d p = projectRgbd(cam_, Xc);
        const double du = k.ux - p.x(), dv = k.uy - p.y(), dr = k.u_right >= 0 ? depthResidual(cam_, k.ux, k.u_right, p) : 0.0;
        const double chi2 = (du * du + dv * dv + dr * dr) * invSigma2_[std::size_t(k.level)];
        in = chi2 < (k.u_right >= 0 ? opt_.pose.chi2_stereo : opt_.pose.chi2_mono);
      }
      if (flags) (*flags)[j] = in;
      n += in;
    }
    return n;
  };
  Eigen::Isometry3d bestT = Eigen::Isometry3d::Identity();
  int bestN = 0;
  int iterations = ro.ransac_iterations;
  for (int it = 0; it < iterations; ++it) {
    int s[3];
    s[0] = withDepth[std::size_t(rng.nextU64() % withDepth.size())];
    s[1] = withDepth[std::size_t(rng.nextU64() % withDepth.size())];
    s[2] = withDepth[std::size_t(rng.nextU64() % withDepth.size())];
    if (s[0] == s[1] || s[1] == s[2] || s[0] == s[2]) continue;
    Eigen::Matrix3d A, B;  // columns: world points, camera points
    for (int c = 0; c < 3; ++c) A.col(c) = map.points[std::size_t(m[std::size_t(s[c])].second)].X, B.col(c) = Pc[std::size_t(s[c])];
    // Degenerate (nearly collinear or inconsistent) samples: distances must agree.
    bool ok = true;
    for (int a = 0; a < 3 && ok; ++a) {
      const int b = (a + 1) % 3;
      const double dw = (A.col(a) - A.col(b)).norm(), dc = (B.col(a) - B.col(b)).norm();
      ok = dw > 0.05 && std::abs(dw - dc) < 0.05 + 0.05 * dw;
    }
    if (!ok) continue;
    const Eigen::Matrix4d U = Eigen::umeyama(A, B, false);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.matrix() = U;
    const int n = inliersOf(T, nullptr);
    if (n > bestN) {
      bestN = n, bestT = T;
      // Adaptive stop at 99% confidence of one all-inlier sample.
      const double w = double(n) / double(m.size());
      const double need = std::log(0.01) / std::log(std::max(1e-12, 1.0 - w * w * w));
      iterations = std::min(iterations, int(std::ceil(need)) + it + 1);
    }
  }
  if (bestN < ro.min_inliers / 2) return best;
  // Motion-only BA on all matches from the RANSAC pose.
  std::vector<PoseObservation> obs;
  for (const auto& [kp, p] : m) obs.push_back(observation(kp, map.points[std::size_t(p)].X));
  PoseOptimizationResult po = optimizePose(cam_, obs, bestT, opt_.pose);
  if (po.inliers < ro.min_inliers / 2) return best;
  // More matches by projection of the group's points, then the BA again.
  std::vector<int> pointOfKp(query.size(), -1);
  std::vector<char> taken(query.size(), 0);
  std::vector<char> used(map.points.size(), 0);
  for (std::size_t j = 0; j < m.size(); ++j)
    if (po.inlier[j]) pointOfKp[std::size_t(m[j].first)] = m[j].second, taken[std::size_t(m[j].first)] = 1, used[std::size_t(m[j].second)] = 1;
  const Eigen::Vector3d Ow = po.T_cw.inverse().translation();
  std::vector<MatchSource> src;
  std::vector<int> srcPoint;
  for (int p : pts) {
    if (used[std::size_t(p)]) continue;
    const MapPoint& mp = map.points[std::size_t(p)];
    const Eigen::Vector3d Xc = po.T_cw * mp.X;
    if (!(Xc.z() > 0.05)) continue;
    const Eigen::Vector2d uv = projectPinhole(cam_, Xc);
    if (uv.x() < query.grid.min_x || uv.x() >= query.grid.max_x || uv.y() < query.grid.min_y || uv.y() >= query.grid.max_y) continue;
    const double dist = (mp.X - Ow).norm();
    if (dist < 0.8 * mp.min_distance || dist > 1.2 * mp.max_distance) continue;
    MatchSource s;
    s.predicted = uv;
    s.level = mp.predictedLevel(dist, opt_.extractor);
    s.descriptor = mp.descriptor;
    src.push_back(s);
    srcPoint.push_back(p);
  }
  MatchOptions mo = opt_.map_match;
  mo.radius = 2 * opt_.map_match.radius;
  for (const Match& mt : matchByProjection(src, query, mo, &taken)) pointOfKp[std::size_t(mt.feature)] = srcPoint[std::size_t(mt.source)];
  obs.clear();
  std::vector<int> obsKp;
  for (std::size_t i = 0; i < query.size(); ++i)
    if (pointOfKp[i] >= 0) obs.push_back(observation(int(i), map.points[std::size_t(pointOfKp[i])].X)), obsKp.push_back(int(i));
  po = optimizePose(cam_, obs, po.T_cw, opt_.pose);
  if (po.inliers < minInliers) return best;
  std::vector<Eigen::Vector3d> inlierPoints;
  for (std::size_t j = 0; j < obs.size(); ++j)
    if (po.inlier[j]) inlierPoints.push_back(obs[j].X_w);
  if (planeSpread(inlierPoints) < ro.min_spread) return best;
  best.ok = true;
  best.T_cw = po.T_cw;
  best.keyframe = kf;
  best.inliers = po.inliers;
  best.points.assign(query.size(), -1);
  for (std::size_t j = 0; j < obs.size(); ++j)
    if (po.inlier[j]) best.points[std::size_t(obsKp[j])] = pointOfKp[std::size_t(obsKp[j])];
  return best;
}

}  // namespace lightnav::vslam::detail
