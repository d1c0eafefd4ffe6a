#include <algorithm>
#include <cmath>
#include <limits>

#include "lightnav/mapping/grid_builder.h"
#include "lightnav/planning/voronoi/path_follower.h"
#include "lightnav/studies/exploration.h"
#include "lightnav/studies/mapping_drive.h"
#include "mapping_session.h"

namespace lightnav::studies {
namespace {

enum class GoalKind { Frontier, Revisit, Visit, Home, LookAround };

// How one leg to a goal ended.
enum class LegEnd { Reached, Resolved, GivenUp, Lost, Collision };

const char* toString(GoalKind k) {
  switch (k) {
    case GoalKind::Frontier: return "frontier";
    case GoalKind::Revisit: return "revisit";
    case GoalKind::Visit: return "visit";
    case GoalKind::Home: return "home";
    case GoalKind::LookAround: return "look_around";
  }
  return "?";
}

const char* toString(LegEnd e) {
  switch (e) {
    case LegEnd::Reached: return "reached";
    case LegEnd::Resolved: return "resolved";
    case LegEnd::GivenUp: return "given_up";
    case LegEnd::Lost: return "lost";
    case LegEnd::Collision: return "collision";
  }
  return "?";
}

}  // namespace

MappingDriveResult runExplorationDrive(const world::Scenario& scenario, const mapping::MappingOptions& options,
                                       const ExplorationOptions& exploration,
                                       const std::function<void(const MappingProgress&)>& progress) {
  // The grid the explorer plans on grows with every tracked frame at the pose the tracker estimated
  // then (the map's own grid is built at the end, at the refined poses).
  mapping::GridBuilder online(roomExtent(scenario, 0.2), exploration.onlineGrid(options.grid));
  MappingSession session(scenario, options, [&](const mapping::BandScan& scan, const nav::CameraPoseEstimate& e) {
    online.insert(scan, e.car);
  });
  const world::Scenario& s = session.scenario();
  MappingDriveResult& r = session.result();
  r.strategy = "explore";
  nav::RobotInterface& robot = session.robot();
  // The tracker as of the frame in use (it may be ahead on its own thread).
  const nav::LocalizedRobot& tracking = *session.rig().localized();
  Explorer explorer(exploration, roomExtent(s, 0), s.car.start, s.car.safe_radius);

  planning::PlanningProblem base;
  base.room = {s.room.minX(), s.room.maxX(), s.room.minY(), s.room.maxY()};
  base.vehicle = {s.car.safe_radius, 0.0, std::min(exploration.speed, s.car.v_max),
                  std::min(exploration.turn_rate, s.car.omega_max)};
  base.goal_tolerance = 0.15;
  base.goal_yaw_tolerance = 0.2;
  base.deadlock_time = exploration.leg_time;  // the leg's own stall check below is the sooner one
  const planning::VoronoiOptions follow;  // pure pursuit with its defaults
  const double period = 1.0 / s.run.control_rate_hz;

  double reportedAt = -1, drivenSinceLoop = 0;
  std::size_t closuresSeen = 0;
  Vec2 lastPosition = s.car.start.position();
  mapping::OccupancyGrid grid = online.grid();

  // Drives to `goal` until it is reached, resolved (a frontier goal seeing too little now), given up
  // (no path any more, no progress, the leg's time) or the drive ends.
  const auto driveTo = [&](ExplorationGoal& goal, GoalKind kind) {
    const double legStart = robot.state().t;
    double best = std::numeric_limits<double>::infinity(), bestAt = legStart;
    while (true) {
      planning::PlanningProblem problem = base;
      if (kind == GoalKind::LookAround) problem.vehicle.omega_max = std::min(exploration.look_around_rate, s.car.omega_max);
      problem.start = robot.state().pose;
      problem.goal = goal.pose.position();
      problem.goal_yaw = goal.pose.theta;
      planning::PathFollower follower(follow, problem, goal.path);
      nav::Navigator navigator(robot, follower, problem, {period, legStart + exploration.leg_time});
      nav::NavStatus status = nav::NavStatus::Running;
      const double replanAt = robot.state().t + exploration.replan_period;
      while (status == nav::NavStatus::Running) {
        if (!session.cycle(navigator, status)) return LegEnd::Collision;
        const nav::RobotState now = robot.state();
        if (now.pose_valid) {
          drivenSinceLoop += (now.pose.position() - lastPosition).norm();
          lastPosition = now.pose.position();
          explorer.markDriven(now.pose.position());
        }
        if (tracking.progress().loop_closures > closuresSeen) closuresSeen = tracking.progress().loop_closures, drivenSinceLoop = 0;
        const double toGo = (now.pose.position() - goal.pose.position()).norm();
        if (toGo < best - 0.05) best = toGo, bestAt = now.t;
        if (progress && now.t >= reportedAt + 1.0) {
          reportedAt = now.t;
          MappingProgress p;
          p.sim_time_s = now.t, p.frames = tracking.progress().frames, p.lost_frames = tracking.progress().lost_frames;
          p.goals = r.goals_reached + r.goals_given_up, p.frontier_m = explorer.frontierLength(grid);
          progress(p);
        }
        // No new plan once at the goal's position: a new navigator would begin its final turn afresh.
        if (status == nav::NavStatus::Running && now.t >= replanAt && !navigator.atGoalPosition()) break;
      }
      if (status == nav::NavStatus::GoalReached) return LegEnd::Reached;
      if (status == nav::NavStatus::Lost) return LegEnd::Lost;
      if (status != nav::NavStatus::Running) return LegEnd::GivenUp;  // timeout or deadlock
      // Plan again on the grown grid.
      const nav::RobotState now = robot.state();
      if (now.t - bestAt > 15.0 && best > base.goal_tolerance) return LegEnd::GivenUp;  // no progress
      grid = online.grid();
      if (kind == GoalKind::LookAround) continue;  // turning where it stands: nothing to plan
      std::optional<ExplorationGoal> again =
          kind == GoalKind::Frontier ? explorer.refresh(grid, now.pose, goal)
                                     : explorer.cheapestOf(grid, now.pose, {goal.pose}, 0.3);
      if (!again) return kind == GoalKind::Frontier ? LegEnd::Resolved : LegEnd::GivenUp;
      goal = std::move(*again);
    }
  };

  // The first frames: the car stands until its camera has seen where it is.
  while (tracking.progress().frames < 3 && robot.state().t < 2.0) {
    robot.stop();
    robot.waitForNextCycle(period);
  }
  // Each leg as driven, for goals.csv.
  const auto driveLeg = [&](ExplorationGoal& goal, GoalKind kind) {
    const double t = robot.state().t;
    const LegEnd end = driveTo(goal, kind);
    r.goals.push_back({t, toString(kind), goal.pose, goal.gain, goal.path_cost, toString(end)});
    return end;
  };

  // A full turn where the car stands, in three steps: what is around it, for the next choice (at
  // the start, and wherever no frontier is worth a drive from a place it has not looked around at).
  std::vector<Vec2> lookedAround;
  const auto lookAround = [&]() {
    const Pose2 at = robot.state().pose;
    lookedAround.push_back(at.position());
    for (int k = 1; k <= 3 && r.reason == "done"; ++k) {
      ExplorationGoal turn{{at.x, at.y, wrapToPi(at.theta + k * 2 * kPi / 3)}, {at.position()}, 0, 0, {}};
      const LegEnd end = driveLeg(turn, GoalKind::LookAround);
      if (end == LegEnd::Lost) r.reason = "lost";
      if (end != LegEnd::Reached) return;
    }
  };
  const auto lookedAroundNear = [&](const Vec2& p) {
    return std::any_of(lookedAround.begin(), lookedAround.end(), [&](const Vec2& q) { return (p - q).norm() < 1.0; });
  };
  lookAround();
  bool home = false;
  while (r.reason == "done") {
    const nav::RobotState now = robot.state();
    if (now.t >= exploration.time_budget) {
      r.exploration_end = "time_budget";
      break;
    }
    grid = online.grid();
    std::optional<ExplorationGoal> goal;
    GoalKind kind = GoalKind::Frontier;
    if (exploration.revisit_distance > 0 && drivenSinceLoop >= exploration.revisit_distance) {
      // Back to a place seen long enough ago, facing the way the car faced then: the tracker's loop
      // detector sees that view again and closes the loop.
      // The older the place, the likelier its keyframes are out of the tracker's recent window and the
      // more drift a loop there takes out: each second of age is worth 5 cm of path.
      std::vector<Pose2> seen;
      std::vector<double> credit;
      for (std::size_t i = 0; i < r.trajectory.size(); i += std::size_t(std::max(1.0, 1.0 / period)))
        if (r.trajectory[i].t <= now.t - exploration.revisit_age) {
          seen.push_back(r.trajectory[i].estimate);
          credit.push_back(0.05 * (now.t - r.trajectory[i].t));
        }
      goal = explorer.cheapestOf(grid, now.pose, seen, 0.3, credit);
      kind = GoalKind::Revisit;
      drivenSinceLoop = 0;  // one try per stretch
    }
    if (!goal) goal = explorer.nextGoal(grid, now.pose), kind = GoalKind::Frontier;
    if (!goal && explorer.frontierLength(grid) > 0 && !lookedAroundNear(now.pose.position())) {
      lookAround();
      continue;
    }
    // No frontier left: the places not driven near yet, each looked around at.
    if (!goal && (goal = explorer.nextVisit(grid, now.pose))) kind = GoalKind::Visit;
    if (!goal) {
      if (exploration.return_home && !home) {
        goal = explorer.cheapestOf(grid, now.pose, {s.car.start}, 0.3);
        kind = GoalKind::Home;
        home = true;
      }
      if (!goal) {
        r.exploration_end = "no_frontier";
        break;
      }
    }
    LegEnd end = LegEnd::Reached;
    if (kind == GoalKind::Revisit || kind == GoalKind::Home) {
      // From behind: the car stops first `approach` metres short of the place, facing the way it
      // faced there, then drives on to it. Standing still makes no keyframe; driving along the old
      // view makes several, each looked up among the old ones, and a loop needs two that agree.
      const double approach = 1.0;
      const Pose2 place = goal->pose;
      const Pose2 before{place.x - approach * std::cos(place.theta), place.y - approach * std::sin(place.theta), place.theta};
      if (auto back = explorer.cheapestOf(grid, now.pose, {before}, 0.3)) {
        end = driveLeg(*back, kind);
        if (end == LegEnd::Reached) {
          grid = online.grid();
          if (auto on = explorer.cheapestOf(grid, robot.state().pose, {place}, 0.3)) end = driveLeg(*on, kind);
          // And on past it, where the room allows: more keyframes along the old view.
          const Pose2 past{place.x + 0.6 * std::cos(place.theta), place.y + 0.6 * std::sin(place.theta), place.theta};
          grid = online.grid();
          if (end == LegEnd::Reached)
            if (auto on = explorer.cheapestOf(grid, robot.state().pose, {past}, 0.2)) end = driveLeg(*on, kind);
        }
      } else {
        end = driveLeg(*goal, kind);
      }
    } else {
      end = driveLeg(*goal, kind);
    }
    if (end == LegEnd::Collision) break;
    if (end == LegEnd::Lost) {
      r.reason = "lost";
      break;
    }
    if (kind == GoalKind::Revisit) ++r.revisits;
    if (kind == GoalKind::Visit) {
      if (end == LegEnd::Reached) lookAround();
      else explorer.setAsideVisit(*goal);
      if (r.reason != "done") break;
    }
    if (end == LegEnd::Reached) ++r.goals_reached;
    if (end == LegEnd::GivenUp) ++r.goals_given_up;
    // What the goal was to look at and is still unresolved is set aside: from where the car can go,
    // it cannot be resolved.
    grid = online.grid();
    if (kind == GoalKind::Frontier && end != LegEnd::Resolved) explorer.setAside(grid, *goal);
    if (kind == GoalKind::Home) {
      // Home again: whatever frontier is left, exploring is over when none is worth a drive.
      if (!explorer.nextGoal(grid, robot.state().pose)) {
        r.exploration_end = "no_frontier";
        break;
      }
      home = false;
    }
  }
  r.frontier_left_m = explorer.frontierLength(online.grid());
  return session.finish();
}

}  // namespace lightnav::studies
