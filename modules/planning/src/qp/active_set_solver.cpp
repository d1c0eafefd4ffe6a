#include "lightnav/planning/qp/active_set_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>

namespace lightnav::planning {
namespace {

// Constraints in Goldfarb-Idnani form  n_i' z >= e_i.
struct Constraints {
  Eigen::MatrixXd N;  // n x k, one column per constraint
  Eigen::VectorXd e;  // k
};

Constraints toGreaterEqualForm(const QpProblem& p) {
  int k = p.m;
  for (int j = 0; j < p.n; ++j) k += std::isfinite(p.lower[j]) + std::isfinite(p.upper[j]);
  Constraints c{Eigen::MatrixXd::Zero(p.n, k), Eigen::VectorXd::Zero(k)};
  int col = 0;
  for (int r = 0; r < p.m; ++r, ++col) {  // a'z <= b  <=>  -a'z >= -b
    for (int j = 0; j < p.n; ++j) c.N(j, col) = -p.A[r * p.n + j];
    c.e(col) = -p.b[r];
  }
  for (int j = 0; j < p.n; ++j) {
    if (std::isfinite(p.lower[j])) {
      c.N(j, col) = 1.0;
      c.e(col++) = p.lower[j];
    }
    if (std::isfinite(p.upper[j])) {
      c.N(j, col) = -1.0;
      c.e(col++) = -p.upper[j];
    }
  }
  return c;
}

}  // namespace

QpSolution ActiveSetQpSolver::solve(const QpProblem& p) {
  QpSolution sol;
  const int n = p.n;
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> G(p.G.data(), n, n);
  const Eigen::Map<const Eigen::VectorXd> c(p.c.data(), n);
  const Eigen::LLT<Eigen::MatrixXd> llt(G);
  if (llt.info() != Eigen::Success) {
    sol.detail = "G is not positive definite";
    return sol;
  }
  const Eigen::MatrixXd Ginv = llt.solve(Eigen::MatrixXd::Identity(n, n));
  const Constraints cons = toGreaterEqualForm(p);
  const int k = int(cons.e.size());

  Eigen::VectorXd z = -Ginv * c;    // unconstrained minimum
  std::vector<int> active;          // indices of active constraints
  std::vector<double> u;            // their multipliers (>= 0)
  const double tol = 1e-11;
  const int maxIter = 10 * (k + n) + 20;

  for (int iter = 0; iter < maxIter; ++iter) {
    sol.iterations = iter;
    // Step 1: the most violated constraint (scaled by its normal's length).
    int pIdx = -1;
    double worst = 0;
    for (int i = 0; i < k; ++i) {
      const double s = (cons.N.col(i).dot(z) - cons.e(i)) / cons.N.col(i).norm();
      if (s < -tol * (1.0 + std::abs(cons.e(i))) && s < worst) {
        worst = s;
        pIdx = i;
      }
    }
    if (pIdx < 0) {
      sol.status = QpStatus::Optimal;
      sol.z.assign(z.data(), z.data() + n);
      return sol;
    }
    const Eigen::VectorXd np = cons.N.col(pIdx);
    double uPlus = 0;  // multiplier of the constraint being added

    // Step 2: move until p is satisfied, dropping active constraints whose multipliers hit zero.
    for (int inner = 0; inner < maxIter; ++inner) {
      const int q = int(active.size());
      Eigen::MatrixXd Na(n, q);
      for (int j = 0; j < q; ++j) Na.col(j) = cons.N.col(active[j]);
      Eigen::VectorXd zdir, r(q);
      if (q == 0) {
        zdir = Ginv * np;
      } else {
        const Eigen::MatrixXd S = Na.transpose() * Ginv * Na;  // q x q, invertible: Na independent
        const Eigen::MatrixXd Nstar = S.ldlt().solve(Na.transpose() * Ginv);
        r = Nstar * np;
        zdir = Ginv * np - Ginv * Na * r;
      }
      // Partial step: the largest t keeping the active multipliers >= 0.
      double t1 = INFINITY;
      int drop = -1;
      for (int j = 0; j < q; ++j) {
        if (r(j) > 1e-14) {
          const double tj = u[j] / r(j);
          if (tj < t1) {
            t1 = tj;
            drop = j;
          }
        }
      }
      // Full step: the t that makes constraint p active.
      const double curv = zdir.dot(np);
      const double t2 = (zdir.norm() > 1e-12 && curv > 1e-14) ? -(np.dot(z) - cons.e(pIdx)) / curv : INFINITY;
      const double t = std::min(t1, t2);
      if (!std::isfinite(t)) {
        sol.status = QpStatus::Infeasible;
        sol.detail = "constraints are inconsistent";
        sol.z.assign(z.data(), z.data() + n);
        return sol;
      }
      if (std::isfinite(t2)) z += t * zdir;
      for (int j = 0; j < q; ++j) u[j] -= t * r(j);
      uPlus += t;
      if (t == t2) {
        active.push_back(pIdx);
        u.push_back(uPlus);
        break;
      }
      active.erase(active.begin() + drop);
      u.erase(u.begin() + drop);
    }
  }
  sol.status = QpStatus::Failed;
  sol.detail = "iteration limit";
  sol.z.assign(z.data(), z.data() + n);
  return sol;
}

}  // namespace lightnav::planning
