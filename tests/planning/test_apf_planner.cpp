// The APF baseline: Khatib's potentials and their gradients, the options section, and the planner in
// an empty room, around a box, and in the paper's room; its known local minimum in front of a box
// dead ahead is reported as a deadlock, not hidden.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/common/random.h"
#include "lightnav/planning/apf/apf_controller.h"
#include "lightnav/planning/apf/apf_options.h"
#include "lightnav/planning/apf/apf_potential.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/rollout.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/world/scenario_loader.h"
#include "baseline_test_support.h"

using namespace lightnav;
using namespace lightnav::planning;
using namespace lightnav::testutil;

namespace {

constexpr double kCarHalfWidth = 0.10;  // the paper room's car is 0.30 x 0.20 m

// A 1 m box between start (-3, 0) and goal (3, 0), its centre `offset` off the straight line.
PlanningProblem oneBoxRoom(double offset) {
  PlanningProblem p;
  p.start = {-3, 0, 0};
  p.goal = {3, 0};
  p.obstacles.push_back({OrientedRect{{0, offset}, 1.0, 1.0, 0.0}, false});
  return p;
}

PlanResult planApf(const PlanningProblem& p, const Config& cfg = Config()) { return makePlanner("apf", cfg)->plan(p); }

}  // namespace

TEST(ApfPotential, FootprintDistanceIsExactWithAnOutwardUnitGradient) {
  const MapObstacle box{OrientedRect{{1.0, -0.5}, 1.2, 0.6, 0.7}, false};
  const MapObstacle disc{OrientedRect{{-1.0, 1.0}, 0.8, 0.8, 0.0}, true};
  Random rng(7);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 q{rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const FootprintDistance fb = footprintDistance(box, q);
    EXPECT_NEAR(fb.distance, pointRectDistance(q, box.rect), 1e-12);
    EXPECT_NEAR(fb.gradient.norm(), 1.0, 1e-12);
    EXPECT_NEAR(footprintDistance(disc, q).distance, std::max(0.0, (q - disc.rect.center).norm() - 0.4), 1e-12);
    if (fb.distance > 1e-3) {  // outside, the gradient is the derivative of the distance
      const double h = 1e-6;
      const double gx = (pointRectDistance({q.x + h, q.y}, box.rect) - pointRectDistance({q.x - h, q.y}, box.rect)) / (2 * h);
      const double gy = (pointRectDistance({q.x, q.y + h}, box.rect) - pointRectDistance({q.x, q.y - h}, box.rect)) / (2 * h);
      EXPECT_NEAR(fb.gradient.x, gx, 1e-5);
      EXPECT_NEAR(fb.gradient.y, gy, 1e-5);
    }
  }
  // Inside: pushes out through the nearest face (the box's local +y face here).
  const Vec2 inside = box.rect.center + Vec2{-std::sin(0.7), std::cos(0.7)} * 0.25;
  const FootprintDistance fi = footprintDistance(box, inside);
  EXPECT_EQ(fi.distance, 0.0);
  EXPECT_NEAR(fi.gradient.x, -std::sin(0.7), 1e-12);
  EXPECT_NEAR(fi.gradient.y, std::cos(0.7), 1e-12);
}

TEST(ApfPotential, GradientMatchesFiniteDifferencesOfThePotential) {
  PlanningProblem p = emptyRoom();
  p.obstacles.push_back({OrientedRect{{0.5, 0.3}, 1.0, 0.5, 0.4}, false});
  p.obstacles.push_back({OrientedRect{{-1.5, -1.0}, 0.6, 0.6, 0.0}, true});
  ApfOptions o;
  const ApfPotential field(o, p);
  Random rng(3);
  int checked = 0, repelled = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 q{rng.uniform(-4.7, 4.7), rng.uniform(-4.7, 4.7)};
    bool skip = false;  // away from the clamp, from the footprints and from the kink inside them
    for (const auto& ob : p.obstacles) skip |= footprintDistance(ob, q).distance - p.vehicle.safe_radius < 2 * o.min_distance;
    if (skip) continue;
    const PotentialSample s = field.evaluate(q);
    const double h = 1e-6;
    const double gx = (field.evaluate({q.x + h, q.y}).potential() - field.evaluate({q.x - h, q.y}).potential()) / (2 * h);
    const double gy = (field.evaluate({q.x, q.y + h}).potential() - field.evaluate({q.x, q.y - h}).potential()) / (2 * h);
    const double scale = std::max(1.0, s.gradient().norm());
    EXPECT_NEAR(s.gradient().x, gx, 1e-5 * scale) << q.x << " " << q.y;
    EXPECT_NEAR(s.gradient().y, gy, 1e-5 * scale) << q.x << " " << q.y;
    ++checked;
    repelled += s.u_rep > 0;
  }
  EXPECT_GT(checked, 2000);
  EXPECT_GT(repelled, 200);  // the repulsive term was exercised, not only the attractive one
}

TEST(ApfPotential, AttractionIsQuadraticInsideTheSwitchDistanceConicOutsideAndContinuous) {
  PlanningProblem p = emptyRoom();
  ApfOptions o;
  o.walls = false;
  o.k_att = 2.0;
  o.switch_distance = 1.5;
  const ApfPotential field(o, p);
  const Vec2 dir{0.6, 0.8};
  const PotentialSample in = field.evaluate(p.goal + dir * 1.0);
  EXPECT_NEAR(in.u_att, 0.5 * 2.0 * 1.0, 1e-12);
  EXPECT_NEAR(in.grad_att.norm(), 2.0 * 1.0, 1e-12);
  const PotentialSample out = field.evaluate(p.goal + dir * 4.0);
  EXPECT_NEAR(out.grad_att.norm(), 2.0 * 1.5, 1e-12);  // constant pull k_att d* far away
  EXPECT_NEAR(out.u_att, 2.0 * 1.5 * 4.0 - 0.5 * 2.0 * 1.5 * 1.5, 1e-12);
  const PotentialSample a = field.evaluate(p.goal + dir * (1.5 - 1e-9)), b = field.evaluate(p.goal + dir * (1.5 + 1e-9));
  EXPECT_NEAR(a.u_att, b.u_att, 1e-8);
  EXPECT_NEAR(a.grad_att.x, b.grad_att.x, 1e-8);
  EXPECT_NEAR(a.grad_att.y, b.grad_att.y, 1e-8);
  EXPECT_EQ(out.u_rep, 0.0);
}

TEST(ApfPotential, RepulsionFollowsKhatibWithinTheInfluenceDistanceOnly) {
  PlanningProblem p = emptyRoom();
  p.obstacles.push_back({OrientedRect{{0, 0}, 1.0, 1.0, 0.0}, false});
  ApfOptions o;
  const ApfPotential field(o, p);
  const double rs = p.vehicle.safe_radius;
  const double rho = 0.3;  // the point is rho beyond the safety margin, right of the box
  const PotentialSample s = field.evaluate({0.5 + rs + rho, 0});
  const double a = 1 / rho - 1 / o.influence;
  EXPECT_NEAR(s.u_rep, 0.5 * o.k_rep * a * a, 1e-12);
  EXPECT_NEAR(s.grad_rep.x, -o.k_rep * a / (rho * rho), 1e-12);  // the force pushes away (+x)
  EXPECT_NEAR(s.grad_rep.y, 0.0, 1e-12);
  EXPECT_EQ(field.evaluate({0.5 + rs + o.influence + 0.01, 0}).u_rep, 0.0);
  // Inside the margin the force stays finite and outward.
  const PotentialSample deep = field.evaluate({0.55, 0});
  EXPECT_TRUE(std::isfinite(deep.grad_rep.x));
  EXPECT_LT(deep.grad_rep.x, 0.0);
}

TEST(ApfOptions, LoadsEveryKeyAndRejectsUnknownOnes) {
  const ApfOptions d = ApfOptions::load(Config());
  EXPECT_EQ(d.k_rep, ApfOptions{}.k_rep);
  const Config cfg = Config::fromText(
      "[planner.apf]\ndt = 0.02\nk_att = 2\nswitch_distance = 1.5\nk_rep = 0.1\ninfluence = 0.6\nmin_distance = 0.02\n"
      "walls = false\nk_heading = 3\ngoal_slowdown = 0.4\nfinal_turn_gain = 1\n", "test.ini");
  const ApfOptions o = ApfOptions::load(cfg);
  EXPECT_EQ(o.dt, 0.02);
  EXPECT_EQ(o.k_att, 2.0);
  EXPECT_EQ(o.switch_distance, 1.5);
  EXPECT_EQ(o.k_rep, 0.1);
  EXPECT_EQ(o.influence, 0.6);
  EXPECT_EQ(o.min_distance, 0.02);
  EXPECT_FALSE(o.walls);
  EXPECT_EQ(o.k_heading, 3.0);
  EXPECT_EQ(o.goal_slowdown, 0.4);
  EXPECT_EQ(o.final_turn_gain, 1.0);
  expectUnknownKeyRejected([] { ApfOptions::load(Config::fromText("[planner.apf]\nk_repp = 1\n", "typo.ini")); }, "k_repp",
                           "k_rep");
  EXPECT_THROW(ApfOptions::load(Config::fromText("[planner.apf]\ninfluence = 0.5\nmin_distance = 0.5\n", "x.ini")), Error);
  EXPECT_THROW(ApfOptions::load(Config::fromText("[planner.apf]\nk_att = 0\n", "x.ini")), Error);
  // The registry validates the section too, so a typo fails before any run.
  EXPECT_THROW(validatePlannerSections(Config::fromText("[planner.apf]\nkheading = 1\n", "x.ini")), Error);
}

TEST(ApfPlanner, ReachesTheGoalInAnEmptyRoom) {
  const PlanningProblem p = emptyRoom();
  const PlanResult r = planApf(p);
  ASSERT_TRUE(r.reached()) << r.message;
  expectWithinLimits(p, r);
  // Nothing repels in the middle of an empty room: close to the straight line.
  EXPECT_LE(r.pathLength(), 1.05 * (p.goal - p.start.position()).norm());
  EXPECT_GE(minCentreClearance(p, r), p.vehicle.safe_radius);
}

TEST(ApfPlanner, ReachesTheGoalAroundABoxWhoseMarginBlocksTheStraightLine) {
  const PlanningProblem p = oneBoxRoom(0.6);  // the line y = 0 passes 0.1 m under the box: inside r_s
  const PlanResult r = planApf(p);
  ASSERT_TRUE(r.reached()) << r.message;
  expectWithinLimits(p, r);
  EXPECT_GT(minCentreClearance(p, r), kCarHalfWidth);
  // Repulsion alone keeps the centre out of the safety margin here.
  EXPECT_GE(minCentreClearance(p, r), 0.9 * p.vehicle.safe_radius);
}

TEST(ApfPlanner, StallsInFrontOfABoxDeadAheadAndSaysSo) {
  // The textbook local minimum: the goal straight behind a flat face. Honest APF cannot get past.
  const PlanningProblem p = oneBoxRoom(0.0);
  const PlanResult r = planApf(p);
  EXPECT_EQ(r.status, PlanStatus::Deadlock);
  EXPECT_NE(r.message.find("local minimum"), std::string::npos) << r.message;
  EXPECT_LT(r.trajectory.back().pose.x, -0.5);  // stopped on the near side of the box
  EXPECT_GT(minCentreClearance(p, r), kCarHalfWidth);
}

TEST(ApfPlanner, ReachesAllPaperRoomTargetsInsideTheRoomAndClearOfTheTables) {
  const world::Scenario s = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini");
  auto planner = makePlanner("apf", s.config);
  for (const auto& t : s.targets) {
    const PlanningProblem p = problemFromScenario(s, t);
    const PlanResult r = planner->plan(p);
    ASSERT_TRUE(r.reached()) << t.name << ": " << r.message;
    expectWithinLimits(p, r);
    EXPECT_GT(minCentreClearance(p, r), kCarHalfWidth + 0.1) << t.name;
    for (const auto& smp : r.trajectory) {
      EXPECT_GT(smp.pose.x, p.room.min_x);
      EXPECT_LT(smp.pose.x, p.room.max_x);
      EXPECT_GT(smp.pose.y, p.room.min_y);
      EXPECT_LT(smp.pose.y, p.room.max_y);
    }
  }
}

TEST(ApfPlanner, ItsControllerReproducesThePlanAndThePlanIsDeterministic) {
  const PlanningProblem p = oneBoxRoom(0.6);
  auto planner = makePlanner("apf", Config());
  const PlanResult a = planner->plan(p), b = planner->plan(p);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  auto controller = planner->makeController(p, a);
  const PlanResult c = rollout(*controller, p, RolloutOptions{ApfOptions{}.dt});
  ASSERT_EQ(a.trajectory.size(), c.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].pose.x, b.trajectory[i].pose.x);
    EXPECT_EQ(a.trajectory[i].pose.y, c.trajectory[i].pose.y);
    EXPECT_EQ(a.trajectory[i].omega, c.trajectory[i].omega);
  }
}

TEST(ApfController, TurnsInPlaceWhenTheForcePointsBehindAndToTheGoalHeadingAtTheGoal) {
  PlanningProblem p = emptyRoom();
  ApfController c(ApfOptions{}, p);
  // Facing away from the goal: no forward motion, full turn.
  const ControlOutput away = c.compute({0, Pose2{-3, -2, kPi}, 0, 0});
  EXPECT_EQ(away.v, 0.0);
  EXPECT_EQ(std::abs(away.omega), p.vehicle.omega_max);
  p.goal_yaw = 1.0;
  ApfController at(ApfOptions{}, p);
  const ControlOutput turn = at.compute({0, Pose2{3, 2, 0.0}, 0, 0});
  EXPECT_EQ(turn.v, 0.0);
  EXPECT_GT(turn.omega, 0.0);
}
