// The cbf planner's guide route on the geometry its barriers enforce: a gap the preferred margin
// closes but the look-ahead barrier passes still carries the route (before, no route was found and
// the controller, aiming straight at the goal, deadlocked in front of it), and a goal no route
// reaches on that geometry is reported at once as no_path, without a rollout.
#include <gtest/gtest.h>

#include "lightnav/planning/cbf/clf_cbf_qp.h"
#include "lightnav/planning/grid_route.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/shortest_path.h"
#include "lightnav/planning/srp.h"
#include "lightnav/world/room_generator.h"

using namespace lightnav;
using namespace lightnav::planning;

namespace {

MapObstacle disc(double x, double y, double radius) { return {OrientedRect{{x, y}, 2 * radius, 2 * radius, 0.0}, true}; }

// Two discs (r_O = 0.4) whose SRP circles leave `gap` between them, walls touching their outer sides:
// the only way from the upper left to the upper right is through the gap.
PlanningProblem gapBetweenTwoCircles(double gap) {
  PlanningProblem p;
  const double rO = 0.4, yc = rO + p.vehicle.safe_radius + gap / 2;
  p.room = {-3, 3, -(yc + rO), yc + rO};
  p.start = {-1.6, 0.7, 0.0};
  p.goal = {1.6, 0.7};
  p.obstacles = {disc(0, yc, rO), disc(0, -yc, rO)};
  return p;
}

Config withGuide(const std::string& guide) {
  Config c;
  c.set("planner.cbf", "guide", guide);
  return c;
}

}  // namespace

TEST(CbfGuide, RouteThroughAGapTheMarginClosesButTheBarrierPasses) {
  // SRP gap 0.4 m (what the room generator guarantees): the look-ahead barrier's circles (grown by
  // 0.15 m) leave 0.1 m, the preferred margin (0.1 m more each side) none.
  const PlanningProblem p = gapBetweenTwoCircles(0.4);
  const CbfOptions o;
  GridRouteRequest preferred;
  preferred.start = p.start.position();
  preferred.goal = p.goal;
  preferred.room = p.room;
  const double grow = o.lookahead + o.guide_margin;
  for (Circle c : srpCircles(p.obstacles, p.vehicle.safe_radius)) {
    c.radius += grow;
    preferred.circles.push_back(c);
  }
  preferred.wall_margin = p.vehicle.safe_radius + grow;
  ASSERT_FALSE(gridRoute(preferred).has_value()) << "the margin must close the gap for this test";

  // Without a route the controller aims straight at the goal (guide = none, what a failed route
  // search fell back to): it stalls against the upper circle and the wall.
  const PlanResult direct = makePlanner("cbf", withGuide("none"))->plan(p);
  EXPECT_EQ(direct.status, PlanStatus::Deadlock) << direct.message;

  ClfCbfController controller(o, p);
  EXPECT_FALSE(controller.noPath());
  ASSERT_GE(controller.guideRoute().size(), 2u);
  const PlanResult r = makePlanner("cbf", withGuide("grid"))->plan(p);
  ASSERT_TRUE(r.reached()) << r.message;
  const auto circles = srpCircles(p.obstacles, p.vehicle.safe_radius);
  for (const TrajectorySample& s : r.trajectory) EXPECT_GE(minSrpBarrier(circles, s.pose.position()), 0.0);
  // It went through the gap: somewhere between the circles, near y = 0.
  bool throughGap = false;
  for (const TrajectorySample& s : r.trajectory) throughGap |= std::abs(s.pose.x) < 0.05 && std::abs(s.pose.y) < 0.2;
  EXPECT_TRUE(throughGap);
}

TEST(CbfGuide, AGapTheBarrierRefusesIsBlockedAndAnEnclosedGoalIsNoPathAtOnce) {
  // SRP gap 0.28 m: the barrier's circles overlap (2 x 0.15 m > 0.28 m), no way through.
  const PlanningProblem closed = gapBetweenTwoCircles(0.28);
  ClfCbfController controller(CbfOptions{}, closed);
  EXPECT_TRUE(controller.noPath());
  const PlanResult r = makePlanner("cbf", Config())->plan(closed);
  EXPECT_EQ(r.status, PlanStatus::NoPath) << r.message;
  EXPECT_STREQ(toString(r.status), "no_path");
  EXPECT_EQ(r.trajectory.size(), 1u);  // decided before any step

  // A goal in a ring of eight discs in an open room: found at once, not after deadlock_time.
  PlanningProblem ring;
  ring.room = {-5, 5, -5, 5};
  ring.start = {-4, -4, 0.0};
  ring.goal = {1, 1};
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    ring.obstacles.push_back(disc(1 + 1.2 * std::cos(a), 1 + 1.2 * std::sin(a), 0.3));
  }
  const PlanResult enclosed = makePlanner("cbf", Config())->plan(ring);
  EXPECT_EQ(enclosed.status, PlanStatus::NoPath) << enclosed.message;
  EXPECT_EQ(enclosed.trajectory.size(), 1u);
  EXPECT_LT(enclosed.plan_time_ms, 100.0);
  // Without the guide the same room is the old report: a deadlock after driving.
  const PlanResult local = makePlanner("cbf", withGuide("none"))->plan(ring);
  EXPECT_NE(local.status, PlanStatus::NoPath);
  EXPECT_FALSE(local.reached());
}

TEST(CbfGuide, NoPathAgreesWithTheExactSearchOnTheEnforcedGeometryInTightRooms) {
  // Dense random rooms for a car wider than the generator's (its 0.4 m gaps between SRP circles close
  // or narrow below what the look-ahead barrier passes). On the enforced geometry (SRP circles and
  // the walls' margin grown by the look-ahead inflation l) the exact search decides whether a way
  // exists; the guide, searching a grid, may only miss gaps narrower than two of its cells.
  world::RoomGeneratorOptions g;
  g.tables = 16;
  g.density = 0.13;
  const CbfOptions o;
  int agreeNone = 0, agreePath = 0, missedNarrow = 0;
  for (int i = 0; i < 150; ++i) {
    world::Scenario s = world::generateRandomRoom(g, 77, i);
    s.car.safe_radius = 0.45;
    PlanningProblem p = problemFromScenario(s, s.targets[0]);
    const auto exactOn = [&](double grow) {
      ShortestPathRequest r;
      r.start = p.start.position();
      r.goal = p.goal;
      for (Circle c : srpCircles(p.obstacles, p.vehicle.safe_radius)) {
        c.radius += grow;
        r.circles.push_back(c);
      }
      r.room = p.room;
      r.wall_margin = p.vehicle.safe_radius + grow;
      return shortestPathAmongCircles(r);
    };
    const ShortestPath enforced = exactOn(o.lookahead);
    if (enforced.status == ShortestPathStatus::StartBlocked || enforced.status == ShortestPathStatus::GoalBlocked) continue;
    const bool noPath = ClfCbfController(o, p).noPath();
    if (!enforced.found()) {
      EXPECT_TRUE(noPath) << s.name << ": the guide found a way the exact search says does not exist";
      ++agreeNone;
    } else if (!noPath) {
      ++agreePath;
    } else {
      // Refused although a way exists: only through a gap narrower than 0.1 m (two cells of the grid
      // searched on this geometry) between the enforced circles.
      EXPECT_FALSE(exactOn(o.lookahead + 0.5 * o.guide_resolution).found()) << s.name;
      ++missedNarrow;
    }
  }
  std::printf("no path on both: %d, a path on both: %d, refused through a gap under one cell: %d\n", agreeNone, agreePath, missedNarrow);
  EXPECT_GT(agreeNone, 10);
  EXPECT_GT(agreePath, 10);
}
