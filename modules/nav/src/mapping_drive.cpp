#include "lightnav/nav/mapping_drive.h"

#include <chrono>
#include <limits>

#include "lightnav/common/interrupt.h"
#include "lightnav/mapping/grid_builder.h"
#include "lightnav/nav/navigator.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/vslam/atlas.h"
#include "simulated_rig.h"

namespace lightnav::nav {
namespace {

mapping::MapExtent roomExtent(const world::Scenario& s, double margin) {
  return {s.room.minX() - margin, -s.room.minX() + margin, -s.room.size_y / 2 - margin, s.room.size_y / 2 + margin};
}

}  // namespace

MappingDriveResult runMappingDrive(const world::Scenario& s, const mapping::MappingOptions& options,
                                   const std::vector<Vec2>& route) {
  MappingDriveResult r;
  r.route = route;
  detail::SimulatedRig rig(s, true, true);
  sim::Simulator& simulator = rig.simulator();
  mapping::GridBuilder grid(roomExtent(s, 0.2), options.grid);
  rig.localized()->setTrackedFrameObserver([&](const render::RgbdFrame& frame, const CameraPoseEstimate& e) {
    if (!e.ok) return;
    grid.insert(frame, e.camera);
    ++r.frames_mapped;
  });
  RobotInterface& robot = rig.robot();
  auto planner = planning::makePlanner(s.run.planner, s.config);

  const auto t0 = std::chrono::steady_clock::now();
  r.reason = "done";
  for (const Vec2& waypoint : route) {
    const RobotState now = robot.state();
    planning::PlanningProblem problem = planning::problemFromScenario(s, world::Target{"waypoint", waypoint, {}});
    problem.start = now.pose;  // where the car believes it is
    const planning::PlanResult plan = planner->plan(problem);
    auto controller = planner->makeController(problem, plan);
    // Each leg gets the scenario's time budget.
    Navigator nav(robot, *controller, problem, {1.0 / s.run.control_rate_hz, now.t + s.run.max_time});
    NavStatus status = NavStatus::Running;
    while (status == NavStatus::Running) {
      throwIfInterrupted();
      const Pose2 truePose = simulator.carPose();
      status = nav.cycle();
      const CycleRecord& c = nav.last();
      RunSample sample{c.state.t, truePose, c.v, c.omega, 0.0, simulator.clearance(), true, c.state.pose};
      r.max_pose_error_m = std::max(r.max_pose_error_m, (truePose.position() - c.state.pose.position()).norm());
      r.trajectory.push_back(sample);
      if (simulator.collisionCount() > 0 && s.run.stop_on_collision) {
        robot.stop();
        r.reason = "collision";
        break;
      }
    }
    if (r.reason != "done") break;
    if (status == NavStatus::Lost) {
      r.reason = "lost";
      break;
    }
    (status == NavStatus::GoalReached ? r.waypoints_reached : r.waypoints_skipped) += 1;
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.sim_time_s = simulator.time();
  r.real_time_factor = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0;
  r.collisions = simulator.collisionCount();
  r.min_clearance_m = rig.minClearance();
  r.frames = rig.localizer()->estimates().size();
  r.lost_frames = rig.localizer()->lostFrames();
  r.ate_rmse_m = rig.trackerAteRmse();
  r.path_length_m = drivenPathLength(r.trajectory);
  r.grid = grid.grid();
  auto atlas = std::make_shared<vslam::Atlas>(rig.localizer()->atlas());
  const vslam::GlobalBaReport ba = atlas->globalBundleAdjustment();
  r.atlas_keyframes = atlas->keyframeCount();
  r.atlas_points = atlas->pointCount();
  r.ba_cost_before = ba.cost_before;
  r.ba_cost_after = ba.cost_after;
  r.atlas = std::move(atlas);
  return r;
}

}  // namespace lightnav::nav
