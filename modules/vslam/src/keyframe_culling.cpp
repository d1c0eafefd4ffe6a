#include "keyframe_culling.h"

namespace lightnav::vslam::detail {

bool redundantKeyFrame(const Map& map, int kf, const KeyFrameCullingOptions& options) {
  const KeyFrame& K = map.keyframes[std::size_t(kf)];
  if (K.bad) return false;
  int close = 0, redundant = 0;
  for (std::size_t i = 0; i < K.points.size(); ++i) {
    const int p = K.points[i];
    if (p < 0 || map.points[std::size_t(p)].bad) continue;
    const Keypoint& key = K.features.keypoints[i];
    if (!(key.depth > 0) || key.depth > options.close_depth) continue;
    ++close;
    const MapPoint& mp = map.points[std::size_t(p)];
    if (int(mp.observations.size()) <= options.observers) continue;  // itself and fewer others
    int seen = 0;
    for (const auto& [other, idx] : mp.observations) {
      if (other == kf) continue;
      // A finer or equal scale elsewhere (one level of slack, ORB-SLAM's): that view resolves the
      // point at least as well as this one.
      if (map.keyframes[std::size_t(other)].features.keypoints[std::size_t(idx)].level <= key.level + 1 && ++seen >= options.observers)
        break;
    }
    redundant += seen >= options.observers;
  }
  return close > 0 && redundant > options.redundancy * close;
}

}  // namespace lightnav::vslam::detail
