// lightnav::ldl on random KKT systems against a dense reference: the solution's residual, the
// inertia (Ipopt's check), singular systems, the pattern's conventions.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "lightnav/ldl/sparse_ldl.h"

using lightnav::ldl::SparseLdl;

namespace {

struct Triplets {
  int n = 0;
  std::vector<int> rows, cols;
  std::vector<double> values;
  void add(int i, int j, double v) { rows.push_back(i), cols.push_back(j), values.push_back(v); }
  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (size_t k = 0; k < rows.size(); ++k) {
      a(rows[k], cols[k]) += values[k];
      if (rows[k] != cols[k]) a(cols[k], rows[k]) += values[k];
    }
    return a;
  }
};

// An interior-point KKT system like Ipopt's: [H + dw, J'; J, -dc] with a banded H (a chain of
// variables), sparse J rows over neighbouring variables, zero constraint diagonals when dc = 0,
// entries in either triangle and some repeated.
Triplets randomKkt(std::mt19937& rng, int variables, int constraints, double dc) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Triplets t;
  t.n = variables + constraints;
  for (int i = 0; i < variables; ++i) {
    t.add(i, i, 0.5 + 2.0 * std::abs(u(rng)) + (u(rng) < -0.6 ? -3.0 : 0.0));  // some negative curvature
    if (i + 1 < variables) t.add(i + 1, i, 0.3 * u(rng));
    if (i + 3 < variables && u(rng) > 0.5) t.add(i, i + 3, 0.2 * u(rng));  // upper triangle
  }
  std::uniform_int_distribution<int> start(0, variables - 4);
  for (int c = 0; c < constraints; ++c) {
    const int row = variables + c, first = start(rng);
    for (int k = 0; k < 3; ++k) t.add(row, first + k, u(rng));
    t.add(row, first, 0.1 * u(rng));  // a repeat: summed
    t.add(row, row, -dc);
  }
  return t;
}

int denseNegativeEigenvalues(const Eigen::MatrixXd& a) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
  int count = 0;
  for (int i = 0; i < a.rows(); ++i) count += es.eigenvalues()(i) < 0.0;
  return count;
}

}  // namespace

TEST(SparseLdl, SolvesRandomKktSystemsAndCountsTheirNegativeEigenvalues) {
  std::mt19937 rng(7);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int variables = 20 + trial % 40, constraints = 5 + trial % 17;
    const Triplets t = randomKkt(rng, variables, constraints, trial % 2 ? 0.0 : 1e-8);
    const Eigen::MatrixXd a = t.dense();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(a);
    const double smallest = es.eigenvalues().cwiseAbs().minCoeff();
    if (smallest < 1e-6 * es.eigenvalues().cwiseAbs().maxCoeff()) continue;  // nearly singular draw
    SparseLdl ldl;
    ASSERT_TRUE(ldl.analyse(t.n, t.rows, t.cols));
    ASSERT_TRUE(ldl.factorize(t.values)) << "trial " << trial;
    EXPECT_EQ(ldl.rank(), t.n);
    EXPECT_EQ(ldl.negativeEigenvalues(), denseNegativeEigenvalues(a)) << "trial " << trial;
    Eigen::VectorXd b = Eigen::VectorXd::Random(t.n);
    std::vector<double> x(b.data(), b.data() + t.n);
    ldl.solve(x);
    const Eigen::VectorXd xs = Eigen::Map<Eigen::VectorXd>(x.data(), t.n);
    const Eigen::VectorXd reference = a.lu().solve(b);
    EXPECT_LT((a * xs - b).norm(), 1e-9 * (a.norm() * xs.norm() + b.norm())) << "trial " << trial;
    EXPECT_LT((xs - reference).norm(), 1e-6 * (1.0 + reference.norm())) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(SparseLdl, RefactorsInTheStoredOrderWhenTheNumbersChange) {
  std::mt19937 rng(11);
  Triplets t = randomKkt(rng, 40, 12, 0.0);
  SparseLdl ldl;
  ASSERT_TRUE(ldl.analyse(t.n, t.rows, t.cols));
  ASSERT_TRUE(ldl.factorize(t.values));
  // Ipopt's next iteration: the same pattern, the primal diagonal shifted (barrier terms, dw).
  for (size_t k = 0; k < t.values.size(); ++k)
    if (t.rows[k] == t.cols[k] && t.rows[k] < 40) t.values[k] += 0.7;
  ASSERT_TRUE(ldl.factorize(t.values));
  const Eigen::MatrixXd a = t.dense();
  EXPECT_EQ(ldl.negativeEigenvalues(), denseNegativeEigenvalues(a));
  Eigen::VectorXd b = Eigen::VectorXd::Ones(t.n);
  std::vector<double> x(b.data(), b.data() + t.n);
  ldl.solve(x);
  EXPECT_LT((a * Eigen::Map<Eigen::VectorXd>(x.data(), t.n) - b).norm(), 1e-9 * b.norm() * a.norm());
}

TEST(SparseLdl, ASingularMatrixIsReportedWithItsRank) {
  // [[1, 1, 0], [1, 1, 0], [0, 0, 2]]: rank 2.
  SparseLdl ldl;
  ASSERT_TRUE(ldl.analyse(3, {0, 1, 1, 2}, {0, 0, 1, 2}));
  EXPECT_FALSE(ldl.factorize({1.0, 1.0, 1.0, 2.0}));
  EXPECT_LT(ldl.rank(), 3);
  // A zero row (a constraint on nothing) is singular too.
  ASSERT_TRUE(ldl.analyse(2, {0, 1}, {0, 1}));
  EXPECT_FALSE(ldl.factorize({1.0, 0.0}));
  EXPECT_EQ(ldl.rank(), 1);
}

TEST(SparseLdl, AZeroDiagonalNeedsItsNeighbourFirst) {
  // [[0, 2], [2, 3]]: the first pivot is zero; eliminating row 1 first makes row 0's pivot -4/3.
  SparseLdl ldl;
  ASSERT_TRUE(ldl.analyse(2, {0, 1, 1}, {0, 0, 1}));
  ASSERT_TRUE(ldl.factorize({0.0, 2.0, 3.0}));
  EXPECT_EQ(ldl.negativeEigenvalues(), 1);
  std::vector<double> x = {2.0, 5.0};  // solution (1, 1)
  ldl.solve(x);
  EXPECT_NEAR(x[0], 1.0, 1e-14);
  EXPECT_NEAR(x[1], 0.0 + 1.0, 1e-14);
}

TEST(SparseLdl, AnIndexOutOfRangeIsRefused) {
  SparseLdl ldl;
  EXPECT_FALSE(ldl.analyse(2, {0, 2}, {0, 0}));
  EXPECT_FALSE(ldl.analyse(2, {0, -1}, {0, 0}));
  EXPECT_FALSE(ldl.analyse(2, {0, 1}, {0}));
}
