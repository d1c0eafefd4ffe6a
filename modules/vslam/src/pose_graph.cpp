#include "lightnav/vslam/pose_graph.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>

#include "lightnav/vslam/se3.h"

namespace lightnav::vslam {
namespace {

bool valid(const PoseGraphEdge& e, std::size_t n) {
  return e.i >= 0 && e.j >= 0 && e.i != e.j && std::size_t(e.i) < n && std::size_t(e.j) < n;
}

}  // namespace

// With E = T_ij^-1 T_i T_j^-1 and r = log(E): perturbing T_i gives T_ij^-1 exp(a) T_i T_j^-1 =
// exp(Ad(T_ij^-1) a) E, perturbing T_j gives E exp(-b) = exp(-Ad(E) b) E, and
// log(exp(d) E) = r + J_l(r)^-1 d to first order.
Vector6d poseGraphResidual(const PoseGraphEdge& e, const Eigen::Isometry3d& Ti, const Eigen::Isometry3d& Tj, Matrix6d* J_i,
                           Matrix6d* J_j) {
  const Eigen::Isometry3d Tji = e.T_ij.inverse();
  const Eigen::Isometry3d E = Tji * Ti * Tj.inverse();
  const Vector6d r = logSE3(E);
  if (J_i || J_j) {
    const Matrix6d Jl = leftJacobianSE3Inverse(r);
    if (J_i) *J_i = Jl * adjointSE3(Tji);
    if (J_j) *J_j = -Jl * adjointSE3(E);
  }
  return r;
}

double poseGraphCost(const std::vector<Eigen::Isometry3d>& poses, const std::vector<PoseGraphEdge>& edges) {
  double c = 0;
  for (const PoseGraphEdge& e : edges)
    if (valid(e, poses.size())) c += e.weight * poseGraphResidual(e, poses[std::size_t(e.i)], poses[std::size_t(e.j)]).squaredNorm();
  return c;
}

PoseGraphReport optimizePoseGraph(std::vector<Eigen::Isometry3d>& poses, const std::vector<PoseGraphEdge>& edges,
                                  const std::vector<char>& fixed, const PoseGraphOptions& options) {
  PoseGraphReport rep;
  const std::size_t n = poses.size();
  // Unknown block per free pose.
  std::vector<int> slot(n, -1);
  int unknowns = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (!(k < fixed.size() && fixed[k])) slot[k] = unknowns++;
  double cost = poseGraphCost(poses, edges);
  rep.cost_before = rep.cost_after = cost;
  if (unknowns == 0) return rep;
  const int dim = 6 * unknowns;
  double lambda = 1e-4;
  for (int it = 0; it < options.iterations; ++it) {
    ++rep.iterations;
    std::vector<Eigen::Triplet<double>> triplets;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(dim);
    for (const PoseGraphEdge& e : edges) {
      if (!valid(e, n)) continue;
      const Eigen::Isometry3d &Ti = poses[std::size_t(e.i)], &Tj = poses[std::size_t(e.j)];
      Matrix6d J[2];
      const Vector6d r = poseGraphResidual(e, Ti, Tj, &J[0], &J[1]);
      const int s[2] = {slot[std::size_t(e.i)], slot[std::size_t(e.j)]};
      for (int a = 0; a < 2; ++a) {
        if (s[a] < 0) continue;
        b.segment<6>(6 * s[a]) -= e.weight * J[a].transpose() * r;
        for (int c = 0; c < 2; ++c) {
          if (s[c] < 0) continue;
          const Matrix6d H = e.weight * J[a].transpose() * J[c];
          for (int u = 0; u < 6; ++u)
            for (int v = 0; v < 6; ++v) triplets.emplace_back(6 * s[a] + u, 6 * s[c] + v, H(u, v));
        }
      }
    }
    Eigen::SparseMatrix<double> H(dim, dim);
    H.setFromTriplets(triplets.begin(), triplets.end());  // sums duplicates
    // Levenberg-Marquardt: damp the diagonal, accept a step only if it lowers the cost.
    bool accepted = false;
    while (!accepted && lambda < 1e8) {
      Eigen::SparseMatrix<double> A = H;
      for (int k = 0; k < dim; ++k) A.coeffRef(k, k) += lambda * (1.0 + H.coeff(k, k));
      const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
      if (solver.info() != Eigen::Success) {
        lambda *= 10;
        continue;
      }
      const Eigen::VectorXd dx = solver.solve(b);
      std::vector<Eigen::Isometry3d> trial = poses;
      for (std::size_t k = 0; k < n; ++k)
        if (slot[k] >= 0) trial[k] = normalized(expSE3(dx.segment<6>(6 * slot[k])) * poses[k]);
      const double trialCost = poseGraphCost(trial, edges);
      if (trialCost < cost) {
        const double gain = (cost - trialCost) / std::max(cost, 1e-300);
        poses.swap(trial);
        cost = trialCost;
        lambda = std::max(1e-8, lambda / 10);
        accepted = true;
        if (gain < options.tolerance) it = options.iterations;  // converged
      } else {
        lambda *= 10;
      }
    }
    if (!accepted) break;  // no descent at any damping: at a minimum
  }
  rep.cost_after = cost;
  return rep;
}

}  // namespace lightnav::vslam
