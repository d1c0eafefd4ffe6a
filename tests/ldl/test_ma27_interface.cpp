// The MA27 calling convention as Ipopt 3.11 uses it (lightnav_ipopt_ldl, loaded as libhsl.so):
// analysis sizes, the work-space protocol (-3 / -4 and the size needed), the inertia in INFO(15),
// singular matrices (INFO(1) = 3), and a factor that survives in Ipopt's arrays between calls.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "lightnav/ldl/ipopt_linear_solver.h"

extern "C" {
void ma27id_(int* icntl, double* cntl);
void ma27ad_(const int* n, const int* nz, const int* irn, const int* icn, int* iw, const int* liw, int* ikeep,
             int* iw1, int* nsteps, int* iflag, const int* icntl, const double* cntl, int* info, double* ops);
void ma27bd_(const int* n, const int* nz, const int* irn, const int* icn, double* a, const int* la, int* iw,
             const int* liw, const int* ikeep, const int* nsteps, int* maxfrt, int* iw1, const int* icntl,
             const double* cntl, int* info);
void ma27cd_(const int* n, const double* a, const int* la, const int* iw, const int* liw, double* w,
             const int* maxfrt, double* rhs, int* iw1, const int* nsteps, const int* icntl, const void* cntl);
}

namespace {

// Ipopt's Ma27TSolverInterface, reduced to its calls: analyse, allocate as advised, factor
// (growing on -3 / -4), solve.
struct Ma27Caller {
  int n, nz;
  std::vector<int> irn, icn;  // 1-based
  int icntl[30];
  double cntl[5];
  std::vector<int> iw, ikeep, iw1;
  std::vector<double> a;
  int nsteps = 0, maxfrt = 0;
  int info[20];

  Ma27Caller(int n_, std::vector<int> rows, std::vector<int> cols)
      : n(n_), nz(int(rows.size())), irn(std::move(rows)), icn(std::move(cols)) {
    ma27id_(icntl, cntl);
    cntl[0] = 1e-8;  // Ipopt's ma27_pivtol
  }
  int analyse(double liwFactor = 5.0, double laFactor = 5.0) {
    iw.assign(size_t(2 * (2 * nz + 3 * n + 1)), 0);
    ikeep.assign(size_t(3 * n), 0);
    iw1.assign(size_t(2 * n), 0);
    int liw = int(iw.size()), iflag = 0;
    double ops = 0;
    ma27ad_(&n, &nz, irn.data(), icn.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps, &iflag, icntl,
            cntl, info, &ops);
    if (info[0] != 0) return info[0];
    iw.assign(size_t(liwFactor * info[5]), 0);
    a.assign(size_t(std::max<double>(nz, laFactor * info[4])), 0.0);
    return 0;
  }
  int factor(const std::vector<double>& values) {
    std::copy(values.begin(), values.end(), a.begin());
    int la = int(a.size()), liw = int(iw.size());
    ma27bd_(&n, &nz, irn.data(), icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps, &maxfrt,
            iw1.data(), icntl, cntl, info);
    return info[0];
  }
  std::vector<double> solve(std::vector<double> rhs) {
    std::vector<double> w(static_cast<size_t>(maxfrt));
    std::vector<int> iw1b(size_t(std::max(nsteps, 1)));
    int la = int(a.size()), liw = int(iw.size());
    ma27cd_(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, rhs.data(), iw1b.data(), &nsteps, icntl, cntl);
    return rhs;
  }
};

// A 4 x 4 KKT system [[2, 0, 1, 0], [0, 1, 1, 1], [1, 1, 0, 0], [0, 1, 0, 0]] (lower triangle,
// 1-based): two positive and two negative eigenvalues, zero constraint diagonals.
Ma27Caller smallKkt() { return Ma27Caller(4, {1, 2, 3, 3, 4, 3, 4}, {1, 2, 1, 2, 2, 3, 4}); }
const std::vector<double> kSmallValues = {2.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0};

Eigen::Matrix4d smallDense() {
  Eigen::Matrix4d m;
  m << 2, 0, 1, 0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 1, 0, 0;
  return m;
}

}  // namespace

TEST(Ma27Interface, IpoptSelectsItAsMa27) { EXPECT_EQ(std::string(lightnav::ldl::ipoptLinearSolverName()), "ma27"); }

TEST(Ma27Interface, FactorsSolvesAndReportsTheInertia) {
  Ma27Caller m = smallKkt();
  ASSERT_EQ(m.analyse(), 0);
  ASSERT_EQ(m.factor(kSmallValues), 0);
  EXPECT_EQ(m.info[14], 2);  // negative eigenvalues
  const std::vector<double> x = m.solve({1.0, 2.0, 3.0, 4.0});
  const Eigen::Vector4d xs(x[0], x[1], x[2], x[3]);
  EXPECT_LT((smallDense() * xs - Eigen::Vector4d(1, 2, 3, 4)).norm(), 1e-12);
  // The second factorization (new numbers, same pattern) reuses the stored order; the solve is still right.
  std::vector<double> v = kSmallValues;
  v[0] = 5.0;
  ASSERT_EQ(m.factor(v), 0);
  Eigen::Matrix4d d = smallDense();
  d(0, 0) = 5.0;
  const std::vector<double> y = m.solve({1.0, 0.0, 0.0, 0.0});
  EXPECT_LT((d * Eigen::Vector4d(y[0], y[1], y[2], y[3]) - Eigen::Vector4d(1, 0, 0, 0)).norm(), 1e-12);
}

TEST(Ma27Interface, TooLittleWorkSpaceAsksForMoreAndThenSucceeds) {
  Ma27Caller m = smallKkt();
  ASSERT_EQ(m.analyse(0.5, 1.0), 0);  // IW at half the advised size
  const int status = m.factor(kSmallValues);
  ASSERT_TRUE(status == -3 || status == -4) << status;
  const int needed = m.info[1];
  EXPECT_GT(needed, status == -3 ? int(m.iw.size()) : int(m.a.size()));
  if (status == -3) m.iw.assign(size_t(needed), 0);
  else m.a.assign(size_t(needed), 0.0);
  int again = m.factor(kSmallValues);
  if (again == -3 || again == -4) {  // the other array may be short too
    if (again == -3) m.iw.assign(size_t(m.info[1]), 0);
    else m.a.assign(size_t(m.info[1]), 0.0);
    again = m.factor(kSmallValues);
  }
  EXPECT_EQ(again, 0);
  EXPECT_EQ(m.info[14], 2);
}

TEST(Ma27Interface, ASingularMatrixIsFlagThreeWithItsRank) {
  Ma27Caller m(2, {1, 2, 2}, {1, 1, 2});  // [[1, 1], [1, 1]]
  ASSERT_EQ(m.analyse(), 0);
  EXPECT_EQ(m.factor({1.0, 1.0, 1.0}), 3);
  EXPECT_EQ(m.info[1], 1);
}

TEST(Ma27Interface, AnIndexOutOfRangeIsFlagOne) {
  Ma27Caller m(2, {1, 3}, {1, 1});
  EXPECT_EQ(m.analyse(), 1);
}

TEST(Ma27Interface, WorkArraysTooSmallForTheFactorsFrameAreRefusedBeforeAnyWrite) {
  // A diagonal matrix: L has no entries, so only the fixed parts (IW: header, order, column starts;
  // A: the values and D) must fit. Arrays one short of them are refused with the size needed.
  Ma27Caller m(3, {1, 2, 3}, {1, 2, 3});
  ASSERT_EQ(m.analyse(), 0);
  const std::vector<double> values = {1.0, -2.0, 3.0};
  m.a.assign(3 + 3 - 1, 0.0);  // nz + n - 1
  EXPECT_EQ(m.factor(values), -4);
  EXPECT_EQ(m.info[1], 6);
  m.a.assign(6, 0.0);
  m.iw.assign(8 + 2 * 3, 0);  // one short of header 8 + order 3 + column starts 4
  EXPECT_EQ(m.factor(values), -3);
  EXPECT_EQ(m.info[1], 15);
  m.iw.assign(15, 0);
  ASSERT_EQ(m.factor(values), 0);
  EXPECT_EQ(m.info[14], 1);
  const std::vector<double> x = m.solve({2.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(x[0], 2.0);
  EXPECT_DOUBLE_EQ(x[1], -1.0);
  EXPECT_DOUBLE_EQ(x[2], 1.0);
}

// Two solvers of the same size and count but different patterns, factored in turn (the pattern
// cached from the last call must never stand in for another one, also when the second pattern is
// written into the first one's arrays), each against its dense matrix.
TEST(Ma27Interface, InterleavedPatternsOfTheSameSizeEachSolveTheirOwnSystem) {
  Ma27Caller first = smallKkt();
  // [[3, 1, 0, 1], [1, 2, 0, 0], [0, 0, -1, 1], [1, 0, 1, 0]]: the same n and nz, other entries.
  Ma27Caller second(4, {1, 2, 2, 3, 4, 4, 4}, {1, 1, 2, 3, 1, 3, 4});
  const std::vector<double> secondValues = {3.0, 1.0, 2.0, -1.0, 1.0, 1.0, 0.0};
  Eigen::Matrix4d secondDense;
  secondDense << 3, 1, 0, 1, 1, 2, 0, 0, 0, 0, -1, 1, 1, 0, 1, 0;
  ASSERT_EQ(first.analyse(), 0);
  ASSERT_EQ(second.analyse(), 0);
  const Eigen::Vector4d rhs(1, -2, 3, 0.5);
  auto residual = [&](Ma27Caller& m, const Eigen::Matrix4d& dense) {
    const std::vector<double> x = m.solve({rhs(0), rhs(1), rhs(2), rhs(3)});
    return (dense * Eigen::Vector4d(x[0], x[1], x[2], x[3]) - rhs).norm();
  };
  for (int round = 0; round < 3; ++round) {
    ASSERT_EQ(first.factor(kSmallValues), 0);
    EXPECT_LT(residual(first, smallDense()), 1e-12) << "round " << round;
    ASSERT_EQ(second.factor(secondValues), 0);
    EXPECT_LT(residual(second, secondDense), 1e-12) << "round " << round;
    EXPECT_EQ(second.info[14], int((secondDense.eigenvalues().real().array() < 0).count()));
  }
  // The second pattern written over the first's index arrays (same addresses, new contents).
  first.irn = second.irn;
  first.icn = second.icn;
  ASSERT_EQ(first.analyse(), 0);
  ASSERT_EQ(first.factor(secondValues), 0);
  EXPECT_LT(residual(first, secondDense), 1e-12);
}

// Ipopt allocates IW afresh for each solve, uninitialised: it may still hold an earlier solve's
// factor of the same pattern. A solve's first factorization must choose its order on its own values
// whatever IW held, or a planner's result would depend on the heap's history.
TEST(Ma27Interface, ASolvesFirstFactorizationIgnoresWhatItsWorkArrayHeld) {
  // The order starts at a degree-1 row whose diagonal passes the pivot test: row 4 when only it
  // passes (earlier), row 1 when both do (now).
  std::vector<double> earlier = kSmallValues, now = kSmallValues;
  earlier[0] = 0.0, earlier[6] = 5.0;  // (1,1) = 0, (4,4) = 5
  now[6] = 5.0;                        // (1,1) = 2, (4,4) = 5
  Ma27Caller before = smallKkt(), recycled = smallKkt(), clean = smallKkt();
  ASSERT_EQ(before.analyse(), 0);
  ASSERT_EQ(before.factor(earlier), 0);
  ASSERT_EQ(recycled.analyse(), 0);
  ASSERT_EQ(recycled.iw.size(), before.iw.size());
  recycled.iw = before.iw;  // the new solve's IW still holds the earlier factor
  ASSERT_EQ(recycled.factor(now), 0);
  ASSERT_EQ(clean.analyse(), 0);
  ASSERT_EQ(clean.factor(now), 0);
  constexpr int kOrderAt = 8;  // IW: [header 8][order n]...
  const std::vector<int> earlierOrder(before.iw.begin() + kOrderAt, before.iw.begin() + kOrderAt + 4);
  const std::vector<int> recycledOrder(recycled.iw.begin() + kOrderAt, recycled.iw.begin() + kOrderAt + 4);
  const std::vector<int> cleanOrder(clean.iw.begin() + kOrderAt, clean.iw.begin() + kOrderAt + 4);
  ASSERT_NE(earlierOrder, cleanOrder) << "the two value sets must lead to different orders";
  EXPECT_EQ(recycledOrder, cleanOrder);
  EXPECT_EQ(recycled.solve({1, -2, 3, 0.5}), clean.solve({1, -2, 3, 0.5}));
}
