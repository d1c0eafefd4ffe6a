#include "lightnav/vslam/trajectory.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lightnav/common/error.h"
#include "lightnav/common/text.h"

namespace lightnav::vslam {

std::vector<StampedPose> parseTumTrajectory(const std::string& text, const std::string& source) {
  std::vector<StampedPose> out;
  forEachContentLine(text, [&](int n, const std::string& t) {
    const auto f = splitFields(t);
    double v[8];
    bool ok = f.size() == 8;
    for (std::size_t k = 0; ok && k < 8; ++k) {
      const auto d = parseDouble(f[k]);
      ok = bool(d);
      if (d) v[k] = *d;
    }
    if (!ok) {
      const std::string shown = t.size() > 60 ? t.substr(0, 57) + "..." : t;
      throw Error(source + ":" + std::to_string(n) + ": expected 'timestamp tx ty tz qx qy qz qw', got '" + shown + "'");
    }
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (!(q.norm() > 0.5 && q.norm() < 1.5))
      throw Error(source + ":" + std::to_string(n) + ": quaternion of norm " + formatNumber(q.norm()) + " (expected a unit quaternion)");
    StampedPose p;
    p.t = v[0];
    p.T_wc.linear() = q.normalized().toRotationMatrix();
    p.T_wc.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    out.push_back(p);
  });
  return out;
}

std::string formatTumTrajectory(const std::vector<StampedPose>& poses) {
  std::string out;
  char buf[256];
  for (const auto& p : poses) {
    const Eigen::Quaterniond q(p.T_wc.linear());
    const Eigen::Vector3d t = p.T_wc.translation();
    std::snprintf(buf, sizeof buf, "%.6f %.7f %.7f %.7f %.7f %.7f %.7f %.7f\n", p.t, t.x(), t.y(), t.z(), q.x(), q.y(),
                  q.z(), q.w());
    out += buf;
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> associateByTime(const std::vector<StampedPose>& est,
                                                                 const std::vector<StampedPose>& gt, double maxDt) {
  struct Cand {
    double d;
    std::size_t i, j;
  };
  std::vector<Cand> cands;
  std::vector<double> gts(gt.size());
  for (std::size_t j = 0; j < gt.size(); ++j) gts[j] = gt[j].t;
  const bool sorted = std::is_sorted(gts.begin(), gts.end());
  for (std::size_t i = 0; i < est.size(); ++i) {
    if (sorted) {
      auto lo = std::lower_bound(gts.begin(), gts.end(), est[i].t - maxDt);
      for (auto it = lo; it != gts.end() && *it <= est[i].t + maxDt; ++it)
        cands.push_back({std::abs(*it - est[i].t), i, std::size_t(it - gts.begin())});
    } else {
      for (std::size_t j = 0; j < gt.size(); ++j)
        if (std::abs(gts[j] - est[i].t) <= maxDt) cands.push_back({std::abs(gts[j] - est[i].t), i, j});
    }
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.d < b.d; });
  std::vector<long> estTo(est.size(), -1);
  std::vector<char> gtUsed(gt.size(), 0);
  for (const auto& c : cands)
    if (estTo[c.i] < 0 && !gtUsed[c.j]) estTo[c.i] = long(c.j), gtUsed[c.j] = 1;
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < est.size(); ++i)
    if (estTo[i] >= 0) out.emplace_back(i, std::size_t(estTo[i]));
  return out;
}

Eigen::Isometry3d rigidAlignment(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
  if (a.empty() || a.size() != b.size()) return A;
  Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < a.size(); ++k) ma += a[k], mb += b[k];
  ma /= double(a.size());
  mb /= double(b.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < a.size(); ++k) H += (a[k] - ma) * (b[k] - mb).transpose();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (a.size() >= 3 && H.norm() > 1e-15) {
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    R = svd.matrixV() * D * svd.matrixU().transpose();
  }
  A.linear() = R;
  A.translation() = mb - R * ma;
  return A;
}

namespace {
std::size_t closestIndex(const std::vector<StampedPose>& v, double t) {
  auto it = std::lower_bound(v.begin(), v.end(), t, [](const StampedPose& p, double x) { return p.t < x; });
  if (it == v.end()) return v.size() - 1;
  if (it == v.begin()) return 0;
  const auto prev = it - 1;
  return std::size_t((t - prev->t) <= (it->t - t) ? prev - v.begin() : it - v.begin());
}
double rotationAngle(const Eigen::Matrix3d& R) {
  return std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));
}
}  // namespace

TrajectoryErrors evaluateTrajectory(const std::vector<StampedPose>& est, const std::vector<StampedPose>& gt,
                                    double maxDt, double delta) {
  TrajectoryErrors e;
  const auto pairs = associateByTime(est, gt, maxDt);
  if (pairs.size() < 3)
    throw Error("ground truth: only " + std::to_string(pairs.size()) + " estimated poses have a ground-truth pose within " +
                formatNumber(maxDt * 1000) + " ms (expected at least 3)");
  std::vector<Eigen::Vector3d> a, b;
  for (const auto& [i, j] : pairs) a.push_back(est[i].T_wc.translation()), b.push_back(gt[j].T_wc.translation());
  e.alignment = rigidAlignment(a, b);
  e.associated = pairs.size();
  std::vector<double> err;
  double sum2 = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    err.push_back((e.alignment * a[k] - b[k]).norm());
    e.position_errors.emplace_back(pairs[k].first, err.back());
    sum2 += err.back() * err.back();
    e.ate_mean_m += err.back();
    e.ate_max_m = std::max(e.ate_max_m, err.back());
  }
  e.ate_rmse_m = std::sqrt(sum2 / double(err.size()));
  e.ate_mean_m /= double(err.size());
  std::sort(err.begin(), err.end());
  e.ate_median_m = err.size() % 2 ? err[err.size() / 2] : 0.5 * (err[err.size() / 2 - 1] + err[err.size() / 2]);

  // RPE as evaluate_rpe.py with a fixed delta in seconds.
  double st = 0, sr = 0;
  if (std::is_sorted(est.begin(), est.end(), [](const StampedPose& x, const StampedPose& y) { return x.t < y.t; }) &&
      std::is_sorted(gt.begin(), gt.end(), [](const StampedPose& x, const StampedPose& y) { return x.t < y.t; })) {
    for (std::size_t i = 0; i < est.size(); ++i) {
      const std::size_t j = closestIndex(est, est[i].t + delta);
      if (j == est.size() - 1 || j <= i) continue;
      const std::size_t g0 = closestIndex(gt, est[i].t), g1 = closestIndex(gt, est[j].t);
      if (std::abs(gt[g0].t - est[i].t) > maxDt || std::abs(gt[g1].t - est[j].t) > maxDt) continue;
      const Eigen::Isometry3d dEst = est[i].T_wc.inverse() * est[j].T_wc;
      const Eigen::Isometry3d dGt = gt[g0].T_wc.inverse() * gt[g1].T_wc;
      const Eigen::Isometry3d E = dGt.inverse() * dEst;
      st += E.translation().squaredNorm();
      const double ang = rotationAngle(E.linear()) * 180.0 / 3.14159265358979323846;
      sr += ang * ang;
      ++e.rpe_pairs;
    }
  }
  if (e.rpe_pairs > 0) {
    e.rpe_m_per_s = std::sqrt(st / double(e.rpe_pairs)) / delta;
    e.rpe_deg_per_s = std::sqrt(sr / double(e.rpe_pairs)) / delta;
  } else {
    e.rpe_m_per_s = e.rpe_deg_per_s = std::nan("");
  }
  return e;
}

}  // namespace lightnav::vslam
