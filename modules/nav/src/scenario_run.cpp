#include "lightnav/nav/scenario_run.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "lightnav/common/error.h"
#include "lightnav/common/interrupt.h"
#include "lightnav/nav/mapped_obstacles.h"
#include "lightnav/nav/navigator.h"
#include "lightnav/nav/run_recorder.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/srp.h"
#include "simulated_rig.h"

namespace lightnav::nav {
namespace {

void requireSupported(const world::Scenario& s) {
  if (s.run.localization != "truth" && s.run.localization != "vslam")
    s.config.fail("run", "localization", "'" + s.run.localization + "' is not known (expected truth or vslam)");
  if (s.run.local_planner != "none")
    s.config.fail("run", "local_planner", "'" + s.run.local_planner + "' is not available in this build yet (expected none)");
}

const char* toString(NavStatus st) {
  switch (st) {
    case NavStatus::GoalReached: return "goal";
    case NavStatus::Deadlock: return "deadlock";
    case NavStatus::Timeout: return "timeout";
    case NavStatus::Lost: return "lost";
    case NavStatus::Running: break;
  }
  return "timeout";
}

}  // namespace

RunResult runScenario(const world::Scenario& s, const std::string& target_name, const RunOptions& options) {
  requireSupported(s);
  const world::Target* target = s.findTarget(target_name);
  if (!target) throw Error(s.source + ": no target '" + target_name + "'");

  RunResult r;
  r.scenario = s.name;
  r.target = target_name;
  r.planner = s.run.planner;
  r.localization = s.run.localization;
  r.local_planner = s.run.local_planner;
  r.problem = planning::problemFromScenario(s, *target);
  if (!options.map_dir.empty()) r.problem.obstacles = mappedObstacles(options.map_dir, s);
  r.srp_circles = planning::srpCircles(r.problem.obstacles, r.problem.vehicle.safe_radius);

  auto planner = planning::makePlanner(s.run.planner, s.config);
  r.plan = planner->plan(r.problem);
  r.plan_time_ms = r.plan.plan_time_ms;
  auto controller = planner->makeController(r.problem, r.plan);

  detail::SimulatedRig rig(s, !options.record_dir.empty(), s.run.localization == "vslam");
  sim::Simulator& simulator = rig.simulator();
  std::unique_ptr<RunRecorder> recorder;
  if (!options.record_dir.empty()) {
    recorder = std::make_unique<RunRecorder>(s, options.record_dir);
    rig.setStepHook([&](const sim::Simulator& sm, const render::RgbdFrame* frame) {
      recorder->onPhysicsStep(sm, rig.physicsDt(), frame);
    });
  }
  RobotInterface& robot = rig.robot();
  Navigator nav(robot, *controller, r.problem, {1.0 / s.run.control_rate_hz, s.run.max_time});

  r.min_h = std::numeric_limits<double>::infinity();
  const auto t0 = std::chrono::steady_clock::now();
  NavStatus status = NavStatus::Running;
  bool collided = false;
  while (status == NavStatus::Running) {
    throwIfInterrupted();
    const Pose2 truePose = simulator.carPose();  // at the cycle's start, where the robot's state is read
    status = nav.cycle();
    const CycleRecord& c = nav.last();
    const double h = planning::minSrpBarrier(r.srp_circles, truePose.position());
    r.min_h = std::min(r.min_h, h);
    r.fallback_cycles += c.fallback ? 1 : 0;
    RunSample sample{c.state.t, truePose, c.v, c.omega, h, simulator.clearance(), false, {}};
    if (rig.localized()) {
      sample.has_estimate = true;
      sample.estimate = c.state.pose;
      r.max_pose_error_m = std::max(r.max_pose_error_m, (truePose.position() - c.state.pose.position()).norm());
    }
    r.trajectory.push_back(sample);
    if (simulator.collisionCount() > 0 && s.run.stop_on_collision && status == NavStatus::Running) {
      collided = true;
      robot.stop();
      const Pose2 p = simulator.carPose();
      const double hh = planning::minSrpBarrier(r.srp_circles, p.position());
      r.min_h = std::min(r.min_h, hh);
      r.trajectory.push_back({simulator.time(), p, 0.0, 0.0, hh, simulator.clearance(), false, {}});
      break;
    }
  }
  if (recorder) {
    recorder->finish();
    r.recorded_frames = recorder->frames();
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.min_clearance_m = rig.minClearance();
  r.ate_rmse_m = rig.trackerAteRmse();
  if (const VisualLocalizer* loc = rig.localizer()) {
    r.lost_frames = loc->lostFrames();
    r.tracked_frames = loc->estimates().size() - r.lost_frames;
  }
  r.sim_time_s = simulator.time();
  r.real_time_factor = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  r.collisions = simulator.collisionCount();
  r.goal_reached = status == NavStatus::GoalReached && !collided;
  r.reason = collided ? "collision" : toString(status);
  r.time_to_goal_s = r.goal_reached ? simulator.time() : std::numeric_limits<double>::quiet_NaN();
  r.path_length_m = drivenPathLength(r.trajectory);
  r.omega = omegaStats(r.trajectory);
  return r;
}

}  // namespace lightnav::nav
