// The CLF-CBF-QP-SRP planner on the paper's room: reaches all four targets, keeps every h_i >= 0
// (forward invariance), drives a path close to the exact shortest path around the SRP circles, and
// the paper's literal formulation deadlocks as the prototypes measured.
#include <gtest/gtest.h>

#include "lightnav/common/random.h"
#include "lightnav/planning/cbf/clf_cbf_qp.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/rollout.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/shortest_path.h"
#include "lightnav/planning/srp.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;
using namespace lightnav::planning;

namespace {

const std::string kPaperRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";

double minBarrierAlong(const PlanResult& r, const std::vector<Circle>& circles) {
  double h = INFINITY;
  for (const auto& s : r.trajectory) h = std::min(h, minSrpBarrier(circles, s.pose.position()));
  return h;
}

bool insideRoomMargin(const PlanResult& r, const RoomBounds& room, double margin) {
  for (const auto& s : r.trajectory) {
    const auto& p = s.pose;
    if (p.x < room.min_x + margin - 1e-9 || p.x > room.max_x - margin + 1e-9 || p.y < room.min_y + margin - 1e-9 ||
        p.y > room.max_y - margin + 1e-9)
      return false;
  }
  return true;
}

PlanResult planWith(const world::Scenario& s, const std::string& target, const std::vector<world::ConfigOverride>& sets = {}) {
  Config cfg = s.config;
  for (const auto& o : sets) cfg.set(o.section, o.key, o.value);
  auto planner = makePlanner("cbf", cfg);
  return planner->plan(problemFromScenario(s, *s.findTarget(target)));
}

}  // namespace

TEST(CbfPlanner, PaperRoomAllTargetsReachedSafelyAndNearShortest) {
  const world::Scenario s = world::loadScenario(kPaperRoom);
  for (const auto& t : s.targets) {
    const PlanningProblem problem = problemFromScenario(s, t);
    const auto circles = srpCircles(problem.obstacles, problem.vehicle.safe_radius);
    const PlanResult r = planWith(s, t.name);
    ASSERT_TRUE(r.reached()) << t.name << ": " << r.message;
    EXPECT_EQ(r.infeasible_steps, 0) << t.name;
    EXPECT_GT(minBarrierAlong(r, circles), 0.0) << t.name;
    EXPECT_TRUE(insideRoomMargin(r, problem.room, problem.vehicle.safe_radius)) << t.name;
    const ShortestPath exact = shortestSrpPath(problem);
    ASSERT_TRUE(exact.found()) << t.name << ": " << toString(exact.status);
    const double shortest = exact.length;
    EXPECT_LE(r.pathLength(), 1.10 * shortest) << t.name << " shortest " << shortest;
    EXPECT_GE(r.pathLength(), shortest - problem.goal_tolerance) << t.name;
    for (const auto& smp : r.trajectory) {
      ASSERT_TRUE(std::isfinite(smp.v) && std::isfinite(smp.omega));
      EXPECT_GE(smp.v, 0.0);
      EXPECT_LE(smp.v, problem.vehicle.v_max + 1e-12);
      EXPECT_LE(std::abs(smp.omega), problem.vehicle.omega_max + 1e-12);
    }
  }
}

TEST(CbfPlanner, LiteralPaperFormulationDeadlocksInFrontOfTheFirstTable) {
  const world::Scenario s = world::loadScenario(kPaperRoom);
  for (const auto& t : s.targets) {
    const PlanResult r = planWith(s, t.name, {{"planner.cbf", "barrier_point", "center"}, {"planner.cbf", "heading_reference", "fixed"}});
    EXPECT_EQ(r.status, PlanStatus::Deadlock) << t.name;
    EXPECT_LT(r.pathLength(), 1.0) << t.name;
    // Still safe: the deadlock is a stop, not a collision.
    const auto problem = problemFromScenario(s, t);
    EXPECT_GT(minBarrierAlong(r, srpCircles(problem.obstacles, problem.vehicle.safe_radius)), 0.0);
  }
}

TEST(CbfPlanner, IpoptSolverGivesTheSamePlan) {
  const world::Scenario s = world::loadScenario(kPaperRoom);
  const PlanResult a = planWith(s, "t1");
  const PlanResult b = planWith(s, "t1", {{"planner.cbf", "solver", "ipopt"}});
  ASSERT_TRUE(b.reached());
  EXPECT_NEAR(a.pathLength(), b.pathLength(), 0.01);
  EXPECT_NEAR((a.trajectory.back().pose.position() - b.trajectory.back().pose.position()).norm(), 0.0, 0.02);
}

// 60 random rooms of 9 rectangles (overlaps allowed, so pockets occur): every rollout keeps every
// h_i >= 0 and stays in the room, guided or not; the sub-goal guide resolves most deadlocks of the
// purely local controller (measured: 50 of 60 reached guided, 27 of 60 unguided; some goals here
// sit in pockets of overlapping obstacles).
TEST(CbfPlanner, ForwardInvarianceInRandomRoomsAndTheGuideResolvesDeadlocks) {
  Random rng(17);
  int reachedGuided = 0, reachedLocal = 0;
  const int rooms = 60;
  Config local;
  local.set("planner.cbf", "guide", "none");
  for (int k = 0; k < rooms; ++k) {
    PlanningProblem p;
    p.room = {-5, 5, -5, 5};
    p.start = {-4, -4, rng.uniform(-3, 3)};
    p.goal = {rng.uniform(0, 4), rng.uniform(0, 4)};
    for (int i = 0; i < 9; ++i) {
      const OrientedRect r{{rng.uniform(-3.5, 3.5), rng.uniform(-3.5, 3.5)}, rng.uniform(0.3, 1.2), rng.uniform(0.3, 1.2), rng.uniform(-1.5, 1.5)};
      const Circle c{r.center, std::hypot(r.length / 2, r.width / 2) + p.vehicle.safe_radius};
      // Keep start and goal outside every safety circle.
      if (srpBarrier(c, p.start.position()) <= 0.05 || srpBarrier(c, p.goal) <= 0.05) continue;
      p.obstacles.push_back({r, false});
    }
    const auto circles = srpCircles(p.obstacles, p.vehicle.safe_radius);
    for (const bool guided : {true, false}) {
      const PlanResult r = makePlanner("cbf", guided ? Config() : local)->plan(p);
      (guided ? reachedGuided : reachedLocal) += r.reached() ? 1 : 0;
      EXPECT_GE(minBarrierAlong(r, circles), 0.0) << "room " << k;
      EXPECT_TRUE(insideRoomMargin(r, p.room, p.vehicle.safe_radius)) << "room " << k;
    }
  }
  EXPECT_GE(reachedGuided, 45);
  EXPECT_GE(reachedGuided, reachedLocal + 15);
}

TEST(CbfController, InfeasibleStateGetsTheSafeFallbackNeverNaN) {
  // Start inside a safety circle (h < 0) heading at the obstacle: the hard CBF plus v >= 0 and the
  // turn-rate bound cannot all hold; the controller stops and turns instead.
  PlanningProblem p;
  p.start = {0, -0.9, kPi / 2};
  p.goal = {0, 3};
  p.obstacles.push_back({{{0, 0}, 1.0, 1.0, 0}, false});
  CbfOptions o;
  o.cbf_rate = 50;  // demands a fast recovery the bounds cannot give
  ClfCbfController c(o, p);
  const ControlOutput u = c.compute({0, p.start, 0, 0});
  EXPECT_TRUE(u.fallback);
  EXPECT_EQ(u.v, 0.0);
  EXPECT_TRUE(std::isfinite(u.omega));
}
