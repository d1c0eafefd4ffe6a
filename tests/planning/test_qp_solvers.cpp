// The exact active-set solver and Ipopt agree on the CLF-CBF-QP, and both detect infeasibility.
#include <gtest/gtest.h>

#include "lightnav/common/random.h"
#include "lightnav/planning/cbf/clf_cbf_qp.h"
#include "lightnav/planning/qp/active_set_solver.h"
#include "lightnav/planning/qp/ipopt_solver.h"

using namespace lightnav;
using namespace lightnav::planning;

namespace {

// A random CLF-CBF-QP at a state outside every circle (so u = 0 with a large delta is feasible).
QpProblem randomFeasibleClfCbfQp(Random& rng) {
  CbfOptions o;
  o.clf_class_k = rng.uniform() < 0.5 ? "sqrt" : "linear";
  o.clf_rate = rng.uniform(0.2, 2);
  o.cbf_rate = rng.uniform(0.2, 3);
  o.relax_weight = rng.uniform(1, 100);
  o.q_v = rng.uniform(0, 1);
  o.q_omega = rng.uniform(0, 1);
  const Pose2 s{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-3, 3)};
  const Vec2 goal{rng.uniform(-4, 4), rng.uniform(-4, 4)};
  const double offset = rng.uniform() < 0.3 ? 0.0 : rng.uniform(0.05, 0.3);
  std::vector<LieTerm> barriers;
  const int n = int(rng.uniform(0, 8));
  for (int i = 0; i < n; ++i) {
    Circle c{{s.x + rng.uniform(-2, 2), s.y + rng.uniform(-2, 2)}, rng.uniform(0.3, 1.2)};
    const double d = (barrierPoint(s, offset) - c.center).norm();
    if (d <= c.radius) c.radius = d * rng.uniform(0.5, 0.999);  // keep h >= 0
    barriers.push_back(circleBarrier(c, s, offset));
  }
  LieTerm w[4];
  wallBarriers({-5, 5, -5, 5}, 0.25, s, offset, w);
  for (const auto& t : w)
    if (t.value >= 0) barriers.push_back(t);
  const VehicleLimits lim{0.25, 0.0, rng.uniform(0.2, 1.0), rng.uniform(0.5, 2.0)};
  return buildClfCbfQp(o, evaluateClf(o, s, goal, std::nullopt), barriers, lim, rng.uniform(0, lim.v_max),
                       rng.uniform(-lim.omega_max, lim.omega_max));
}

}  // namespace

TEST(QpSolvers, ActiveSetSolvesKnownQpExactly) {
  // min 1/2 (x^2 + y^2) - x - y  s.t. x + y <= 1: optimum (0.5, 0.5).
  QpProblem qp(2);
  qp.G = {1, 0, 0, 1};
  qp.c = {-1, -1};
  qp.addRow({1, 1}, 1);
  const QpSolution s = ActiveSetQpSolver().solve(qp);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(s.z[0], 0.5, 1e-14);
  EXPECT_NEAR(s.z[1], 0.5, 1e-14);
  // With bounds x <= 0.2 the optimum moves along the constraint to (0.2, 0.8).
  qp.upper[0] = 0.2;
  const QpSolution b = ActiveSetQpSolver().solve(qp);
  ASSERT_TRUE(b.ok());
  EXPECT_NEAR(b.z[0], 0.2, 1e-14);
  EXPECT_NEAR(b.z[1], 0.8, 1e-14);
}

TEST(QpSolvers, AgreeOnRandomClfCbfQps) {
  Random rng(2024);
  ActiveSetQpSolver exact;
  IpoptQpSolver ipopt;
  int active = 0;
  double worst = 0;
#ifdef __SANITIZE_ADDRESS__
  // Under ASan+UBSan (CI) the first 1,000 of the same seeded sequence: each Ipopt solve's many
  // allocations are intercepted, and 10,000 ran past the 900 s ctest limit there.
  const int N = 1000;
#else
  const int N = 10000;
#endif
  for (int i = 0; i < N; ++i) {
    const QpProblem qp = randomFeasibleClfCbfQp(rng);
    const QpSolution a = exact.solve(qp);
    const QpSolution b = ipopt.solve(qp);
    ASSERT_TRUE(a.ok()) << "instance " << i << ": " << a.detail;
    ASSERT_TRUE(b.ok()) << "instance " << i << ": " << b.detail;
    EXPECT_LE(qp.maxViolation(a.z), 1e-8) << "instance " << i;
    const double du = std::max(std::abs(a.z[0] - b.z[0]), std::abs(a.z[1] - b.z[1]));
    worst = std::max(worst, du);
    EXPECT_LE(du, 1e-6) << "instance " << i;
    // The exact optimum is never worse than Ipopt's (Ipopt ends up to ~1e-10 outside active rows).
    EXPECT_LE(qp.objective(a.z), qp.objective(b.z) + 1e-7 * (1 + std::abs(qp.objective(b.z)))) << "instance " << i;
    active += a.iterations > 0 ? 1 : 0;
  }
  EXPECT_GT(active, N / 2);  // most instances have active constraints: the comparison is not trivial
  RecordProperty("worst_u_difference", std::to_string(worst));
}

TEST(QpSolvers, BothReportInfeasibleInstances) {
  Random rng(99);
  ActiveSetQpSolver exact;
  IpoptQpSolver ipopt;
  for (int i = 0; i < 200; ++i) {
    QpProblem qp = randomFeasibleClfCbfQp(rng);
    // A CBF-like row that asks for more speed than the bound allows: v >= v_max + margin.
    qp.addRow({-1.0, rng.uniform(-0.5, 0.5), 0.0}, -(qp.upper[0] + rng.uniform(0.05, 1.0) + qp.upper[1] * 0.5));
    EXPECT_EQ(exact.solve(qp).status, QpStatus::Infeasible) << "instance " << i;
    EXPECT_NE(ipopt.solve(qp).status, QpStatus::Optimal) << "instance " << i;
  }
  // A generic contradiction: x + y <= -1 with x, y >= 0.
  QpProblem qp(2);
  qp.G = {2, 0, 0, 1};
  qp.addRow({1, 1}, -1);
  qp.lower = {0, 0};
  EXPECT_EQ(exact.solve(qp).status, QpStatus::Infeasible);
  EXPECT_EQ(ipopt.solve(qp).status, QpStatus::Infeasible);
}
