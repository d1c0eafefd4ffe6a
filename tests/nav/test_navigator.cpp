// The navigator over the RobotInterface seam: with the pose invalid (localisation lost) it never
// asks the car to move and gives up after max_lost_time; with the pose valid again it drives on.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lightnav/nav/navigator.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/voronoi/path_follower.h"
#include "lightnav/world/scenario_loader.h"
#include "lightnav/planning/scenario_problem.h"

using namespace lightnav;

namespace {

// A car that moves as commanded (unicycle) and whose localisation is lost in [lost_from, lost_to).
class FakeCar : public nav::RobotInterface {
 public:
  double lost_from = 1e9, lost_to = 1e9;
  std::vector<std::pair<double, double>> commands_while_lost;
  nav::RobotState state() override {
    nav::RobotState s;
    s.t = t_;
    s.pose = pose_;
    s.v = v_, s.omega = w_;
    s.pose_valid = !(t_ >= lost_from && t_ < lost_to);
    return s;
  }
  void sendVelocityCommand(double v, double omega) override {
    v_ = v, w_ = omega;
    if (t_ >= lost_from && t_ < lost_to && (v != 0 || omega != 0)) commands_while_lost.push_back({v, omega});
  }
  void waitForNextCycle(double period) override {
    pose_.x += v_ * std::cos(pose_.theta) * period;
    pose_.y += v_ * std::sin(pose_.theta) * period;
    pose_.theta = wrapToPi(pose_.theta + w_ * period);  // as a real pose estimate
    t_ += period;
  }
  Pose2 pose_;

 private:
  double t_ = 0, v_ = 0, w_ = 0;
};

struct PaperRoomT1 {
  world::Scenario scenario = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini");
  planning::PlanningProblem problem = planning::problemFromScenario(scenario, *scenario.findTarget("t1"));
  std::unique_ptr<planning::GlobalPlanner> planner = planning::makePlanner("cbf", scenario.config);
  planning::PlanResult plan = planner->plan(problem);
  std::unique_ptr<planning::Controller> controller = planner->makeController(problem, plan);
};

nav::NavStatus runToEnd(nav::Navigator& nav) {
  nav::NavStatus st = nav::NavStatus::Running;
  for (int i = 0; i < 100000 && st == nav::NavStatus::Running; ++i) st = nav.cycle();
  return st;
}

}  // namespace

TEST(Navigator, StandsStillWhileLostAndGivesUpAfterMaxLostTime) {
  PaperRoomT1 s;
  FakeCar car;
  car.pose_ = s.problem.start;
  car.lost_from = 2.0;  // lost for good from t = 2 s
  nav::Navigator nav(car, *s.controller, s.problem, {0.05, 60.0, 1.5});
  EXPECT_EQ(runToEnd(nav), nav::NavStatus::Lost);
  EXPECT_TRUE(car.commands_while_lost.empty());
  EXPECT_NEAR(car.state().t, 2.0 + 1.5, 0.11);
}

TEST(Navigator, DrivesOnWhenTheLocalisationComesBack) {
  PaperRoomT1 s;
  FakeCar car;
  car.pose_ = s.problem.start;
  car.lost_from = 2.0, car.lost_to = 3.0;  // one second lost, shorter than max_lost_time
  nav::Navigator nav(car, *s.controller, s.problem, {0.05, 60.0, 1.5});
  const Pose2 before = [&] {
    while (car.state().t < 2.0) nav.cycle();
    return car.pose_;
  }();
  while (car.state().t < 2.9) nav.cycle();
  // Stopped within one cycle of losing the pose: the command of the last valid cycle carries the car
  // at most v_max * period.
  EXPECT_LT(std::hypot(car.pose_.x - before.x, car.pose_.y - before.y), s.problem.vehicle.v_max * 0.05 + 1e-9);
  EXPECT_EQ(runToEnd(nav), nav::NavStatus::GoalReached);
  EXPECT_TRUE(car.commands_while_lost.empty());
}

namespace {
nav::NavigatorOptions withSearch(double search_time) {
  nav::NavigatorOptions o{0.05, 60.0, 1.5};
  o.search_after = 1.0;
  o.search_turn_rate = 0.5;
  o.search_time = search_time;
  return o;
}
}  // namespace

TEST(Navigator, WithAMapItTurnsInPlaceWhileLostAndDrivesOnWhenFound) {
  PaperRoomT1 s;
  FakeCar car;
  car.pose_ = s.problem.start;
  // Lost for 7 s, longer than max_lost_time and the paper room's deadlock_time (5 s).
  car.lost_from = 2.0, car.lost_to = 9.0;
  nav::Navigator nav(car, *s.controller, s.problem, withSearch(10.0));
  while (car.state().t < 2.0 + 1e-9) nav.cycle();
  const Pose2 lostAt = car.pose_;
  while (car.state().t < 9.0 - 1e-9) nav.cycle();
  // The search turned in place: the car's position stayed (within the last valid cycle's travel)
  // and every command while lost was (0, the search rate), none before the first second of it.
  EXPECT_LT(std::hypot(car.pose_.x - lostAt.x, car.pose_.y - lostAt.y), s.problem.vehicle.v_max * 0.05 + 1e-9);
  ASSERT_FALSE(car.commands_while_lost.empty());
  for (const auto& [v, w] : car.commands_while_lost) {
    EXPECT_EQ(v, 0.0);
    EXPECT_EQ(w, 0.5);
  }
  EXPECT_NEAR(double(car.commands_while_lost.size()), (7.0 - 1.0) / 0.05, 2);
  // Found again: the controller goes on from there; standing still while lost was no deadlock.
  EXPECT_EQ(runToEnd(nav), nav::NavStatus::GoalReached);
}

TEST(Navigator, TheSearchIsBounded) {
  PaperRoomT1 s;
  FakeCar car;
  car.pose_ = s.problem.start;
  car.lost_from = 2.0;  // for good
  nav::Navigator nav(car, *s.controller, s.problem, withSearch(4.0));
  EXPECT_EQ(runToEnd(nav), nav::NavStatus::Lost);
  EXPECT_NEAR(car.state().t, 2.0 + 1.0 + 4.0, 0.11);
}

TEST(Navigator, DoesNotTurnWhereTheTurnCouldTouchAnObstacle) {
  PaperRoomT1 s;
  FakeCar car;
  car.pose_ = s.problem.start;
  car.lost_from = 0.5;
  // A known obstacle 0.1 m from where the car will be lost: closer than its safe radius.
  planning::PlanningProblem p = s.problem;
  const Vec2 c = s.problem.start.position();
  p.obstacles.push_back({OrientedRect{{c.x, c.y - 0.25 - 0.1}, 0.3, 0.3, 0.0}, false});
  nav::Navigator nav(car, *s.controller, p, withSearch(4.0));
  EXPECT_EQ(runToEnd(nav), nav::NavStatus::Lost);
  for (const auto& [v, w] : car.commands_while_lost) {
    EXPECT_EQ(v, 0.0);
    EXPECT_EQ(w, 0.0);
  }
}

TEST(TurnInPlace, ClearOnlyWithTheSafeRadiusFreeOfWallsAndObstacles) {
  planning::PlanningProblem p;
  p.vehicle.safe_radius = 0.25;
  p.room = {-5, 5, -5, 5};
  EXPECT_TRUE(nav::turnInPlaceIsClear(p, {0, 0, 0}));
  EXPECT_TRUE(nav::turnInPlaceIsClear(p, {4.74, 0, 0}));
  EXPECT_FALSE(nav::turnInPlaceIsClear(p, {4.76, 0, 0}));
  EXPECT_FALSE(nav::turnInPlaceIsClear(p, {0, -4.8, 1}));
  p.obstacles.push_back({OrientedRect{{1, 0}, 1.0, 1.0, 0.0}, false});  // x in [0.5, 1.5]
  p.obstacles.push_back({OrientedRect{{-2, 0}, 0.6, 0.6, 0.0}, true});  // a disc of radius 0.3
  EXPECT_TRUE(nav::turnInPlaceIsClear(p, {0.24, 0, 0}));
  EXPECT_FALSE(nav::turnInPlaceIsClear(p, {0.26, 0, 0}));
  EXPECT_TRUE(nav::turnInPlaceIsClear(p, {-2, 0.56, 0}));
  EXPECT_FALSE(nav::turnInPlaceIsClear(p, {-2, 0.54, 0}));
  // The room corner side of a rectangle: distance to its corner, not its edge lines.
  EXPECT_TRUE(nav::turnInPlaceIsClear(p, {1.5 + 0.2, 0.5 + 0.2, 0}));
}

namespace {

// A car whose pose estimate is off by a fixed offset in its own frame (a camera mount known 3 cm
// wrong): turning in place, the estimate circles around the true position.
class MountOffsetCar : public nav::RobotInterface {
 public:
  Pose2 truth;
  Vec2 offset{0.03, 0.0};  // (m, car frame)
  nav::RobotState state() override {
    nav::RobotState s;
    s.t = t_;
    const double c = std::cos(truth.theta), sn = std::sin(truth.theta);
    s.pose = {truth.x + c * offset.x - sn * offset.y, truth.y + sn * offset.x + c * offset.y, truth.theta};
    s.pose_valid = true;
    return s;
  }
  void sendVelocityCommand(double v, double omega) override { v_ = v, w_ = omega; }
  void waitForNextCycle(double period) override {
    truth.x += v_ * std::cos(truth.theta) * period;
    truth.y += v_ * std::sin(truth.theta) * period;
    truth.theta = wrapToPi(truth.theta + w_ * period);
    t_ += period;
  }

 private:
  double t_ = 0, v_ = 0, w_ = 0;
};

nav::NavStatus finalTurnWithAWobblingEstimate(double latch_margin) {
  // Just short of the goal, facing away from it, the goal heading 149 degrees: within the tolerance
  // the final turn swings the estimate out of it, and outside it the follower turns back toward
  // the goal (the exploring drive's way home in a room of seed 38000 dithered like this).
  planning::PlanningProblem p;
  p.goal = {0, 0};
  p.goal_yaw = 2.6;
  p.goal_tolerance = 0.15;
  p.goal_yaw_tolerance = 0.2;
  p.goal_latch_margin = latch_margin;
  p.vehicle = {0.25, 0.0, 0.35, 0.5};
  p.deadlock_time = 10;
  MountOffsetCar car;
  car.truth = {-0.16, -0.05, kPi};
  p.start = car.state().pose;
  planning::PathFollower follower(planning::VoronoiOptions{}, p, {p.start.position(), p.goal});
  nav::Navigator nav(car, follower, p, {0.05, 60.0, 1.5});
  return runToEnd(nav);
}

}  // namespace

TEST(Navigator, AtTheGoalsPositionItFinishesTheTurnThoughTheEstimateWobblesAcrossTheTolerance) {
  EXPECT_EQ(finalTurnWithAWobblingEstimate(0.10), nav::NavStatus::GoalReached);
  // Without the latch the car dithers between the final turn and heading back until it gives up.
  EXPECT_NE(finalTurnWithAWobblingEstimate(0.0), nav::NavStatus::GoalReached);
}
