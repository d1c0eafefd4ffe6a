#include "map.h"

#include <algorithm>
#include <cmath>

namespace lightnav::vslam::detail {

int MapPoint::observationWeight(const std::vector<KeyFrame>& kfs) const {
  // ORB-SLAM counts an RGB-D (stereo) observation twice.
  int n = 0;
  for (const auto& [kf, idx] : observations)
    n += kfs[std::size_t(kf)].features.keypoints[std::size_t(idx)].u_right >= 0 ? 2 : 1;
  return n;
}

int KeyFrame::trackedPoints(const std::vector<MapPoint>& mps, int minObservations) const {
  int n = 0;
  for (int p : points)
    if (p >= 0 && !mps[std::size_t(p)].bad && int(mps[std::size_t(p)].observations.size()) >= minObservations) ++n;
  return n;
}

void Map::addObservation(int point, int kf, int idx) {
  MapPoint& mp = points[std::size_t(point)];
  for (const auto& o : mp.observations)
    if (o.first == kf) return;
  mp.observations.emplace_back(kf, idx);
  keyframes[std::size_t(kf)].points[std::size_t(idx)] = point;
}

void Map::eraseObservation(int point, int kf) {
  MapPoint& mp = points[std::size_t(point)];
  for (std::size_t k = 0; k < mp.observations.size(); ++k) {
    if (mp.observations[k].first != kf) continue;
    keyframes[std::size_t(kf)].points[std::size_t(mp.observations[k].second)] = -1;
    mp.observations.erase(mp.observations.begin() + long(k));
    break;
  }
  if (mp.observations.empty()) mp.bad = true;
  else if (mp.ref_kf == kf) mp.ref_kf = mp.observations.front().first;
}

void Map::updateNormalAndDepth(int point, double scaleFactor, int levels) {
  MapPoint& mp = points[std::size_t(point)];
  if (mp.bad || mp.observations.empty()) return;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const auto& [kf, idx] : mp.observations) {
    (void)idx;
    const Eigen::Vector3d d = mp.X - keyframes[std::size_t(kf)].center();
    if (d.norm() > 0) n += d.normalized();
  }
  if (n.norm() > 0) mp.normal = n.normalized();
  const KeyFrame& ref = keyframes[std::size_t(mp.ref_kf)];
  int level = 0;
  for (const auto& [kf, idx] : mp.observations)
    if (kf == mp.ref_kf) level = ref.features.keypoints[std::size_t(idx)].level;
  const double dist = (mp.X - ref.center()).norm();
  mp.max_distance = dist * std::pow(scaleFactor, level);
  mp.min_distance = mp.max_distance / std::pow(scaleFactor, levels - 1);
}

void Map::updateDescriptor(int point) {
  MapPoint& mp = points[std::size_t(point)];
  const std::size_t n = mp.observations.size();
  if (n == 0) return;
  std::vector<const Descriptor*> d;
  for (const auto& [kf, idx] : mp.observations) d.push_back(&keyframes[std::size_t(kf)].features.descriptors[std::size_t(idx)]);
  if (n <= 2) {
    mp.descriptor = *d.back();
    return;
  }
  int best = 0, bestMedian = 1 << 30;
  std::vector<int> row(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) row[j] = i == j ? 0 : hammingDistance(*d[i], *d[j]);
    std::nth_element(row.begin(), row.begin() + long((n - 1) / 2), row.end());
    const int med = row[(n - 1) / 2];
    if (med < bestMedian) bestMedian = med, best = int(i);
  }
  mp.descriptor = *d[std::size_t(best)];
}

void Map::updateCovisibility(int kf) {
  KeyFrame& k = keyframes[std::size_t(kf)];
  std::map<int, int> counts;
  for (int p : k.points) {
    if (p < 0 || points[std::size_t(p)].bad) continue;
    for (const auto& o : points[std::size_t(p)].observations)
      if (o.first != kf) ++counts[o.first];
  }
  for (auto& [other, w] : k.covisibility) keyframes[std::size_t(other)].covisibility.erase(kf);
  k.covisibility = counts;
  for (const auto& [other, w] : counts) keyframes[std::size_t(other)].covisibility[kf] = w;
}

std::vector<int> Map::bestCovisible(int kf, std::size_t n) const {
  std::vector<std::pair<int, int>> v;
  for (const auto& [other, w] : keyframes[std::size_t(kf)].covisibility)
    if (!keyframes[std::size_t(other)].bad) v.emplace_back(w, other);
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  std::vector<int> out;
  for (std::size_t i = 0; i < v.size() && i < n; ++i) out.push_back(v[i].second);
  return out;
}

void Map::cullKeyFrame(int kf, int parent) {
  KeyFrame& k = keyframes[std::size_t(kf)];
  for (std::size_t i = 0; i < k.points.size(); ++i)
    if (k.points[i] >= 0) eraseObservation(k.points[i], kf);
  for (const auto& [other, w] : k.covisibility) keyframes[std::size_t(other)].covisibility.erase(kf);
  k.covisibility.clear();
  k.parent = parent;
  k.T_cp = k.T_cw * keyframes[std::size_t(parent)].T_cw.inverse();
  k.bad = true;
  // The memory a keyframe holds is its features; the grid keeps its geometry, empty.
  k.features.keypoints = {};
  k.features.descriptors = {};
  k.features.grid_id = {};
  for (auto& cell : k.features.grid.cells) cell = {};
  k.points = {};
}

Eigen::Isometry3d Map::keyframePose(int kf) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Parents were good when chosen, so the chain ends (a bad keyframe is never made a parent).
  for (int k = kf;; k = keyframes[std::size_t(k)].parent) {
    const KeyFrame& K = keyframes[std::size_t(k)];
    if (!K.bad || K.parent < 0) return T * K.T_cw;
    T = T * K.T_cp;
  }
}

std::vector<int> Map::dropBadPoints() {
  std::vector<int> newId(points.size(), -1);
  std::size_t kept = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (points[p].bad) continue;
    newId[p] = int(kept);
    if (kept != p) points[kept] = std::move(points[p]);
    ++kept;
  }
  points.resize(kept);
  points.shrink_to_fit();
  for (KeyFrame& k : keyframes) renumberPoints(k.points, newId);
  return newId;
}

void renumberPoints(std::vector<int>& ids, const std::vector<int>& newId) {
  for (int& p : ids) p = p >= 0 ? newId[std::size_t(p)] : -1;
}

std::size_t Map::badPoints() const {
  std::size_t n = 0;
  for (const MapPoint& p : points) n += p.bad;
  return n;
}

}  // namespace lightnav::vslam::detail
