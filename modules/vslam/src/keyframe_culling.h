#pragma once
// Keyframe culling (ORB-SLAM's KeyFrameCulling): which keyframes the map can do without.
#include "map.h"

namespace lightnav::vslam::detail {

struct KeyFrameCullingOptions {
  double redundancy = 0.9;  // share of the close points that must be seen elsewhere, in [0, 1]
  int observers = 3;        // other keyframes that must see such a point, at the same or a finer scale
  double close_depth = 3.0; // (m) the points counted: keypoints with depth in (0, close_depth]
};

// Keyframe `kf` is redundant: more than `redundancy` of its close points are each observed by at
// least `observers` other keyframes at a pyramid level at most one above the keyframe's own. A
// keyframe without close points is never redundant (nothing shows that others cover its view).
bool redundantKeyFrame(const Map& map, int kf, const KeyFrameCullingOptions& options);

}  // namespace lightnav::vslam::detail
