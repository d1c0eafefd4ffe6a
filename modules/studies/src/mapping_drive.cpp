#include "lightnav/studies/mapping_drive.h"

#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "mapping_session.h"

namespace lightnav::studies {

MappingDriveResult runMappingDrive(const world::Scenario& scenario, const mapping::MappingOptions& options,
                                   const std::vector<Vec2>& route,
                                   const std::function<void(const MappingProgress&)>& progress) {
  MappingSession session(scenario, options);
  const world::Scenario& s = session.scenario();
  MappingDriveResult& r = session.result();
  r.strategy = "route";
  r.route = route;
  nav::RobotInterface& robot = session.robot();
  auto planner = planning::makePlanner(s.run.planner, s.config);
  double reportedAt = -1;
  for (std::size_t k = 0; k < route.size(); ++k) {
    const nav::RobotState now = robot.state();
    planning::PlanningProblem problem = planning::problemFromScenario(s, world::Target{"waypoint", route[k], {}});
    problem.start = now.pose;  // where the car believes it is
    const planning::PlanResult plan = planner->plan(problem);
    auto controller = planner->makeController(problem, plan);
    // Each leg gets the scenario's time budget.
    nav::Navigator navigator(robot, *controller, problem, {1.0 / s.run.control_rate_hz, now.t + s.run.max_time});
    nav::NavStatus status = nav::NavStatus::Running;
    while (status == nav::NavStatus::Running) {
      if (!session.cycle(navigator, status)) break;
      const double t = session.rig().simulator().time();
      if (progress && t >= reportedAt + 1.0) {
        reportedAt = t;
        MappingProgress p;
        p.waypoint = k, p.waypoints = route.size(), p.sim_time_s = t;
        const nav::TrackingProgress& tracked = session.rig().localized()->progress();
        p.frames = tracked.frames, p.lost_frames = tracked.lost_frames;
        progress(p);
      }
    }
    if (r.reason != "done") break;
    if (status == nav::NavStatus::Lost) {
      r.reason = "lost";
      break;
    }
    (status == nav::NavStatus::GoalReached ? r.waypoints_reached : r.waypoints_skipped) += 1;
  }
  return session.finish();
}

}  // namespace lightnav::studies
