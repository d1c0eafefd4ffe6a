#pragma once
// Full bundle adjustment (internal; docs/tracker.md "Atlas and relocalisation"): every keyframe of the
// map and every point seen by at least two keyframes, optimised together with the same solver as the
// local BA (local_ba.h, bundleAdjust); the map's origin keyframe (the first good one) is held fixed as
// the gauge, as the paper and ORB-SLAM do. Points seen by one keyframe move with it (eq. 5).
#include <vector>

#include "lightnav/vslam/camera.h"
#include "local_ba.h"
#include "map.h"

namespace lightnav::vslam::detail {

// Returns the report; `origin` receives the id of the fixed keyframe (-1 for an empty map).
LocalBaReport fullBundleAdjustment(Map& map, const RgbdCamera& camera, const std::vector<double>& levelInvSigma2,
                                   double scaleFactor, int levels, const LocalBaOptions& options, int* origin = nullptr);

// The robust (Huber, chi^2 bounds of `options`) reprojection cost of every observation of every good
// point: what the BA minimises.
double reprojectionCost(const Map& map, const RgbdCamera& camera, const std::vector<double>& levelInvSigma2,
                        const LocalBaOptions& options);

}  // namespace lightnav::vslam::detail
