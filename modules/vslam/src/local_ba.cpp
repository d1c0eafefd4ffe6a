#include "local_ba.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include "lightnav/vslam/se3.h"

namespace lightnav::vslam::detail {
namespace {

// Up to this many optimised keyframes the reduced camera system is solved dense (every local BA).
constexpr int kDenseMaxPoses = 32;

struct Obs {
  int kf;          // keyframe id
  int pose;        // variable pose index, or -1 (fixed)
  int point;       // variable point index
  int kp;          // keypoint index in the keyframe
  Eigen::Vector2d uv;
  double ur;       // < 0: monocular
  double info;
  bool inlier = true;
};

struct Problem {
  std::vector<Eigen::Isometry3d> poses;      // per variable pose (T_cw)
  std::vector<Eigen::Vector3d> points;       // per variable point
  std::unordered_map<int, Eigen::Isometry3d> fixed;
  std::vector<int> poseKf;                   // keyframe id per variable pose
  std::vector<Obs> obs;
  std::vector<std::vector<int>> pointObs;    // obs indices per point
};

// Residual (3: u, v, u_R or 0) and Jacobians wrt the pose (left perturbation) and the point.
bool residual(const RgbdCamera& cam, const Eigen::Isometry3d& T, const Eigen::Vector3d& X, const Obs& o, Eigen::Vector3d& r,
              Eigen::Matrix<double, 3, 6>* Jp, Eigen::Matrix3d* Jx) {
  const Eigen::Vector3d Xc = T * X;
  if (!(Xc.z() > 1e-6)) return false;
  const Eigen::Vector3d p = projectRgbd(cam, Xc);
  r = Eigen::Vector3d(o.uv.x() - p.x(), o.uv.y() - p.y(), o.ur >= 0 ? depthResidual(cam, o.uv.x(), o.ur, p) : 0.0);
  if (Jp || Jx) {
    Eigen::Matrix3d Jproj = depthResidualJacobian(cam, Xc);
    if (o.ur < 0) Jproj.row(2).setZero();
    if (Jp) {
      Jp->leftCols<3>() = -Jproj;
      Jp->rightCols<3>() = Jproj * skew(Xc);
    }
    if (Jx) *Jx = -Jproj * T.linear();
  }
  return true;
}

// Solves S x = rhs for the symmetric reduced camera system given by its lower 6x6 blocks (a >= b),
// NaN where the factorisation fails. The fill-reducing order is found on the keyframes' block graph
// (one node per keyframe, not six) and S is assembled in that order, upper triangle, straight into
// compressed columns: the scalar ordering's copies of S (the larger part of a full BA's memory
// over a long drive's map) are never made.
Eigen::VectorXd solveBlockSparse(const std::map<std::pair<int, int>, Matrix6d>& blocks, const Eigen::VectorXd& rhs, int nP) {
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;
  Eigen::SparseMatrix<double> pattern(nP, nP);
  {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(blocks.size());
    for (const auto& entry : blocks) t.emplace_back(entry.first.first, entry.first.second, 1.0);
    pattern.setFromTriplets(t.begin(), t.end());
  }
  Permutation inverse;
  Eigen::AMDOrdering<int>()(pattern.selfadjointView<Eigen::Lower>(), inverse);
  const Permutation order = inverse.inverse();  // block b goes to order.indices()[b]
  const auto& to = order.indices();
  // Per new block column: its blocks (new block row, the stored block, whether it is transposed).
  struct Entry {
    int row;
    const Matrix6d* block;
    bool transposed;
  };
  std::vector<std::vector<Entry>> columns(static_cast<std::size_t>(nP));
  for (const auto& [rc, M] : blocks) {
    const int a = to[rc.first], b = to[rc.second];
    if (a <= b) columns[std::size_t(b)].push_back({a, &M, false});  // S'(a, b) = M
    else columns[std::size_t(a)].push_back({b, &M, true});          // S'(b, a) = M'
  }
  const int n = 6 * nP;
  Eigen::SparseMatrix<double> S(n, n);  // upper triangle
  std::vector<int> counts(std::size_t(n), 0);
  for (int bc = 0; bc < nP; ++bc) {
    auto& col = columns[std::size_t(bc)];
    std::sort(col.begin(), col.end(), [](const Entry& x, const Entry& y) { return x.row < y.row; });
    for (int c = 0; c < 6; ++c)
      for (const Entry& e : col) counts[std::size_t(6 * bc + c)] += e.row == bc ? c + 1 : 6;
  }
  S.reserve(counts);
  for (int bc = 0; bc < nP; ++bc)
    for (int c = 0; c < 6; ++c)
      for (const Entry& e : columns[std::size_t(bc)])
        for (int r = 0; r < (e.row == bc ? c + 1 : 6); ++r)
          S.insert(6 * e.row + r, 6 * bc + c) = e.transposed ? (*e.block)(c, r) : (*e.block)(r, c);
  S.makeCompressed();
  columns.clear();
  Eigen::VectorXd permuted(n);
  for (int b = 0; b < nP; ++b) permuted.segment<6>(6 * to[b]) = rhs.segment<6>(6 * b);
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt(S);
  if (ldlt.info() != Eigen::Success) return Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  const Eigen::VectorXd x = ldlt.solve(permuted);
  Eigen::VectorXd out(n);
  for (int b = 0; b < nP; ++b) out.segment<6>(6 * b) = x.segment<6>(6 * to[b]);
  return out;
}

}  // namespace

void bundleAdjust(Map& map, const std::vector<int>& variable, const std::set<int>& fixedSet, const std::vector<int>& ptIds,
                  const RgbdCamera& cam, const std::vector<double>& invSigma2, const LocalBaOptions& opt, LocalBaReport& rep) {
  Problem pb;
  std::unordered_map<int, int> poseIndex;
  for (int k : variable) {
    poseIndex[k] = int(pb.poses.size());
    pb.poses.push_back(map.keyframes[std::size_t(k)].T_cw);
    pb.poseKf.push_back(k);
  }
  for (int k : fixedSet) pb.fixed[k] = map.keyframes[std::size_t(k)].T_cw;
  pb.pointObs.resize(ptIds.size());
  for (std::size_t j = 0; j < ptIds.size(); ++j) {
    const MapPoint& mp = map.points[std::size_t(ptIds[j])];
    pb.points.push_back(mp.X);
    for (const auto& [k, idx] : mp.observations) {
      if (!poseIndex.count(k) && !fixedSet.count(k)) continue;
      const Keypoint& kp = map.keyframes[std::size_t(k)].features.keypoints[std::size_t(idx)];
      Obs o;
      o.kf = k;
      const auto it = poseIndex.find(k);
      o.pose = it == poseIndex.end() ? -1 : it->second;
      o.point = int(j);
      o.kp = idx;
      o.uv = {kp.ux, kp.uy};
      o.ur = kp.u_right;
      o.info = invSigma2[std::size_t(kp.level)];
      pb.pointObs[j].push_back(int(pb.obs.size()));
      pb.obs.push_back(o);
    }
  }
  rep.keyframes = int(pb.poses.size());
  rep.fixed_keyframes = int(fixedSet.size());
  rep.points = int(pb.points.size());
  rep.observations = int(pb.obs.size());
  const int nP = int(pb.poses.size());

  const auto poseOf = [&](const Obs& o, const std::vector<Eigen::Isometry3d>& poses) -> const Eigen::Isometry3d& {
    return o.pose >= 0 ? poses[std::size_t(o.pose)] : pb.fixed.at(o.kf);
  };
  const auto bound = [&](const Obs& o) { return o.ur >= 0 ? opt.chi2_stereo : opt.chi2_mono; };
  const auto robust = [&](double chi2, double d2) { return chi2 <= d2 ? chi2 : 2 * std::sqrt(chi2 * d2) - d2; };
  const auto totalCost = [&](const std::vector<Eigen::Isometry3d>& poses, const std::vector<Eigen::Vector3d>& pts) {
    double c = 0;
    Eigen::Vector3d r;
    for (const Obs& o : pb.obs) {
      if (!o.inlier) continue;
      if (!residual(cam, poseOf(o, poses), pts[std::size_t(o.point)], o, r, nullptr, nullptr)) {
        c += 1e3;
        continue;
      }
      c += robust(r.squaredNorm() * o.info, bound(o));
    }
    return c;
  };

  if (nP > 0 && !pb.obs.empty()) {
    rep.chi2_before = totalCost(pb.poses, pb.points);
    for (int pass = 0; pass < 2; ++pass) {
      double lambda = 1e-4;
      double cost = totalCost(pb.poses, pb.points);
      for (int it = 0; it < opt.iterations; ++it) {
        // Normal equations in blocks.
        std::vector<Matrix6d> Hpp(std::size_t(nP), Matrix6d::Zero());
        std::vector<Vector6d> gp(std::size_t(nP), Vector6d::Zero());
        std::vector<Eigen::Matrix3d> Hll(pb.points.size(), Eigen::Matrix3d::Zero());
        std::vector<Eigen::Vector3d> gl(pb.points.size(), Eigen::Vector3d::Zero());
        std::vector<Eigen::Matrix<double, 6, 3>> W(pb.obs.size(), Eigen::Matrix<double, 6, 3>::Zero());
        Eigen::Vector3d r;
        Eigen::Matrix<double, 3, 6> Jp;
        Eigen::Matrix3d Jx;
        for (std::size_t i = 0; i < pb.obs.size(); ++i) {
          const Obs& o = pb.obs[i];
          if (!o.inlier) continue;
          if (!residual(cam, poseOf(o, pb.poses), pb.points[std::size_t(o.point)], o, r, &Jp, &Jx)) continue;
          const double chi2 = r.squaredNorm() * o.info, d2 = bound(o);
          const double w = o.info * (chi2 <= d2 ? 1.0 : std::sqrt(d2 / chi2));
          // Gauss-Newton on |r(x) + J dx|^2 with J = d r / dx.
          Hll[std::size_t(o.point)].noalias() += w * Jx.transpose() * Jx;
          gl[std::size_t(o.point)].noalias() += w * Jx.transpose() * r;
          if (o.pose >= 0) {
            Hpp[std::size_t(o.pose)].noalias() += w * Jp.transpose() * Jp;
            gp[std::size_t(o.pose)].noalias() += w * Jp.transpose() * r;
            W[i].noalias() = w * Jp.transpose() * Jx;
          }
        }
        bool improved = false;
        for (int tries = 0; tries < 5 && !improved; ++tries) {
          // Schur complement on the points. The reduced camera system is dense for a local BA's few
          // keyframes; for many (the full BA) only the blocks of keyframes sharing points are
          // filled, so it is assembled and factorised sparse.
          const bool dense = nP <= kDenseMaxPoses;
          Eigen::MatrixXd S;
          std::map<std::pair<int, int>, Matrix6d> blocks;  // sparse: (row, col) block -> value
          if (dense) S = Eigen::MatrixXd::Zero(6 * nP, 6 * nP);
          Eigen::VectorXd rhs = Eigen::VectorXd::Zero(6 * nP);
          for (int a = 0; a < nP; ++a) {
            Matrix6d H = Hpp[std::size_t(a)];
            H.diagonal() += lambda * H.diagonal().cwiseMax(1e-6);
            if (dense) S.block<6, 6>(6 * a, 6 * a) = H;
            else blocks[{a, a}] = H;
            rhs.segment<6>(6 * a) = -gp[std::size_t(a)];
          }
          std::vector<Eigen::Matrix3d> Vinv(pb.points.size());
          for (std::size_t j = 0; j < pb.points.size(); ++j) {
            Eigen::Matrix3d V = Hll[j];
            V.diagonal() += lambda * V.diagonal().cwiseMax(1e-6);
            V.diagonal().array() += 1e-9;
            Vinv[j] = V.inverse();
            const auto& ol = pb.pointObs[j];
            for (int ia : ol) {
              const Obs& oa = pb.obs[std::size_t(ia)];
              if (!oa.inlier || oa.pose < 0) continue;
              const Eigen::Matrix<double, 6, 3> WV = W[std::size_t(ia)] * Vinv[j];
              rhs.segment<6>(6 * oa.pose) -= WV * (-gl[j]);
              for (int ib : ol) {
                const Obs& ob = pb.obs[std::size_t(ib)];
                if (!ob.inlier || ob.pose < 0) continue;
                if (dense) {
                  S.block<6, 6>(6 * oa.pose, 6 * ob.pose).noalias() -= WV * W[std::size_t(ib)].transpose();
                } else if (oa.pose >= ob.pose) {  // lower triangle only
                  auto it = blocks.try_emplace({oa.pose, ob.pose}, Matrix6d::Zero()).first;
                  it->second.noalias() -= WV * W[std::size_t(ib)].transpose();
                }
              }
            }
          }
          Eigen::VectorXd dp;
          if (dense) {
            dp = S.ldlt().solve(rhs);
          } else {
            dp = solveBlockSparse(blocks, rhs, nP);
          }
          if (!dp.allFinite()) {
            lambda *= 10;
            continue;
          }
          std::vector<Eigen::Isometry3d> np = pb.poses;
          std::vector<Eigen::Vector3d> nx = pb.points;
          for (int a = 0; a < nP; ++a) np[std::size_t(a)] = normalized(expSE3(dp.segment<6>(6 * a)) * pb.poses[std::size_t(a)]);
          for (std::size_t j = 0; j < pb.points.size(); ++j) {
            Eigen::Vector3d b = -gl[j];
            for (int ia : pb.pointObs[j]) {
              const Obs& oa = pb.obs[std::size_t(ia)];
              if (oa.inlier && oa.pose >= 0) b -= W[std::size_t(ia)].transpose() * dp.segment<6>(6 * oa.pose);
            }
            nx[j] += Vinv[j] * b;
          }
          const double c = totalCost(np, nx);
          if (c < cost) {
            improved = true;
            const double gain = cost - c;
            pb.poses.swap(np);
            pb.points.swap(nx);
            cost = c;
            lambda = std::max(1e-8, lambda * 0.3);
            if (gain < 1e-6 * cost) it = opt.iterations;
          } else {
            lambda *= 10;
          }
        }
        if (!improved) break;
      }
      if (pass == 0) {
        rep.chi2_first_pass = totalCost(pb.poses, pb.points);
        // Outliers: out of the chi^2 bound or behind the camera; they leave the second pass.
        Eigen::Vector3d r;
        for (Obs& o : pb.obs) {
          const bool ok = residual(cam, poseOf(o, pb.poses), pb.points[std::size_t(o.point)], o, r, nullptr, nullptr);
          o.inlier = ok && r.squaredNorm() * o.info <= bound(o);
        }
      }
    }
    rep.chi2_after = totalCost(pb.poses, pb.points);
  }

  // Write back: poses, points; erase outlier observations.
  for (int a = 0; a < nP; ++a) map.keyframes[std::size_t(pb.poseKf[std::size_t(a)])].T_cw = pb.poses[std::size_t(a)];
  for (std::size_t j = 0; j < ptIds.size(); ++j) map.points[std::size_t(ptIds[j])].X = pb.points[j];
  for (const Obs& o : pb.obs) {
    if (o.inlier) continue;
    map.eraseObservation(ptIds[std::size_t(o.point)], o.kf);
    ++rep.outliers_removed;
  }
}

LocalBaReport localBundleAdjustment(Map& map, int kfId, const RgbdCamera& cam, const std::vector<double>& invSigma2,
                                    double scaleFactor, int levels, const LocalBaOptions& opt) {
  LocalBaReport rep;
  std::vector<int> local = {kfId};
  for (int k : map.bestCovisible(kfId, std::size_t(std::max(0, opt.max_keyframes - 1)))) local.push_back(k);
  std::set<int> localSet(local.begin(), local.end());

  // Points: those of the local keyframes; seen by >= 2 keyframes -> optimised, else moved (eq. 5).
  std::vector<int> ptIds, followers;
  std::set<int> seen;
  for (int k : local)
    for (int p : map.keyframes[std::size_t(k)].points) {
      if (p < 0 || map.points[std::size_t(p)].bad || !seen.insert(p).second) continue;
      (map.points[std::size_t(p)].observations.size() >= 2 ? ptIds : followers).push_back(p);
    }
  std::sort(ptIds.begin(), ptIds.end());
  std::sort(followers.begin(), followers.end());

  // Fixed keyframes: other observers of the optimised points; the gauge: keyframe 0 of the map and,
  // if nothing else is fixed, the oldest local keyframe.
  std::set<int> fixedSet;
  for (int p : ptIds)
    for (const auto& o : map.points[std::size_t(p)].observations)
      if (!localSet.count(o.first) && !map.keyframes[std::size_t(o.first)].bad) fixedSet.insert(o.first);
  std::sort(local.begin(), local.end());
  if (localSet.count(0)) {
    fixedSet.insert(0);
  } else if (fixedSet.empty()) {
    fixedSet.insert(local.front());
  }
  std::vector<int> variable;
  for (int k : local)
    if (!fixedSet.count(k)) variable.push_back(k);
  std::vector<Eigen::Isometry3d> oldPose(map.keyframes.size());
  for (int k : local) oldPose[std::size_t(k)] = map.keyframes[std::size_t(k)].T_cw;
  bundleAdjust(map, variable, fixedSet, ptIds, cam, invSigma2, opt, rep);

  // Eq. 5 for the points that were not optimised: X' = T_wr_corrected (T_rw X).
  for (int p : followers) {
    MapPoint& mp = map.points[std::size_t(p)];
    if (mp.bad || !localSet.count(mp.ref_kf)) continue;
    const KeyFrame& ref = map.keyframes[std::size_t(mp.ref_kf)];
    mp.X = ref.T_cw.inverse() * (oldPose[std::size_t(mp.ref_kf)] * mp.X);
    ++rep.moved_with_reference;
  }
  for (int p : ptIds)
    if (!map.points[std::size_t(p)].bad) map.updateNormalAndDepth(p, scaleFactor, levels);
  for (int k : local) map.updateCovisibility(k);
  return rep;
}

}  // namespace lightnav::vslam::detail
