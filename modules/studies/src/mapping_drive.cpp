#include "lightnav/studies/mapping_drive.h"

#include <chrono>
#include <limits>

#include "lightnav/common/interrupt.h"
#include "lightnav/mapping/grid_builder.h"
#include "lightnav/nav/navigator.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/render/camera_model.h"
#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/tracker_options.h"
#include "lightnav/rig/simulated_rig.h"

namespace lightnav::studies {
namespace {

mapping::MapExtent roomExtent(const world::Scenario& s, double margin) {
  return {s.room.minX() - margin, -s.room.minX() + margin, -s.room.size_y / 2 - margin, s.room.size_y / 2 + margin};
}

// The scenario as the mapping drive's tracker sees it: loop closing on unless [vslam] sets it.
world::Scenario withMappingDefaults(world::Scenario s) {
  if (!s.config.has("vslam", "loop_closing")) s.config.set("vslam", "loop_closing", "true");
  return s;
}

}  // namespace

MappingDriveResult runMappingDrive(const world::Scenario& scenario, const mapping::MappingOptions& options,
                                   const std::vector<Vec2>& route,
                                   const std::function<void(const MappingProgress&)>& progress) {
  const world::Scenario s = withMappingDefaults(scenario);
  MappingDriveResult r;
  r.route = route;
  rig::SimulatedRig rig(s, true, true);
  sim::Simulator& simulator = rig.simulator();
  // Every tracked frame's depth (the pixels the grid reads) and its estimate's index: the grid is
  // built after the drive, each frame at where the finished map puts it (below).
  std::vector<std::pair<render::RgbdFrame, std::size_t>> kept;
  rig.localized()->setTrackedFrameObserver([&](const render::RgbdFrame& frame, const nav::CameraPoseEstimate& e) {
    if (!e.ok) return;
    kept.emplace_back(mapping::subsampleDepth(frame, options.grid.pixel_stride), rig.localizer()->estimates().size() - 1);
  });
  nav::RobotInterface& robot = rig.robot();
  auto planner = planning::makePlanner(s.run.planner, s.config);

  const auto t0 = std::chrono::steady_clock::now();
  r.reason = "done";
  double reportedAt = -1;
  for (std::size_t k = 0; k < route.size(); ++k) {
    const Vec2& waypoint = route[k];
    const nav::RobotState now = robot.state();
    planning::PlanningProblem problem = planning::problemFromScenario(s, world::Target{"waypoint", waypoint, {}});
    problem.start = now.pose;  // where the car believes it is
    const planning::PlanResult plan = planner->plan(problem);
    auto controller = planner->makeController(problem, plan);
    // Each leg gets the scenario's time budget.
    nav::Navigator navigator(robot, *controller, problem, {1.0 / s.run.control_rate_hz, now.t + s.run.max_time});
    nav::NavStatus status = nav::NavStatus::Running;
    while (status == nav::NavStatus::Running) {
      throwIfInterrupted();
      const Pose2 truePose = simulator.carPose();
      status = navigator.cycle();
      const nav::CycleRecord& c = navigator.last();
      nav::RunSample sample{c.state.t, truePose, c.v, c.omega, 0.0, simulator.clearance(), true, c.state.pose};
      r.max_pose_error_m = std::max(r.max_pose_error_m, (truePose.position() - c.state.pose.position()).norm());
      r.trajectory.push_back(sample);
      if (progress && simulator.time() >= reportedAt + 1.0) {
        reportedAt = simulator.time();
        progress({k, route.size(), reportedAt, rig.localizer()->estimates().size(), rig.localizer()->lostFrames()});
      }
      if (simulator.collisionCount() > 0 && s.run.stop_on_collision) {
        robot.stop();
        r.reason = "collision";
        break;
      }
    }
    if (r.reason != "done") break;
    if (status == nav::NavStatus::Lost) {
      r.reason = "lost";
      break;
    }
    (status == nav::NavStatus::GoalReached ? r.waypoints_reached : r.waypoints_skipped) += 1;
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sim_time_s = simulator.time();
  r.real_time_factor = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  r.collisions = simulator.collisionCount();
  r.min_clearance_m = rig.minClearance();
  r.frames = rig.localizer()->estimates().size();
  r.lost_frames = rig.localizer()->lostFrames();
  r.ate_rmse_m = rig.trackerAteRmse();
  r.path_length_m = nav::drivenPathLength(r.trajectory);
  r.loops_detected = rig.localizer()->loopDetections();
  r.loop_closures = rig.localizer()->loopClosures();
  auto atlas = std::make_shared<vslam::Atlas>(rig.localizer()->atlas());
  const vslam::TrackerOptions trackerOptions = vslam::TrackerOptions::load(s.config);
  if (trackerOptions.loop.revisit_pass) {
    const vslam::RevisitReport rv = atlas->closeRevisits(trackerOptions, s.seed);
    r.revisit_detections = rv.detections, r.revisit_loops = rv.confirmed, r.revisit_points_fused = rv.fused;
  }
  const vslam::GlobalBaReport ba = atlas->globalBundleAdjustment();
  // The grid: each kept frame at its keyframe anchor in the refined atlas (loop corrections and the
  // full BA move the keyframes, and the frames with them; online poses would leave the frames mapped
  // before a loop where the drift had put them), as the tracker's planar car pose with the camera's
  // known mount, not its full camera pose: the car drives on the floor, and the tracker's small
  // pitch, roll and height errors would lift the floor at 2-3 m range into the height band (1 degree:
  // 4-5 cm), a grid occupied wall to wall (as the local obstacle layer, scenario_run.cpp).
  const std::vector<nav::CameraPoseEstimate> anchored = rig.localizer()->reanchored(*atlas);
  r.map_ate_rmse_m = rig.ateRmseOf(anchored);
  mapping::GridBuilderOptions gridOptions = options.grid;
  gridOptions.pixel_stride = 1;  // the kept frames hold every pixel_stride-th pixel only
  mapping::GridBuilder grid(roomExtent(s, 0.2), gridOptions);
  for (const auto& [frame, estimate] : kept) {
    grid.insert(frame, render::composeOnCar(anchored[estimate].car, frame.sensor_on_car));
    ++r.frames_mapped;
  }
  r.grid = grid.grid();
  r.atlas_keyframes = atlas->keyframeCount();
  r.atlas_points = atlas->pointCount();
  r.ba_cost_before = ba.cost_before;
  r.ba_cost_after = ba.cost_after;
  r.atlas = std::move(atlas);
  return r;
}

}  // namespace lightnav::studies
