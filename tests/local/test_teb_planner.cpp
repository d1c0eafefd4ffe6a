// The TEB local planner on hand-made and random problems, every Ok band checked by band_checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "band_checker.h"
#include "lightnav/common/error.h"
#include "lightnav/common/random.h"
#include "lightnav/local/teb_planner.h"

using namespace lightnav;
using namespace lightnav::local;

namespace {

// A straight reference along +x from (x0, 0), 0.1 m spacing.
std::vector<Pose2> straightReference(double x0, double length) {
  std::vector<Pose2> r;
  for (double s = 0; s <= length + 1e-9; s += 0.1) r.push_back({x0 + s, 0, 0});
  return r;
}

LocalProblem straightProblem() {
  LocalProblem p;
  p.start = {0, 0, 0};
  p.v = 0.3;
  p.reference = straightReference(0, 5);
  p.vehicle.v_max = 0.5;
  p.vehicle.omega_max = 1.0;
  p.clearance = 0.25;
  return p;
}

// Applies the plan's command for one control period (unicycle): the next cycle's start.
void driveOneCycle(LocalProblem& p, const LocalPlan& plan) {
  constexpr double kPeriod = 0.05;  // 20 Hz
  p.start = {p.start.x + plan.v * std::cos(p.start.theta) * kPeriod,
             p.start.y + plan.v * std::sin(p.start.theta) * kPeriod, p.start.theta + plan.omega * kPeriod};
  p.v = plan.v;
  p.omega = plan.omega;
}

void expectSound(const LocalProblem& p, const LocalPlan& plan, const TebOptions& o) {
  ASSERT_TRUE(plan.ok()) << plan.message;
  const auto bad = test::checkPlan(p, plan, o);
  for (const auto& b : bad) ADD_FAILURE() << b;
}

}  // namespace

TEST(TebPlanner, FollowsAFreeStraightReference) {
  TebOptions o;
  TebPlanner planner(o);
  const LocalProblem p = straightProblem();
  const LocalPlan plan = planner.plan(p);
  expectSound(p, plan, o);
  for (const auto& q : plan.poses) EXPECT_NEAR(q.y, 0, 1e-3);
  EXPECT_NEAR(plan.poses.back().x, o.max_global_plan_lookahead_dist, 1e-6);
  EXPECT_GT(plan.v, 0.3);
  EXPECT_NEAR(plan.omega, 0, 1e-3);
}

// The smallest distance from any point of the band's segments to a static obstacle's centre.
double closestApproach(const LocalPlan& plan, const Vec2& c) {
  double best = 1e9;
  for (std::size_t k = 0; k + 1 < plan.poses.size(); ++k)
    best = std::min(best, pointSegmentDistance(c, plan.poses[k].position(), plan.poses[k + 1].position()));
  return best;
}

TEST(TebPlanner, GoesAroundANewObstacleOnTheReference) {
  TebOptions o;
  TebPlanner planner(o);
  LocalProblem p = straightProblem();
  p.obstacles.push_back({{1.0, 0.0}, 0.15, {0, 0}});
  const LocalPlan plan = planner.plan(p);
  expectSound(p, plan, o);
  double widest = 0;
  for (const auto& q : plan.poses) widest = std::max(widest, std::abs(q.y));
  EXPECT_GT(widest, 0.3);  // it left the reference to pass the obstacle
  // Between poses too, within the separation bound's documented intrusion (R - sqrt(R^2 - (d/2)^2)).
  const double R = 0.15 + p.clearance, half = 0.5 * o.max_pose_separation;
  EXPECT_GE(closestApproach(plan, {1.0, 0.0}), std::sqrt(R * R - half * half) - 1e-3);
  EXPECT_NEAR(plan.poses.back().y, 0, 1e-6);  // the end stays on the reference
  EXPECT_GT(plan.poses.back().x, 1.0 + R);    // beyond the obstacle
}

TEST(TebPlanner, KeepsClearOfAWallTheCarIsHeadingFor) {
  // The car drives at speed toward a wall whose face is y = 0.6, its reference along +x: turning
  // onto the reference it would come closer than the clearance without the wall's constraint.
  TebOptions o;
  LocalProblem p = straightProblem();
  p.start = {0, 0, 1.3};
  p.v = 0.5;
  auto highest = [](const LocalPlan& plan) {
    double y = -1;
    for (const auto& q : plan.poses) y = std::max(y, q.y);
    return y;
  };
  const double limit = 0.6 - p.clearance;
  const LocalPlan free = TebPlanner(o).plan(p);
  ASSERT_TRUE(free.ok()) << free.message;
  ASSERT_GT(highest(free), limit + 0.02);  // without the wall the band crosses the clearance
  p.walls.push_back({{0, -1}, -0.6});
  const LocalPlan plan = TebPlanner(o).plan(p);
  expectSound(p, plan, o);  // includes every pose's clearance from the face
  EXPECT_LE(highest(plan), limit + 1e-6);
}

TEST(TebPlanner, KeepsClearOfAMovingObstacleAtThePredictedTimes) {
  TebOptions o;
  TebPlanner planner(o);
  LocalProblem p = straightProblem();
  // Crosses the reference at x = 1.2 from below at 0.3 m/s: it is there when the car would be.
  p.obstacles.push_back({{1.2, -1.0}, 0.1, {0, 0.3}});
  LocalPlan plan = planner.plan(p);
  expectSound(p, plan, o);
  // Drive a few cycles: every band keeps the clearance at its own predicted times.
  for (int cycle = 0; cycle < 10; ++cycle) {
    driveOneCycle(p, plan);
    p.obstacles[0].center = p.obstacles[0].center + p.obstacles[0].velocity * 0.05;
    plan = planner.plan(p);
    expectSound(p, plan, o);
  }
}

// The smallest time-indexed gap between a band and an obstacle's prediction (m, beyond the clearance).
double smallestTimedGap(const LocalPlan& plan, const LocalObstacle& ob, double clearance) {
  double t = 0, best = 1e9;
  for (std::size_t i = 0; i < plan.poses.size(); ++i) {
    if (i > 0) t += plan.dt[i - 1];
    best = std::min(best, (plan.poses[i].position() - ob.centerAt(t)).norm() - ob.radiusAt(t) - clearance);
  }
  return best;
}

// A mover predicted to cross the reference where the car would be: the free band would meet it (so
// the crossing is real), the planned one keeps the clearance from the prediction at every pose's own
// time, by waiting (arriving at the crossing after it passed) or by a detour (leaving the reference).
TEST(TebPlanner, APredictedCrossingMakesTheBandWaitOrDetour) {
  TebOptions o;
  TebPlanner planner(o);
  LocalProblem p = straightProblem();
  const LocalPlan free = planner.plan(p);
  ASSERT_TRUE(free.ok());
  // Where the free band is at 2 s, a mover coming up from below at 0.4 m/s arrives at 2 s.
  double t = 0;
  std::size_t at = 0;
  while (at + 1 < free.poses.size() && t + free.dt[at] <= 2.0) t += free.dt[at++];
  const double x = free.poses[at].x;
  const LocalObstacle mover{{x, -0.8}, 0.1, {0, 0.4}};
  ASSERT_LT(smallestTimedGap(free, mover, p.clearance), -0.2) << "the free band should meet the mover";
  p.obstacles.push_back(mover);
  const LocalPlan plan = planner.plan(p);
  expectSound(p, plan, o);
  EXPECT_GE(smallestTimedGap(plan, mover, p.clearance), -1e-3);
  double widest = 0, timeAtCrossing = 0, s = 0;
  for (std::size_t i = 0; i < plan.poses.size(); ++i) {
    if (i > 0) s += plan.dt[i - 1];
    widest = std::max(widest, std::abs(plan.poses[i].y));
    if (plan.poses[i].x <= x) timeAtCrossing = s;
  }
  const bool detoured = widest > 0.3, waited = timeAtCrossing > t + 0.5;
  EXPECT_TRUE(detoured || waited) << "widest " << widest << " m, at the crossing after " << timeAtCrossing << " s";
}

// An obstacle whose prediction grows (seen a while ago): the band keeps the clearance from the grown
// disc at each pose's time, so it passes farther away than from the same obstacle seen now. (The
// band's end stays on the reference: a disc that grows over it leaves no feasible band.)
TEST(TebPlanner, AGrowingPredictionIsPassedFartherAway) {
  TebOptions o;
  TebPlanner planner(o);
  LocalProblem p = straightProblem();
  p.obstacles.push_back({{1.0, 0.35}, 0.1, {0, 0}});
  const LocalPlan now = planner.plan(p);
  expectSound(p, now, o);
  p.obstacles[0].growth = 0.1;
  const LocalPlan grown = planner.plan(p);
  expectSound(p, grown, o);
  EXPECT_GE(smallestTimedGap(grown, p.obstacles[0], p.clearance), -1e-3);
  LocalObstacle seenNow = p.obstacles[0];
  seenNow.growth = 0;
  EXPECT_GT(smallestTimedGap(grown, seenNow, p.clearance), smallestTimedGap(now, seenNow, p.clearance) + 0.1);
}

TEST(TebPlanner, AWarmCycleTakesFewerIterationsThanACold) {
  TebOptions o;
  int warmTotal = 0, coldTotal = 0;
  for (int variant = 0; variant < 3; ++variant) {
    TebPlanner warm(o);
    LocalProblem p = straightProblem();
    p.obstacles.push_back({{1.0 + 0.3 * variant, 0.05 * variant}, 0.1, {0, 0}});
    LocalPlan plan = warm.plan(p);
    ASSERT_TRUE(plan.ok()) << plan.message;
    for (int cycle = 0; cycle < 5; ++cycle) {
      driveOneCycle(p, plan);
      plan = warm.plan(p);
      ASSERT_TRUE(plan.ok()) << plan.message;
      TebPlanner cold(o);
      const LocalPlan fresh = cold.plan(p);
      ASSERT_TRUE(fresh.ok()) << fresh.message;
      warmTotal += plan.iterations;
      coldTotal += fresh.iterations;
    }
  }
  std::printf("iterations over 15 cycles: warm %d, cold %d\n", warmTotal, coldTotal);
  EXPECT_LT(warmTotal, coldTotal);
}

// The objective's per-pose terms count the time each pose stands for. As plain per-pose sums they
// rewarded bunching the poses where the terms are small: with the sample count pinned (as in
// bench_teb) and the reference-following term on, the first intervals sat at dt_min (poses 1 cm
// apart), the car passed several poses per control period, and each next start was far from feasible.
TEST(TebPlanner, PinnedBandsKeepTheirPosesSpreadOut) {
  TebOptions o;
  o.dt_ref = 0.1;
  o.dt_hysteresis = 0.03;
  o.min_samples = o.max_samples = 50;
  o.max_global_plan_lookahead_dist = 2.4;
  o.weight_viapoint = 10;
  TebPlanner planner(o);
  LocalProblem p = straightProblem();
  p.reference = straightReference(0, 10);
  p.obstacles.push_back({{1.6, 0.03}, 0.08, {0, 0}});  // on the reference: the band must detour
  double shortest = 1e9;
  for (int cycle = 0; cycle < 20; ++cycle) {
    const LocalPlan plan = planner.plan(p);
    ASSERT_TRUE(plan.ok()) << plan.message;
    if (cycle >= 5)  // past the start from rest
      for (std::size_t k = 1; k + 1 < plan.dt.size(); ++k) shortest = std::min(shortest, plan.dt[k]);
    driveOneCycle(p, plan);
  }
  std::printf("shortest inner interval over cycles 5-19: %.3f s (dt_ref %.2f, dt_min %.2f)\n", shortest, o.dt_ref,
              o.dt_min);
  EXPECT_GT(shortest, 0.4 * o.dt_ref);
}

TEST(TebPlanner, SameInputSameBand) {
  TebOptions o;
  LocalProblem p = straightProblem();
  p.obstacles.push_back({{1.0, 0.05}, 0.1, {0, 0}});
  p.obstacles.push_back({{1.5, -1.0}, 0.1, {0.0, 0.2}});
  const LocalPlan a = TebPlanner(o).plan(p), b = TebPlanner(o).plan(p);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].x, b.poses[i].x);
    EXPECT_EQ(a.poses[i].y, b.poses[i].y);
    EXPECT_EQ(a.poses[i].theta, b.poses[i].theta);
  }
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.omega, b.omega);
}

TEST(TebPlanner, AnInfeasibleProblemIsAStatusAndAStop) {
  TebOptions o;
  TebPlanner planner(o);
  LocalProblem p = straightProblem();
  p.obstacles.push_back({{0.0, 0.0}, 0.5, {0, 0}});  // the car sits deep inside an obstacle
  LocalPlan plan;
  ASSERT_NO_THROW(plan = planner.plan(p));
  EXPECT_FALSE(plan.ok());
  EXPECT_EQ(plan.v, 0.0);
  EXPECT_EQ(plan.omega, 0.0);
  EXPECT_FALSE(plan.message.empty());
}

TEST(TebPlanner, InvalidInputThrows) {
  TebPlanner planner{TebOptions{}};
  LocalProblem p = straightProblem();
  p.reference.clear();
  EXPECT_THROW(planner.plan(p), Error);
  p = straightProblem();
  p.start.x = std::nan("");
  EXPECT_THROW(planner.plan(p), Error);
  p = straightProblem();
  p.obstacles.push_back({{1, std::nan("")}, 0.1, {}});
  EXPECT_THROW(planner.plan(p), Error);
  p = straightProblem();
  p.reference[3].y = INFINITY;
  EXPECT_THROW(planner.plan(p), Error);
  p = straightProblem();
  p.walls.push_back({{0, 2}, 1.0});  // not a unit normal
  EXPECT_THROW(planner.plan(p), Error);
}

TEST(TebPlanner, ArrivedAtTheGoalIsAStop) {
  TebPlanner planner{TebOptions{}};
  LocalProblem p = straightProblem();
  p.reference = {{0, 0, 0}};
  p.reference_ends_at_goal = true;
  const LocalPlan plan = planner.plan(p);
  EXPECT_TRUE(plan.ok());
  EXPECT_EQ(plan.v, 0.0);
  EXPECT_EQ(plan.omega, 0.0);
}

namespace {

// A random local problem: a reference arc from near the car, obstacles on it (static), beside it and
// crossing it (moving), none within braking reach of the car, so a feasible band exists.
LocalProblem randomProblem(Random& rng) {
  LocalProblem p;
  const double heading = rng.uniform(-kPi, kPi), curvature = rng.uniform(-0.4, 0.4);
  Pose2 r{rng.uniform(-2, 2), rng.uniform(-2, 2), heading};
  for (double s = 0; s <= 4.0; s += 0.1) {
    p.reference.push_back(r);
    r = {r.x + 0.1 * std::cos(r.theta), r.y + 0.1 * std::sin(r.theta), r.theta + 0.1 * curvature};
  }
  const Pose2& r0 = p.reference.front();
  const Vec2 normal0{-std::sin(r0.theta), std::cos(r0.theta)};
  const double lateral = rng.uniform(-0.1, 0.1);
  p.start = {r0.x + normal0.x * lateral, r0.y + normal0.y * lateral, r0.theta + rng.uniform(-0.3, 0.3)};
  p.v = rng.uniform(0, 0.4);
  p.omega = rng.uniform(-0.2, 0.2);
  p.reference_ends_at_goal = rng.uniform() < 0.2;
  auto refAt = [&](double s) { return p.reference[std::min(p.reference.size() - 1, std::size_t(s / 0.1))]; };
  const int onRef = int(rng.uniform(0, 2.99)), beside = int(rng.uniform(0, 3.99)), moving = int(rng.uniform(0, 2.99));
  for (int j = 0; j < onRef; ++j) {  // on the reference, one every metre from 1 m on
    const Pose2 q = refAt(1.0 + j * 1.2 + rng.uniform(0, 0.3));
    const double off = rng.uniform(-0.08, 0.08);
    p.obstacles.push_back({{q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off}, rng.uniform(0.05, 0.12), {}});
  }
  for (int j = 0; j < beside; ++j) {  // beside it, leaving a lane of 0.9 m or more
    const Pose2 q = refAt(rng.uniform(0.5, 3.5));
    const double off = (rng.uniform() < 0.5 ? -1 : 1) * rng.uniform(1.0, 1.6);
    p.obstacles.push_back({{q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off}, rng.uniform(0.05, 0.15), {}});
  }
  for (int j = 0; j < moving; ++j) {  // crossing it, slower than the car
    const Pose2 q = refAt(rng.uniform(1.5, 3.0));
    const double side = rng.uniform() < 0.5 ? -1 : 1, speed = rng.uniform(0.05, 0.25), off = side * rng.uniform(0.8, 1.5);
    p.obstacles.push_back({{q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off},
                           0.08,
                           {std::sin(q.theta) * side * speed, -std::cos(q.theta) * side * speed}});
  }
  p.vehicle.v_max = 0.5;
  p.vehicle.omega_max = 1.0;
  p.clearance = 0.25;
  return p;
}

}  // namespace

TEST(TebPlanner, RandomProblemsGiveSoundBands) {
  TebOptions o;
  TebPlanner planner(o);
  Random rng(2024);
#ifdef __SANITIZE_ADDRESS__
  // Under ASan+UBSan (CI) the first 100 of the same seeded sequence: each problem is a cold Ipopt solve
  // (docs/teb.md), and ASan intercepts MUMPS's many allocations: 1000 take over ten minutes there.
  constexpr int kProblems = 100;
#else
  constexpr int kProblems = 1000;
#endif
  int ok = 0, unsound = 0;
  for (int i = 0; i < kProblems; ++i) {
    const LocalProblem p = randomProblem(rng);
    planner.reset();
    const LocalPlan plan = planner.plan(p);
    if (!plan.ok()) continue;
    ++ok;
    const auto bad = test::checkPlan(p, plan, o);
    if (!bad.empty()) {
      ++unsound;
      ADD_FAILURE() << "problem " << i << ": " << bad.front() << " (" << bad.size() << " violations)";
    }
  }
  std::printf("random problems: %d of %d Ok, %d unsound\n", ok, kProblems, unsound);
  EXPECT_EQ(unsound, 0);
  EXPECT_GE(ok, kProblems * 95 / 100);
}
