#pragma once
// Local bundle adjustment (paper eq. 8-9), internal: the keyframes K_L (a new keyframe and its best
// covisible ones) and the points P_L they observe are optimised together; the other keyframes K_F
// that observe P_L contribute their observations with their poses fixed. Own sparse Gauss-Newton
// (Levenberg-Marquardt) with the Schur complement on the points (3x3 blocks), the reduced camera
// system dense (6|K_L| unknowns). Points seen by a single keyframe do not constrain any pose (an
// RGB-D observation fixes the point alone); they are not optimised but moved with their reference
// keyframe's correction afterwards (eq. 5: CorP = corS_wr (S_rw P), unit scale).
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
  double chi2_before = 0, chi2_after = 0;
};

LocalBaReport localBundleAdjustment(Map& map, int keyframe, const RgbdCamera& camera,
                                    const std::vector<double>& levelInvSigma2, double scaleFactor, int levels,
                                    const LocalBaOptions& options);

}  // namespace lightnav::vslam::detail
