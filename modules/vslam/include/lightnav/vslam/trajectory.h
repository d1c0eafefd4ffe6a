#pragma once
// Trajectories in the TUM RGB-D format and their evaluation by the TUM benchmark's conventions
// (Sturm et al., IROS 2012, tools associate.py / evaluate_ate.py / evaluate_rpe.py):
// - association: each estimated stamp with the nearest ground-truth stamp, at most `max_dt` apart
//   (one-to-one, closest pairs first);
// - ATE: RMSE of the position differences after the least-squares rigid alignment (Horn's method,
//   rotation and translation, no scale) of the associated estimated to ground-truth positions;
// - RPE per second: for every associated estimate i and the one j nearest to t_i + delta (delta 1 s),
//   E = (G_i^-1 G_j)^-1 (P_i^-1 P_j); RMSE of |trans(E)| / delta (m/s) and of angle(E) / delta (deg/s).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace lightnav::vslam {

// A camera pose in the world at a time: X_w = T_wc X_c.
struct StampedPose {
  double t = 0;
  Eigen::Isometry3d T_wc = Eigen::Isometry3d::Identity();
};

// Parses "timestamp tx ty tz qx qy qz qw" lines ('#' comments and blank lines skipped; spaces, tabs
// or commas between fields). Throws lightnav::Error "SOURCE:LINE: ..." on a malformed line.
std::vector<StampedPose> parseTumTrajectory(const std::string& text, const std::string& source);
// The TUM text of a trajectory (timestamps with 6 decimals, positions and quaternions with 7).
std::string formatTumTrajectory(const std::vector<StampedPose>& poses);

// Index pairs (estimate, ground truth) by nearest timestamp within max_dt, one-to-one, in the
// estimate's order.
std::vector<std::pair<std::size_t, std::size_t>> associateByTime(const std::vector<StampedPose>& estimate,
                                                                 const std::vector<StampedPose>& truth,
                                                                 double max_dt = 0.02);

// The rigid transform A minimising sum |A a_i - b_i|^2 (Horn / Umeyama without scale).
// Needs at least 3 non-collinear points; fewer give the translation-only fit.
Eigen::Isometry3d rigidAlignment(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

struct TrajectoryErrors {
  std::size_t associated = 0;        // estimate/truth pairs used for the ATE
  double ate_rmse_m = 0, ate_mean_m = 0, ate_median_m = 0, ate_max_m = 0;
  std::size_t rpe_pairs = 0;
  double rpe_m_per_s = 0, rpe_deg_per_s = 0;  // RMSE over the pairs; NaN if there are none
  Eigen::Isometry3d alignment = Eigen::Isometry3d::Identity();  // estimate frame -> truth frame
  std::vector<std::pair<std::size_t, double>> position_errors;  // (estimate index, |A p - g| m) per pair
};

// Throws lightnav::Error if fewer than 3 estimates associate with the ground truth.
TrajectoryErrors evaluateTrajectory(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& truth,
                                    double max_dt = 0.02, double rpe_delta = 1.0);

// A top-view PNG (bytes) of the estimate (aligned into the truth frame with `alignment`) and the
// ground truth, both projected on the truth frame's x-y plane; without ground truth, the estimate on
// its first camera's x-z plane (camera z forward, seen from above). Metre scale bar and legend.
std::string trajectoryPlotPng(const std::vector<StampedPose>& estimate, const std::vector<StampedPose>& truth,
                              const Eigen::Isometry3d& alignment, const std::string& title);

}  // namespace lightnav::vslam
