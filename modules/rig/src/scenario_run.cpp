#include "lightnav/rig/scenario_run.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "lightnav/common/error.h"
#include "lightnav/common/interrupt.h"
#include "lightnav/common/period_bins.h"
#include "lightnav/nav/local_obstacle_layer.h"
#include "lightnav/nav/mapped_obstacles.h"
#include "lightnav/nav/navigator.h"
#include "lightnav/rig/map_faults.h"
#include "lightnav/rig/run_recorder.h"
#include "lightnav/nav/local_planner.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/srp.h"
#include "lightnav/render/camera_model.h"
#include "lightnav/rig/simulated_rig.h"

namespace lightnav::rig {
namespace {

void requireSupported(const world::Scenario& s, const nav::LocalPlannerRegistry& localPlanners) {
  if (s.run.localization != "truth" && s.run.localization != "vslam")
    s.config.fail("run", "localization", "'" + s.run.localization + "' is not known (expected truth or vslam)");
  localPlanners.requireKnown(s.config, s.run.local_planner);
}

const char* toString(nav::NavStatus st) {
  switch (st) {
    case nav::NavStatus::GoalReached: return "goal";
    case nav::NavStatus::Deadlock: return "deadlock";
    case nav::NavStatus::Timeout: return "timeout";
    case nav::NavStatus::Lost: return "lost";
    case nav::NavStatus::Running: break;
  }
  return "timeout";
}

// The start-up search with an atlas: the car turns in place (at half its turn-rate limit, one full
// turn at most) until a frame is found in the atlas. Appends the cycles to r.trajectory; false if no
// frame was.
bool relocalizeAtStart(nav::RobotInterface& robot, sim::Simulator& simulator, const world::Scenario& s, RunResult& r) {
  const nav::TurnSearch search = nav::turnSearch(s.car.omega_max);
  const double period = 1.0 / s.run.control_rate_hz, rate = search.turn_rate;
  const double limit = simulator.time() + search.max_time;
  for (;;) {
    throwIfInterrupted();
    const Pose2 truePose = simulator.carPose();
    const nav::RobotState st = robot.state();
    if (st.pose_valid) return true;
    if (st.t > limit || simulator.collisionCount() > 0) return false;
    robot.sendVelocityCommand(0.0, rate);
    r.trajectory.push_back({st.t, truePose, 0.0, rate, planning::minSrpBarrier(r.srp_circles, truePose.position()),
                            simulator.clearance(), true, st.pose});
    robot.waitForNextCycle(period);
  }
}

// Keeps the cycle's band when it is the first one at or after the next multiple of kLocalPathPeriod.
void recordLocalPath(const nav::CycleRecord& c, std::vector<LocalPathSample>& kept) {
  if (c.local_path.empty()) return;
  if (!startsNewPeriod(c.state.t, kept, kLocalPathPeriod)) return;
  LocalPathSample sample{c.state.t, {}};
  sample.points.reserve(c.local_path.size());
  for (const Pose2& p : c.local_path) sample.points.push_back(p.position());
  kept.push_back(std::move(sample));
}

}  // namespace

RunResult runScenario(const world::Scenario& s, const std::string& target_name, const RunOptions& options) {
  const nav::LocalPlannerRegistry& localPlanners =
      options.local_planners ? *options.local_planners : nav::LocalPlannerRegistry::builtin();
  requireSupported(s, localPlanners);
  const world::Target* target = s.findTarget(target_name);
  if (!target) throw Error(s.source + ": no target '" + target_name + "'");

  RunResult r;
  r.scenario = s.name;
  r.target = target_name;
  r.planner = s.run.planner;
  r.localization = s.run.localization;
  r.local_planner = s.run.local_planner;
  r.problem = planning::problemFromScenario(s, *target);
  if (!options.map_dir.empty()) r.problem.obstacles = nav::mappedObstacles(options.map_dir, s);
  // What the car believes: its map and, without an atlas, its start ([faults] map_shift, map_drop,
  // pose_offset; none by default).
  const world::FaultSpec& faults = s.faults;
  if (faults.pose_offset > 0 && !options.map_dir.empty())
    s.config.fail("faults", "pose_offset", "applies to a run without --atlas (with one the car finds its pose in the atlas)");
  r.map_faults = applyMapFaults(faults, s.seed, r.problem.obstacles);
  r.problem.start = believedStart(faults, s.seed, r.problem);
  r.start_offset_m = (r.problem.start.position() - s.car.start.position()).norm();
  r.srp_circles = planning::srpCircles(r.problem.obstacles, r.problem.vehicle.safe_radius);
  auto planner = planning::makePlanner(s.run.planner, s.config);

  const bool vslamLocalization = s.run.localization == "vslam";
  const std::unique_ptr<nav::LocalPlanner> localPlanner = localPlanners.make(s.run.local_planner, s.config);
  const bool useLayer = localPlanner->usesObstacleLayer();
  std::optional<vslam::Atlas> atlas;
  if (vslamLocalization && !options.map_dir.empty()) atlas = vslam::Atlas::load(options.map_dir);
  SimulatedRig rig(s, !options.record_dir.empty() || useLayer, vslamLocalization, atlas ? &*atlas : nullptr,
                   r.problem.start);
  sim::Simulator& simulator = rig.simulator();
  std::unique_ptr<RunRecorder> recorder;
  if (!options.record_dir.empty()) recorder = std::make_unique<RunRecorder>(s, options.record_dir);
  // The local planner's obstacle layer sees the depth frames at the pose the car believes: the true
  // camera pose with truth localisation; with vslam (tracked frames only) the tracker's planar car
  // pose with the camera's known mount, not its full camera pose: the car drives on the floor, and
  // the tracker's small pitch, roll and height errors would lift the floor at 2-3 m range above the
  // layer's z_min (1 degree: 4-5 cm), phantom obstacles over the free floor (vslam + TEB soak).
  std::unique_ptr<nav::LocalObstacleLayer> layer;
  if (useLayer) {
    const mapping::MapExtent room{s.room.minX(), s.room.maxX(), s.room.minY(), s.room.maxY()};
    layer = std::make_unique<nav::LocalObstacleLayer>(room, r.problem.obstacles, nav::LocalObstacleLayerOptions::load(s.config));
    if (nav::LocalizedRobot* localized = rig.localized())
      localized->setTrackedFrameObserver([&](const render::RgbdFrame& frame, const nav::CameraPoseEstimate& e) {
        if (e.ok) layer->addFrame(frame, render::composeOnCar(e.car, frame.sensor_on_car));
      });
  }
  if (recorder || (layer && !vslamLocalization))
    rig.setStepHook([&](const sim::Simulator& sm, double dt, const render::RgbdFrame* frame) {
      if (recorder) recorder->onPhysicsStep(sm, dt, frame);
      if (frame && recorder) keepThumbnail(*frame, r.thumbnails);
      if (frame && layer && !vslamLocalization) layer->addFrame(*frame, frame->sensor_in_world);
    });
  // With a camera (recording, the obstacle layer or the tracker) behind the depth stop check.
  nav::RobotInterface& robot = rig.robot();
  r.min_h = std::numeric_limits<double>::infinity();
  const auto t0 = std::chrono::steady_clock::now();

  // Without an atlas the car knows its start pose; with one it must first find itself in it, and the
  // global plan starts where it found itself.
  const bool located = !atlas || relocalizeAtStart(robot, simulator, s, r);
  if (atlas && located) r.problem.start = robot.state().pose;
  nav::NavStatus status = located ? nav::NavStatus::Running : nav::NavStatus::Lost;
  bool collided = false, noPath = false;
  std::unique_ptr<planning::Controller> controller;
  std::optional<nav::Navigator> navigator;
  if (located) {
    r.plan = planner->plan(r.problem);
    r.plan_time_ms = r.plan.plan_time_ms;
    // A planner that proved the goal unreachable: the car does not start (reason no_path).
    noPath = r.plan.status == planning::PlanStatus::NoPath;
    if (noPath) {
      const Pose2 p = simulator.carPose();
      r.trajectory.push_back({simulator.time(), p, 0.0, 0.0, planning::minSrpBarrier(r.srp_circles, p.position()),
                              simulator.clearance(), false, {}});
    }
  }
  if (located && !noPath) {
    const nav::LocalizedRobot* localized = rig.localized();
    auto sigma = [localized]() { return localized && localized->estimate() ? localized->estimate()->sigma_xy : 0.0; };
    controller = localPlanner->makeController({r.problem, r.plan, *planner, layer.get(), sigma});
    nav::NavigatorOptions navOptions{1.0 / s.run.control_rate_hz, s.run.max_time};
    // With an atlas a car lost mid-run can find itself again: it searches as at the start.
    if (atlas) {
      const nav::TurnSearch search = nav::turnSearch(s.car.omega_max);
      navOptions.search_turn_rate = search.turn_rate;
      navOptions.search_time = search.max_time;
    }
    navigator.emplace(robot, *controller, r.problem, navOptions);
  }
  while (status == nav::NavStatus::Running && !noPath) {
    throwIfInterrupted();
    const Pose2 truePose = simulator.carPose();  // at the cycle's start, where the robot's state is read
    status = navigator->cycle();
    const nav::CycleRecord& c = navigator->last();
    const double h = planning::minSrpBarrier(r.srp_circles, truePose.position());
    r.min_h = std::min(r.min_h, h);
    r.fallback_cycles += c.fallback ? 1 : 0;
    r.search_cycles += c.searching ? 1 : 0;
    nav::RunSample sample{c.state.t, truePose, c.v, c.omega, h, simulator.clearance(), false, {}};
    if (rig.localized()) {
      sample.has_estimate = true;
      sample.estimate = c.state.pose;
      r.max_pose_error_m = std::max(r.max_pose_error_m, (truePose.position() - c.state.pose.position()).norm());
    }
    r.trajectory.push_back(sample);
    recordLocalPath(c, r.local_paths);
    if (simulator.collisionCount() > 0 && s.run.stop_on_collision && status == nav::NavStatus::Running) {
      collided = true;
      robot.stop();
      const Pose2 p = simulator.carPose();
      const double hh = planning::minSrpBarrier(r.srp_circles, p.position());
      r.min_h = std::min(r.min_h, hh);
      r.trajectory.push_back({simulator.time(), p, 0.0, 0.0, hh, simulator.clearance(), false, {}});
      break;
    }
  }
  r.stop_check_cycles = rig.stopCheckCycles();
  if (nav::LocalizedRobot* localized = rig.localized()) localized->finish();
  for (const nav::RunSample& p : r.trajectory) r.min_h = std::min(r.min_h, p.min_h);
  if (recorder) {
    recorder->finish();
    r.recorded_frames = recorder->frames();
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.min_clearance_m = rig.minClearance();
  r.min_time_to_collision_s = rig.minTimeToCollision();
  r.ate_rmse_m = rig.trackerAteRmse();
  rig.relocalizationError(r.reloc_error_m, r.reloc_error_deg, r.reloc_time_s);
  if (const nav::VisualLocalizer* loc = rig.localizer()) {
    r.lost_frames = loc->lostFrames();
    r.tracker_tum = loc->trackedTrajectoryTum();
    r.tracked_frames = loc->estimates().size() - r.lost_frames;
    r.relocalizations = loc->relocalizations();
    r.lost_episodes = loc->lostEpisodes();
    r.longest_loss_s = loc->longestLoss();
  }
  r.dropped_frames = rig.droppedFrames();
  r.kidnapped = rig.kidnapped();
  r.sim_time_s = simulator.time();
  r.real_time_factor = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  r.collisions = simulator.collisionCount();
  r.collisions_while_moving = simulator.collisionsWhileMovingCount();
  r.goal_reached = status == nav::NavStatus::GoalReached && !collided;
  r.reason = collided ? "collision" : noPath ? planning::toString(planning::PlanStatus::NoPath) : toString(status);
  r.time_to_goal_s = r.goal_reached ? simulator.time() : std::numeric_limits<double>::quiet_NaN();
  r.path_length_m = nav::drivenPathLength(r.trajectory);
  r.omega = nav::omegaStats(r.trajectory);
  return r;
}

}  // namespace lightnav::rig
