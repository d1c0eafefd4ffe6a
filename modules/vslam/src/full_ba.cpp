#include "full_ba.h"

#include <cmath>

namespace lightnav::vslam::detail {

LocalBaReport fullBundleAdjustment(Map& map, const RgbdCamera& cam, const std::vector<double>& invSigma2, double scaleFactor,
                                   int levels, const LocalBaOptions& opt, int* originOut) {
  LocalBaReport rep;
  int origin = -1;
  std::vector<int> variable;
  for (const KeyFrame& k : map.keyframes) {
    if (k.bad) continue;
    if (origin < 0) origin = k.id;
    else variable.push_back(k.id);
  }
  if (originOut) *originOut = origin;
  if (origin < 0) return rep;
  std::vector<int> ptIds, followers;
  for (std::size_t p = 0; p < map.points.size(); ++p) {
    const MapPoint& mp = map.points[p];
    if (mp.bad) continue;
    (mp.observations.size() >= 2 ? ptIds : followers).push_back(int(p));
  }
  std::vector<Eigen::Isometry3d> oldPose(map.keyframes.size());
  for (const KeyFrame& k : map.keyframes) oldPose[std::size_t(k.id)] = k.T_cw;
  bundleAdjust(map, variable, {origin}, ptIds, cam, invSigma2, opt, rep);
  for (int p : followers) {  // eq. 5: X' = T_wr_corrected (T_rw X)
    MapPoint& mp = map.points[std::size_t(p)];
    if (mp.bad || mp.ref_kf < 0) continue;
    mp.X = map.keyframes[std::size_t(mp.ref_kf)].T_cw.inverse() * (oldPose[std::size_t(mp.ref_kf)] * mp.X);
    ++rep.moved_with_reference;
  }
  for (int p : ptIds)
    if (!map.points[std::size_t(p)].bad) map.updateNormalAndDepth(p, scaleFactor, levels);
  for (const KeyFrame& k : map.keyframes)
    if (!k.bad) map.updateCovisibility(k.id);
  return rep;
}

double reprojectionCost(const Map& map, const RgbdCamera& cam, const std::vector<double>& invSigma2, const LocalBaOptions& opt) {
  double c = 0;
  for (const MapPoint& mp : map.points) {
    if (mp.bad) continue;
    for (const auto& [kf, idx] : mp.observations) {
      const KeyFrame& k = map.keyframes[std::size_t(kf)];
      const Keypoint& kp = k.features.keypoints[std::size_t(idx)];
      const Eigen::Vector3d Xc = k.T_cw * mp.X;
      if (!(Xc.z() > 1e-6)) {
        c += 1e3;  // as the solver counts a point behind the camera
        continue;
      }
      const Eigen::Vector3d p = projectRgbd(cam, Xc);
      const double ru = kp.ux - p.x(), rv = kp.uy - p.y(), rr = kp.u_right >= 0 ? depthResidual(cam, kp.ux, kp.u_right, p) : 0.0;
      const double chi2 = (ru * ru + rv * rv + rr * rr) * invSigma2[std::size_t(kp.level)];
      const double d2 = kp.u_right >= 0 ? opt.chi2_stereo : opt.chi2_mono;
      c += chi2 <= d2 ? chi2 : 2 * std::sqrt(chi2 * d2) - d2;
    }
  }
  return c;
}

}  // namespace lightnav::vslam::detail
