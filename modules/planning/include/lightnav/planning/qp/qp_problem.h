#pragma once
// A small dense convex QP:   min 1/2 z'Gz + c'z   s.t.  A z <= b,  lower <= z <= upper
// with G symmetric positive definite. Row-major dense storage keeps Eigen out of this header.
#include <limits>
#include <string>
#include <vector>

namespace lightnav::planning {

struct QpProblem {
  int n = 0;                       // number of variables
  std::vector<double> G;           // n x n, row-major, symmetric positive definite
  std::vector<double> c;           // n
  int m = 0;                       // number of inequality rows
  std::vector<double> A;           // m x n, row-major
  std::vector<double> b;           // m
  std::vector<double> lower, upper;  // n each; +-infinity for a free side

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  explicit QpProblem(int vars = 0);
  // Appends the row a'z <= rhs.
  void addRow(const std::vector<double>& a, double rhs);
  double objective(const std::vector<double>& z) const;
  // Largest violation of any row or bound at z (0 when feasible).
  double maxViolation(const std::vector<double>& z) const;
};

enum class QpStatus { Optimal, Infeasible, Failed };

struct QpSolution {
  QpStatus status = QpStatus::Failed;
  std::vector<double> z;
  int iterations = 0;
  std::string detail;  // solver-specific note for failures
  bool ok() const { return status == QpStatus::Optimal; }
};

// The QP solvers behind one interface: the exact dense active-set solver (default) and Ipopt.
class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual std::string name() const = 0;
  virtual QpSolution solve(const QpProblem& problem) = 0;
};

}  // namespace lightnav::planning
