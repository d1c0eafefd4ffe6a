#include "lightnav/planning/qp/qp_problem.h"

#include <algorithm>

namespace lightnav::planning {

QpProblem::QpProblem(int vars)
    : n(vars), G(std::size_t(vars * vars), 0.0), c(std::size_t(vars), 0.0),
      lower(std::size_t(vars), -kInf), upper(std::size_t(vars), kInf) {}

void QpProblem::addRow(const std::vector<double>& a, double rhs) {
  A.insert(A.end(), a.begin(), a.end());
  b.push_back(rhs);
  ++m;
}

double QpProblem::objective(const std::vector<double>& z) const {
  double f = 0;
  for (int i = 0; i < n; ++i) {
    f += c[i] * z[i];
    for (int j = 0; j < n; ++j) f += 0.5 * z[i] * G[i * n + j] * z[j];
  }
  return f;
}

double QpProblem::maxViolation(const std::vector<double>& z) const {
  double worst = 0;
  for (int r = 0; r < m; ++r) {
    double lhs = 0;
    for (int j = 0; j < n; ++j) lhs += A[r * n + j] * z[j];
    worst = std::max(worst, lhs - b[r]);
  }
  for (int j = 0; j < n; ++j) worst = std::max({worst, lower[j] - z[j], z[j] - upper[j]});
  return worst;
}

}  // namespace lightnav::planning
