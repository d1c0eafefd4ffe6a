// The Voronoi baseline's planner: roadmap search, pure-pursuit follower, options, and plans in an
// empty room, around a box dead ahead (where APF stalls), in the paper's room, and the goal walled
// off (Infeasible, never a throw).
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/rollout.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/voronoi/path_follower.h"
#include "lightnav/planning/voronoi/voronoi_options.h"
#include "lightnav/planning/voronoi/voronoi_roadmap.h"
#include "lightnav/world/scenario_loader.h"
#include "baseline_test_support.h"

using namespace lightnav;
using namespace lightnav::planning;
using namespace lightnav::testutil;

namespace {

constexpr double kCarHalfWidth = 0.10;  // the paper room's car is 0.30 x 0.20 m

double minPathClearance(const PlanningProblem& p, const RoadmapPath& path) {
  double c = INFINITY;
  for (const auto& q : path.points) c = std::min(c, centreClearance(p, q));
  return c;
}

PlanningProblem boxDeadAhead() {
  PlanningProblem p;
  p.start = {-3, 0, 0};
  p.goal = {3, 0};
  p.obstacles.push_back({OrientedRect{{0, 0}, 1.0, 1.0, 0.0}, false});
  return p;
}

PlanResult planVoronoi(const PlanningProblem& p) { return makePlanner("voronoi", Config())->plan(p); }

}  // namespace

TEST(VoronoiOptions, LoadsEveryKeyAndRejectsUnknownOnes) {
  const Config cfg = Config::fromText(
      "[planner.voronoi]\ndt = 0.02\nresolution = 0.1\nsmoothing = 0\nlookahead = 0.4\nturn_in_place_deg = 30\n"
      "turn_gain = 3\ngoal_slowdown = 0.2\nfinal_turn_gain = 1\n", "test.ini");
  const VoronoiOptions o = VoronoiOptions::load(cfg);
  EXPECT_EQ(o.dt, 0.02);
  EXPECT_EQ(o.resolution, 0.1);
  EXPECT_EQ(o.smoothing, 0.0);
  EXPECT_EQ(o.lookahead, 0.4);
  EXPECT_EQ(o.turn_in_place_deg, 30.0);
  EXPECT_EQ(o.turn_gain, 3.0);
  EXPECT_EQ(o.goal_slowdown, 0.2);
  EXPECT_EQ(o.final_turn_gain, 1.0);
  EXPECT_EQ(VoronoiOptions::load(Config()).resolution, 0.05);
  expectUnknownKeyRejected([] { VoronoiOptions::load(Config::fromText("[planner.voronoi]\nresolutoin = 0.1\n", "typo.ini")); },
                           "resolutoin", "resolution");
  EXPECT_THROW(VoronoiOptions::load(Config::fromText("[planner.voronoi]\nresolution = 0\n", "x.ini")), Error);
  EXPECT_THROW(VoronoiOptions::load(Config::fromText("[planner.voronoi]\nlookahead = -1\n", "x.ini")), Error);
  EXPECT_THROW(validatePlannerSections(Config::fromText("[planner.voronoi]\nlook_ahead = 1\n", "x.ini")), Error);
}

TEST(VoronoiPlanner, ReachesTheGoalInAnEmptyRoom) {
  const PlanningProblem p = emptyRoom();
  const PlanResult r = planVoronoi(p);
  ASSERT_TRUE(r.reached()) << r.message;
  expectWithinLimits(p, r);
  EXPECT_GT(minCentreClearance(p, r), p.vehicle.safe_radius);
}

TEST(VoronoiPlanner, ReachesTheGoalBehindABoxDeadAheadFarFromIt) {
  const PlanningProblem p = boxDeadAhead();
  const RoadmapPath path = planVoronoiPath(p, VoronoiOptions{});
  ASSERT_TRUE(path.found) << path.message;
  EXPECT_GE(minPathClearance(p, path), p.vehicle.safe_radius);
  const PlanResult r = planVoronoi(p);
  ASSERT_TRUE(r.reached()) << r.message;
  expectWithinLimits(p, r);
  // The roadmap keeps away from the box: about half way to the walls, not at the safety margin.
  EXPECT_GT(minCentreClearance(p, r), 1.0);
}

TEST(VoronoiPlanner, PaperRoomAllTargetsReachedOnPathsThatKeepTheSafeRadius) {
  const world::Scenario s = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini");
  auto planner = makePlanner("voronoi", s.config);
  const VoronoiOptions o = VoronoiOptions::load(s.config);
  for (const auto& t : s.targets) {
    const PlanningProblem p = problemFromScenario(s, t);
    const RoadmapPath path = planVoronoiPath(p, o);
    ASSERT_TRUE(path.found) << t.name << ": " << path.message;
    // Drivable cells have a clearance lower bound >= r_s; a smoothed point may sit anywhere in its cell.
    EXPECT_GE(minPathClearance(p, path), p.vehicle.safe_radius - o.resolution) << t.name;
    const PlanResult r = planner->plan(p);
    ASSERT_TRUE(r.reached()) << t.name << ": " << r.message;
    expectWithinLimits(p, r);
    EXPECT_GT(minCentreClearance(p, r), kCarHalfWidth + 0.2) << t.name;
    // Longer than the straight line, shorter than a tour of the room.
    const double straight = (p.goal - p.start.position()).norm();
    EXPECT_GT(r.pathLength(), straight);
    EXPECT_LT(r.pathLength(), 2.0 * straight) << t.name;
  }
}

TEST(VoronoiPlanner, WalledOffGoalIsInfeasibleWithAReason) {
  PlanningProblem p = emptyRoom();
  // Four overlapping boxes form a closed square pen around the goal.
  const Vec2 g = p.goal;
  p.obstacles.push_back({OrientedRect{{g.x, g.y + 1.0}, 2.4, 0.4, 0.0}, false});
  p.obstacles.push_back({OrientedRect{{g.x, g.y - 1.0}, 2.4, 0.4, 0.0}, false});
  p.obstacles.push_back({OrientedRect{{g.x + 1.0, g.y}, 0.4, 2.4, 0.0}, false});
  p.obstacles.push_back({OrientedRect{{g.x - 1.0, g.y}, 0.4, 2.4, 0.0}, false});
  PlanResult r;
  ASSERT_NO_THROW(r = planVoronoi(p));
  EXPECT_EQ(r.status, PlanStatus::Infeasible);
  EXPECT_NE(r.message.find("goal"), std::string::npos) << r.message;
  ASSERT_FALSE(r.trajectory.empty());
  // A gap narrower than 2 r_s does not let it out either; one wide enough does.
  p.obstacles[3] = {OrientedRect{{g.x - 1.0, g.y + 0.66}, 0.4, 1.08, 0.0}, false};
  p.obstacles.push_back({OrientedRect{{g.x - 1.0, g.y - 0.66}, 0.4, 1.08, 0.0}, false});  // a 0.24 m gap
  EXPECT_EQ(planVoronoi(p).status, PlanStatus::Infeasible);
  p.obstacles[3].rect = {{g.x - 1.0, g.y + 1.0}, 0.4, 0.4, 0.0};
  p.obstacles.back().rect = {{g.x - 1.0, g.y - 1.0}, 0.4, 0.4, 0.0};  // a 1.6 m gap
  EXPECT_TRUE(planVoronoi(p).reached());
}

TEST(VoronoiPlanner, GoalInsideAnObstacleIsInfeasibleAndAnOversizedGridFails) {
  PlanningProblem p = emptyRoom();
  p.obstacles.push_back({OrientedRect{p.goal, 1.0, 1.0, 0.0}, false});
  EXPECT_EQ(planVoronoi(p).status, PlanStatus::Infeasible);
  PlanningProblem huge = emptyRoom();
  huge.room = {-500, 500, -500, 500};
  const PlanResult r = makePlanner("voronoi", Config::fromText("[planner.voronoi]\nresolution = 0.01\n", "x.ini"))->plan(huge);
  EXPECT_EQ(r.status, PlanStatus::Failed);
  EXPECT_NE(r.message.find("resolution"), std::string::npos) << r.message;
}

TEST(VoronoiPlanner, ItsControllerFollowsThePlansPathAndPlansAreDeterministic) {
  const PlanningProblem p = boxDeadAhead();
  auto planner = makePlanner("voronoi", Config());
  const PlanResult a = planner->plan(p), b = planner->plan(p);
  auto controller = planner->makeController(p, a);
  const PlanResult c = rollout(*controller, p, RolloutOptions{VoronoiOptions{}.dt});
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  ASSERT_EQ(a.trajectory.size(), c.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].pose.x, b.trajectory[i].pose.x);
    EXPECT_EQ(a.trajectory[i].pose.y, c.trajectory[i].pose.y);
    EXPECT_EQ(a.trajectory[i].omega, c.trajectory[i].omega);
  }
}

TEST(PathFollower, TracksAnLShapedPathAndStopsAtItsEnd) {
  PlanningProblem p;
  p.start = {-2, -2, 0};
  p.goal = {2, 2};
  std::vector<Vec2> path;
  for (double x = -2; x < 2; x += 0.05) path.push_back({x, -2});
  for (double y = -2; y <= 2 + 1e-9; y += 0.05) path.push_back({2, y});
  VoronoiOptions o;
  o.lookahead = 0.3;
  PathFollower f(o, p, path);
  const PlanResult r = rollout(f, p, RolloutOptions{o.dt});
  ASSERT_TRUE(r.reached()) << r.message;
  expectWithinLimits(p, r);
  for (const auto& s : r.trajectory) {
    const Vec2 q = s.pose.position();
    const double off = std::min(std::abs(q.y + 2) + std::max(0.0, q.x - 2), std::abs(q.x - 2) + std::max(0.0, -2 - q.y));
    EXPECT_LT(off, 0.15) << q.x << " " << q.y;  // pure pursuit cuts the corner by less than L/2
    if (q.x < 1.0) {
      EXPECT_LT(std::abs(q.y + 2), 0.01);  // on the straight: on the line
    }
  }
  EXPECT_LT(r.pathLength(), 8.0);
}

TEST(PathFollower, AnEmptyPathKeepsTheCarStill) {
  PlanningProblem p = emptyRoom();
  PathFollower f(VoronoiOptions{}, p, {});
  const ControlOutput u = f.compute({0, p.start, 0, 0});
  EXPECT_EQ(u.v, 0.0);
  EXPECT_EQ(u.omega, 0.0);
}
