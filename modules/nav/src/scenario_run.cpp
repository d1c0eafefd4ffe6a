#include "lightnav/nav/scenario_run.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "lightnav/common/error.h"
#include "lightnav/nav/localized_robot.h"
#include "lightnav/nav/navigator.h"
#include "lightnav/nav/run_recorder.h"
#include "lightnav/nav/simulated_car.h"
#include "lightnav/nav/visual_localizer.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/srp.h"
#include "lightnav/render/renderer.h"
#include "lightnav/sim/simulator.h"
#include "lightnav/vslam/render_frames.h"
#include "lightnav/vslam/trajectory.h"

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

// The tracker's camera poses against the true ones of the same frames (TUM ATE conventions).
void evaluateTracking(const VisualLocalizer& localizer, const std::vector<vslam::StampedPose>& truth, RunResult& r) {
  std::vector<vslam::StampedPose> estimate;
  for (const CameraPoseEstimate& e : localizer.estimates())
    estimate.push_back({e.t, vslam::opticalPoseInWorld(e.camera)});
  r.tracked_frames = estimate.size() - localizer.lostFrames();
  r.lost_frames = localizer.lostFrames();
  r.ate_rmse_m = estimate.size() >= 3 ? vslam::evaluateTrajectory(estimate, truth).ate_rmse_m
                                      : std::numeric_limits<double>::quiet_NaN();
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
  r.srp_circles = planning::srpCircles(r.problem.obstacles, r.problem.vehicle.safe_radius);

  auto planner = planning::makePlanner(s.run.planner, s.config);
  r.plan = planner->plan(r.problem);
  r.plan_time_ms = r.plan.plan_time_ms;
  auto controller = planner->makeController(r.problem, r.plan);

  sim::Simulator simulator(s);
  const double physicsDt = 1.0 / s.run.physics_rate_hz;
  SimulatedCar car(simulator, physicsDt);
  const bool vslamLocalization = s.run.localization == "vslam";
  const bool recording = !options.record_dir.empty();
  std::unique_ptr<VisualLocalizer> localizer;
  std::unique_ptr<LocalizedRobot> localized;
  if (vslamLocalization || recording) {
    auto renderer = std::make_unique<render::Renderer>(s, render::RenderOptions::fromConfig(s.config));
    if (vslamLocalization) {
      localizer = std::make_unique<VisualLocalizer>(s, renderer->intrinsics(), renderer->sensorOnCar(), s.car.start);
      localized = std::make_unique<LocalizedRobot>(car, *localizer, s.car.start);
    }
    car.attachCamera(std::move(renderer), s.camera.rate_hz);
    car.setQueueFrames(vslamLocalization);
  }
  std::unique_ptr<RunRecorder> recorder;
  if (recording) recorder = std::make_unique<RunRecorder>(s, options.record_dir);
  std::vector<vslam::StampedPose> cameraTruth;  // per camera frame, for the tracker's ATE
  r.min_clearance_m = simulator.clearance();
  car.setStepObserver([&](const sim::Simulator& sm, const render::RgbdFrame* frame) {
    r.min_clearance_m = std::min(r.min_clearance_m, sm.clearance());
    if (recorder) recorder->onPhysicsStep(sm, physicsDt, frame);
    if (frame && localizer) cameraTruth.push_back({frame->timestamp, vslam::opticalPoseInWorld(frame->sensor_in_world)});
  });
  RobotInterface& robot = localized ? static_cast<RobotInterface&>(*localized) : car;
  Navigator nav(robot, *controller, r.problem, {1.0 / s.run.control_rate_hz, s.run.max_time});

  r.min_h = std::numeric_limits<double>::infinity();
  const auto t0 = std::chrono::steady_clock::now();
  NavStatus status = NavStatus::Running;
  bool collided = false;
  while (status == NavStatus::Running) {
    const Pose2 truePose = simulator.carPose();  // at the cycle's start, where the robot's state is read
    status = nav.cycle();
    const CycleRecord& c = nav.last();
    const double h = planning::minSrpBarrier(r.srp_circles, truePose.position());
    r.min_h = std::min(r.min_h, h);
    r.fallback_cycles += c.fallback ? 1 : 0;
    RunSample sample{c.state.t, truePose, c.v, c.omega, h, simulator.clearance(), false, {}};
    if (localized) {
      sample.has_estimate = true;
      sample.estimate = c.state.pose;
      r.max_pose_error_m = std::max(r.max_pose_error_m, (truePose.position() - c.state.pose.position()).norm());
    }
    r.trajectory.push_back(sample);
    if (simulator.collisionCount() > 0 && s.run.stop_on_collision && status == NavStatus::Running) {
      collided = true;
      car.stop();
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
  r.ate_rmse_m = std::numeric_limits<double>::quiet_NaN();
  if (localizer) evaluateTracking(*localizer, cameraTruth, r);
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
