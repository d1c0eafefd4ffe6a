// The CLF and CBF Lie derivatives against finite differences along the unicycle's flow.
#include <gtest/gtest.h>

#include "lightnav/common/random.h"
#include "lightnav/planning/cbf/clf_cbf_terms.h"
#include "lightnav/planning/rollout.h"

using namespace lightnav;
using namespace lightnav::planning;

namespace {

// d/dt f(s(t)) at t = 0 under the command (v, omega), by central differences of the exact flow.
template <class F>
double flowDerivative(const F& f, const Pose2& s, double v, double omega) {
  const double dt = 1e-6;
  return (f(integrateUnicycle(s, v, omega, dt)) - f(integrateUnicycle(s, v, omega, -dt))) / (2 * dt);
}

void expectLieMatches(const LieTerm& t, double fdV, double fdW, const char* what) {
  EXPECT_NEAR(t.lg_v, fdV, 1e-5 * (1 + std::abs(fdV))) << what;
  EXPECT_NEAR(t.lg_omega, fdW, 1e-5 * (1 + std::abs(fdW))) << what;
}

}  // namespace

TEST(ClfCbfTerms, ClfLieDerivativeMatchesFiniteDifferences) {
  Random rng(5);
  CbfOptions o;
  for (int i = 0; i < 500; ++i) {
    o.p1 = rng.uniform(0.5, 2);
    o.p3 = rng.uniform(0.5, 2);
    o.p5 = rng.uniform(0.5, 2);
    o.p2 = rng.uniform(-0.3, 0.3);
    o.p4 = rng.uniform(-0.3, 0.3);
    const Pose2 s{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-3, 3)};
    const Vec2 goal{rng.uniform(-4, 4), rng.uniform(-4, 4)};
    if ((goal - s.position()).norm() < 0.2) continue;
    for (const std::optional<double> fixed : {std::optional<double>(), std::optional<double>(rng.uniform(-3, 3))}) {
      const LieTerm t = evaluateClf(o, s, goal, fixed);
      // Stay away from the heading error's wrap-around, where V jumps.
      const double ref = fixed ? *fixed : std::atan2(goal.y - s.y, goal.x - s.x);
      if (std::abs(wrapToPi(s.theta - ref)) > 3.0) continue;
      auto V = [&](const Pose2& p) { return evaluateClf(o, p, goal, fixed).value; };
      expectLieMatches(t, flowDerivative(V, s, 1, 0), flowDerivative(V, s, 0, 1), fixed ? "fixed" : "bearing");
      EXPECT_GE(t.value, 0.0);
    }
  }
}

TEST(ClfCbfTerms, CircleBarrierLieDerivativeMatchesFiniteDifferences) {
  Random rng(6);
  for (int i = 0; i < 500; ++i) {
    const Circle c{{rng.uniform(-3, 3), rng.uniform(-3, 3)}, rng.uniform(0.3, 1.5)};
    const Pose2 s{rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-3, 3)};
    for (double offset : {0.0, 0.15, 0.4}) {
      const LieTerm t = circleBarrier(c, s, offset);
      auto h = [&](const Pose2& p) { return circleBarrier(c, p, offset).value; };
      expectLieMatches(t, flowDerivative(h, s, 1, 0), flowDerivative(h, s, 0, 1), "circle");
      if (offset == 0.0) {
        EXPECT_DOUBLE_EQ(t.lg_omega, 0.0);  // the paper's h_i: omega does not enter
      }
    }
  }
}

TEST(ClfCbfTerms, WallBarriersLieDerivativesAndValues) {
  Random rng(7);
  const RoomBounds room{-5, 5, -4, 4};
  for (int i = 0; i < 200; ++i) {
    const Pose2 s{rng.uniform(-4, 4), rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const double off = rng.uniform(0, 0.3);
    LieTerm w[4];
    wallBarriers(room, 0.25, s, off, w);
    const Vec2 p = barrierPoint(s, off);
    EXPECT_NEAR(w[0].value, p.x + 5 - 0.25, 1e-12);
    EXPECT_NEAR(w[3].value, 4 - 0.25 - p.y, 1e-12);
    for (int k = 0; k < 4; ++k) {
      auto h = [&](const Pose2& q) {
        LieTerm ww[4];
        wallBarriers(room, 0.25, q, off, ww);
        return ww[k].value;
      };
      expectLieMatches(w[k], flowDerivative(h, s, 1, 0), flowDerivative(h, s, 0, 1), "wall");
    }
  }
}

TEST(Unicycle, ExactIntegrationFollowsCirclesAndLines) {
  // A full circle at v, omega returns to the start; the radius is v / omega.
  Pose2 p{1, 2, 0.3};
  const double v = 0.5, w = 0.25, T = 2 * kPi / w;
  Pose2 q = p;
  double maxDist = 0;
  for (int i = 0; i < 1000; ++i) {
    q = integrateUnicycle(q, v, w, T / 1000);
    maxDist = std::max(maxDist, (q.position() - p.position()).norm());
  }
  EXPECT_NEAR(q.x, p.x, 1e-9);
  EXPECT_NEAR(q.y, p.y, 1e-9);
  EXPECT_NEAR(wrapToPi(q.theta - p.theta), 0, 1e-9);
  EXPECT_NEAR(maxDist, 2 * v / w, 1e-3);  // the diameter
  const Pose2 line = integrateUnicycle({0, 0, kPi / 2}, 2, 0, 1.5);
  EXPECT_NEAR(line.x, 0, 1e-12);
  EXPECT_NEAR(line.y, 3, 1e-12);
}
