// The TEB program's derivatives against central finite differences: objective gradient, constraint
// Jacobian (hand-derived) and Hessian of the Lagrangian, on random bands with static and moving
// obstacles and walls; and the band helpers' resizing rules.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "lightnav/common/random.h"
#include "lightnav/local/teb_nlp.h"

using namespace lightnav;
using namespace lightnav::local;

namespace {

// A wiggly band of n poses with random dts, and obstacles near it (some moving), every pair constrained.
struct RandomNlp {
  TebNlpSetup setup;
  TebBand band;
};

RandomNlp randomNlp(Random& rng, int n, bool endAtRest) {
  RandomNlp r;
  double x = 0, y = 0, th = rng.uniform(-1, 1);
  for (int i = 0; i < n; ++i) {
    r.band.poses.push_back({x, y, th});
    const double step = rng.uniform(0.05, 0.2);
    x += step * std::cos(th);
    y += step * std::sin(th);
    th += rng.uniform(-0.3, 0.3);
    if (i + 1 < n) r.band.dt.push_back(rng.uniform(0.1, 0.5));
  }
  for (int j = 0; j < 4; ++j) {
    const Pose2& p = r.band.poses[std::size_t(rng.uniform(1, n - 1))];
    LocalObstacle o{{p.x + rng.uniform(-0.5, 0.5), p.y + rng.uniform(-0.5, 0.5)}, rng.uniform(0.05, 0.2), {}};
    if (j % 2) o.velocity = {rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
    if (j >= 2) o.growth = rng.uniform(0.0, 0.3);  // a static and a moving prediction that grow
    r.setup.obstacles.push_back(o);
  }
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < 4; ++j) r.setup.pairs.push_back({i, j});
  for (int j = 0; j < 2; ++j) {  // two walls, each normal at a random angle
    const double a = rng.uniform(-kPi, kPi);
    r.setup.walls.push_back({{std::cos(a), std::sin(a)}, rng.uniform(-1, 1)});
    for (int i = 1; i < n; ++i) r.setup.wall_pairs.push_back({i, j});
  }
  r.setup.v_start = rng.uniform(0, 0.5);
  r.setup.omega_start = rng.uniform(-0.5, 0.5);
  r.setup.end_at_rest = endAtRest;
  r.setup.options.weight_acc_lim_x = rng.uniform(0.1, 2);
  r.setup.options.weight_acc_lim_theta = rng.uniform(0.1, 2);
  r.setup.reference = {{-0.2, 0.1}, {1.0, 0.3}, {2.5, -0.2}};
  return r;
}

// Relative-or-absolute closeness of an analytic and a numerical derivative.
void expectDerivative(double analytic, double numeric, const std::string& what) {
  EXPECT_NEAR(analytic, numeric, 1e-5 * std::max(1.0, std::abs(numeric))) << what;
}

constexpr double kStep = 1e-6;

}  // namespace

TEST(TebNlp, GradientJacobianAndHessianMatchFiniteDifferences) {
  Random rng(11);
  for (int trial = 0; trial < 6; ++trial) {
    RandomNlp r = randomNlp(rng, 5 + trial, trial % 2 == 1);
    const TebNlp nlp(r.setup, r.band);
    const int nv = nlp.variables(), m = nlp.constraints();
    const std::size_t nvs = static_cast<std::size_t>(nv), ms = static_cast<std::size_t>(m);
    std::vector<double> x = nlp.initialPoint();
    // Perturb the times off T_{k+1} = T_k + dt_k so every variable is exercised independently.
    for (double& v : x) v += rng.uniform(-0.01, 0.01);

    std::vector<double> grad(nvs), g(ms), gp(ms), gm(ms);
    nlp.objectiveGradient(x.data(), grad.data());
    std::vector<int> jr(static_cast<std::size_t>(nlp.jacobianNonZeros())), jc(jr.size());
    std::vector<double> jv(jr.size());
    nlp.jacobianStructure(jr.data(), jc.data());
    nlp.jacobianValues(x.data(), jv.data());
    std::map<std::pair<int, int>, double> jac;
    for (std::size_t q = 0; q < jr.size(); ++q) {
      ASSERT_EQ(jac.count({jr[q], jc[q]}), 0u) << "duplicate Jacobian entry";
      jac[{jr[q], jc[q]}] = jv[q];
    }

    // Hessian of the Lagrangian with random sigma and lambda, against differences of its gradient.
    const double sigma = rng.uniform(0.5, 2);
    std::vector<double> lambda(ms);
    for (double& l : lambda) l = rng.uniform(-1, 1);
    std::vector<int> hr(static_cast<std::size_t>(nlp.hessianNonZeros())), hc(hr.size());
    std::vector<double> hv(hr.size());
    nlp.hessianStructure(hr.data(), hc.data());
    nlp.hessianValues(x.data(), sigma, lambda.data(), hv.data());
    std::map<std::pair<int, int>, double> hess;
    for (std::size_t q = 0; q < hr.size(); ++q) {
      ASSERT_GE(hr[q], hc[q]) << "Hessian entry above the diagonal";
      ASSERT_EQ(hess.count({hr[q], hc[q]}), 0u) << "duplicate Hessian entry";
      hess[{hr[q], hc[q]}] = hv[q];
    }
    auto lagrangianGradient = [&](const std::vector<double>& at) {
      std::vector<double> lg(nvs);
      nlp.objectiveGradient(at.data(), lg.data());
      for (double& v : lg) v *= sigma;
      std::vector<double> vals(jr.size());
      nlp.jacobianValues(at.data(), vals.data());
      for (std::size_t q = 0; q < jr.size(); ++q) lg[std::size_t(jc[q])] += lambda[std::size_t(jr[q])] * vals[q];
      return lg;
    };

    for (int v = 0; v < nv; ++v) {
      std::vector<double> xp = x, xm = x;
      xp[std::size_t(v)] += kStep;
      xm[std::size_t(v)] -= kStep;
      expectDerivative(grad[std::size_t(v)], (nlp.objective(xp.data()) - nlp.objective(xm.data())) / (2 * kStep),
                       "df/dx" + std::to_string(v));
      nlp.constraintValues(xp.data(), gp.data());
      nlp.constraintValues(xm.data(), gm.data());
      for (int r2 = 0; r2 < m; ++r2) {
        const double numeric = (gp[std::size_t(r2)] - gm[std::size_t(r2)]) / (2 * kStep);
        const auto it = jac.find({r2, v});
        if (it == jac.end()) {
          EXPECT_EQ(numeric, 0.0) << "missing Jacobian entry row " << r2 << " var " << v;
        } else {
          expectDerivative(it->second, numeric, "dg" + std::to_string(r2) + "/dx" + std::to_string(v));
        }
      }
      const std::vector<double> lp = lagrangianGradient(xp), lm = lagrangianGradient(xm);
      for (int w = 0; w <= v; ++w) {  // lower triangle: row v >= column w
        const double numeric = (lp[std::size_t(w)] - lm[std::size_t(w)]) / (2 * kStep);
        const auto it = hess.find({v, w});
        const double analytic = it == hess.end() ? 0.0 : it->second;
        EXPECT_NEAR(analytic, numeric, 2e-4 * std::max(1.0, std::abs(numeric))) << "H(" << v << "," << w << ")";
      }
    }
  }
}

TEST(TebBand, ResizingKeepsIntervalsNearDtRefWithinTheSampleBounds) {
  TebOptions o;
  o.max_pose_separation = 10;  // only the time rule here
  Random rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    TebBand b;
    const int n = int(rng.uniform(3, 20));
    for (int i = 0; i < n; ++i) b.poses.push_back({0.1 * i, 0, 0});
    for (int k = 0; k + 1 < n; ++k) b.dt.push_back(rng.uniform(0.05, 1.2));
    const double before = b.duration();
    resizeBand(b, o);
    ASSERT_EQ(b.dt.size() + 1, b.poses.size());
    EXPECT_GE(int(b.poses.size()), o.min_samples);
    EXPECT_LE(int(b.poses.size()), o.max_samples);
    EXPECT_NEAR(b.duration(), before, 1e-9);  // splitting and merging keep the band's timing
    if (int(b.poses.size()) < o.max_samples) {
      for (double dt : b.dt) EXPECT_LE(dt, o.dt_ref + o.dt_hysteresis + 1e-12);
    }
    EXPECT_EQ(b.poses.front().x, 0.0);
    EXPECT_NEAR(b.poses.back().x, 0.1 * (n - 1), 1e-12);  // start and end stay
  }
}

TEST(TebBand, PruningDropsThePosesBehindTheCar) {
  TebBand b;
  for (int i = 0; i < 8; ++i) b.poses.push_back({0.1 * i, 0, 2 * kPi});
  b.dt.assign(7, 0.2);
  const int dropped = pruneBand(b, {0.21, 0.01, 0.05}, 0.5);
  EXPECT_EQ(dropped, 2);
  ASSERT_EQ(b.poses.size(), 6u);
  EXPECT_EQ(b.dt.size(), 5u);
  EXPECT_EQ(b.poses[0].x, 0.21);
  EXPECT_NEAR(b.poses[0].theta, 0.05, 1e-12);   // the car's own heading ...
  EXPECT_NEAR(b.poses[1].theta, 0.0, 1e-12);    // ... and the rest shifted by whole turns with it
  EXPECT_EQ(pruneBand(b, {5, 5, 0}, 0.5), -1);  // a jump: the caller starts afresh
}

// Wherever the car is along the band, the pruned band's first segment runs at the band's speed there
// (a car just short of a pose is on the segment before it, not after it).
TEST(TebBand, PruningKeepsTheSpeedOfTheSegmentTheCarIsOn) {
  for (double x = 0.20; x < 0.40; x += 0.01) {
    TebBand b;
    for (int i = 0; i < 8; ++i) b.poses.push_back({0.1 * i, 0, 0});
    b.dt.assign(7, 0.2);  // 0.5 m/s everywhere
    ASSERT_GE(pruneBand(b, {x, 0.002, 0}, 0.5), 2) << "car at x = " << x;
    EXPECT_EQ(b.poses[0].x, x);
    const double v = (b.poses[1].position() - b.poses[0].position()).norm() / b.dt[0];
    EXPECT_NEAR(v, 0.5, 0.01) << "car at x = " << x;
  }
}
