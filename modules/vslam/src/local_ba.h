#pragma once
// Local bundle adjustment (paper eq. 8-9), internal: the keyframes K_L (a new keyframe and its best
// covisible ones) and the points P_L they observe are optimised together; the other keyframes K_F
// that observe P_L contribute their observations with their poses fixed. Own sparse Gauss-Newton
// (Levenberg-Marquardt) with the Schur complement on the points (3x3 blocks), the reduced camera
// system dense (6|K_L| unknowns). Points seen by a single keyframe do not constrain any pose (an
// RGB-D observation fixes the point alone); they are not optimised but moved with their reference
// keyframe's correction afterwards (eq. 5: CorP = corS_wr (S_rw P), unit scale).
#include <set>
#include <vector>

#include "lightnav/vslam/camera.h"
#include "map.h"

namespace lightnav::vslam::detail {

struct LocalBaOptions {
  int max_keyframes = 10;
  int iterations = 5;         // before and again after removing outliers
  double chi2_mono = 5.991, chi2_stereo = 7.815;
};

struct LocalBaReport {
  int keyframes = 0, fixed_keyframes = 0, points = 0, observations = 0;
  int moved_with_reference = 0;   // single-observation points moved by eq. 5
  int outliers_removed = 0;
  // Robust (Huber) cost of all observations before, after the first pass (the same observations),
  // and of the inliers after the second pass.
  double chi2_before = 0, chi2_first_pass = 0, chi2_after = 0;
};

// The solver shared by the local and the full BA: optimises the poses of the keyframes `variable`
// (ids, ascending) and the points `points` (ids, ascending; each with >= 2 observations) over their
// observations by `variable` and `fixed` keyframes (the latter's poses held); one pass of
// `iterations` Levenberg-Marquardt steps, outliers (chi^2 bound or behind the camera) dropped, a
// second pass. Writes the poses and points back and erases the outlier observations; normals,
// distances and covisibility are the caller's to update. Fills `report`'s counts and costs.
void bundleAdjust(Map& map, const std::vector<int>& variable, const std::set<int>& fixed, const std::vector<int>& points,
                  const RgbdCamera& camera, const std::vector<double>& levelInvSigma2, const LocalBaOptions& options,
                  LocalBaReport& report);

LocalBaReport localBundleAdjustment(Map& map, int keyframe, const RgbdCamera& camera,
                                    const std::vector<double>& levelInvSigma2, double scaleFactor, int levels,
                                    const LocalBaOptions& options);

}  // namespace lightnav::vslam::detail
