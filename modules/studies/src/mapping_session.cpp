#include "mapping_session.h"

#include "lightnav/common/interrupt.h"
#include "lightnav/mapping/grid_builder.h"
#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/tracker_options.h"

namespace lightnav::studies {

mapping::MapExtent roomExtent(const world::Scenario& s, double margin) {
  return {s.room.minX() - margin, s.room.maxX() + margin, s.room.minY() - margin, s.room.maxY() + margin};
}

namespace {

// The scenario as the mapping drive's tracker sees it: loop closing on unless [vslam] sets it.
world::Scenario withMappingDefaults(world::Scenario s) {
  if (!s.config.has("vslam", "loop_closing")) s.config.set("vslam", "loop_closing", "true");
  return s;
}

}  // namespace

MappingSession::MappingSession(const world::Scenario& scenario, const mapping::MappingOptions& options,
                               std::function<void(const mapping::BandScan&, const nav::CameraPoseEstimate&)> onFrame)
    : s_(withMappingDefaults(scenario)),
      options_(options),
      rig_(s_, true, true),
      t0_(std::chrono::steady_clock::now()) {
  r_.reason = "done";
  // Every tracked frame's band scan (what the grid reads of it, on the car) and its estimate's index:
  // the grid is built after the drive, each frame at where the finished map puts it (finish()). The observer
  // sees every frame in capture order, so the count of frames it has seen is the index (the tracker
  // may be ahead on its own thread: it is not asked).
  rig_.localized()->setTrackedFrameObserver(
      [this, onFrame = std::move(onFrame)](const render::RgbdFrame& frame, const nav::CameraPoseEstimate& e) {
        const std::size_t index = observed_++;
        if (!e.ok) return;
        mapping::BandScan scan = mapping::makeBandScan(frame, frame.sensor_on_car, options_.grid);
        if (onFrame) onFrame(scan, e);  // the explorer's online grid: every tracked frame
        if (!kept_.empty() && !options_.kept_scans.keeps(last_kept_, e.car)) return;
        last_kept_ = e.car;
        kept_.emplace_back(std::move(scan), index);
      });
}

bool MappingSession::cycle(nav::Navigator& navigator, nav::NavStatus& status) {
  throwIfInterrupted();
  sim::Simulator& simulator = rig_.simulator();
  const Pose2 truePose = simulator.carPose();
  status = navigator.cycle();
  const nav::CycleRecord& c = navigator.last();
  r_.max_pose_error_m = std::max(r_.max_pose_error_m, (truePose.position() - c.state.pose.position()).norm());
  r_.trajectory.push_back({c.state.t, truePose, c.v, c.omega, 0.0, simulator.clearance(), true, c.state.pose});
  if (simulator.collisionCount() > 0 && s_.run.stop_on_collision) {
    robot().stop();
    r_.reason = "collision";
    return false;
  }
  return true;
}

MappingDriveResult MappingSession::finish() {
  rig_.localized()->finish();  // the frames of the last tracking_latency too
  sim::Simulator& simulator = rig_.simulator();
  const nav::VisualLocalizer& localizer = *rig_.localizer();
  r_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  r_.sim_time_s = simulator.time();
  r_.real_time_factor = r_.wall_time_s > 0 ? r_.sim_time_s / r_.wall_time_s : 0.0;
  r_.collisions = simulator.collisionCount();
  r_.min_clearance_m = rig_.minClearance();
  r_.frames = localizer.estimates().size();
  r_.lost_frames = localizer.lostFrames();
  r_.ate_rmse_m = rig_.trackerAteRmse();
  r_.path_length_m = nav::drivenPathLength(r_.trajectory);
  r_.stop_check_cycles = rig_.stopCheckCycles();
  r_.loops_detected = localizer.loopDetections();
  r_.loop_closures = localizer.loopClosures();
  r_.loops = localizer.loopEvents();
  // The tracker is done: its map is moved into the atlas, not copied (half the drive's memory).
  auto atlas = std::make_shared<vslam::Atlas>(rig_.releaseAtlas());
  const vslam::TrackerOptions trackerOptions = vslam::TrackerOptions::load(s_.config);
  if (trackerOptions.loop.revisit_pass) {
    const vslam::RevisitReport rv = atlas->closeRevisits(trackerOptions, s_.seed);
    r_.revisit_detections = rv.detections, r_.revisit_loops = rv.confirmed, r_.revisit_points_fused = rv.fused;
  }
  const vslam::GlobalBaReport ba = atlas->globalBundleAdjustment();
  // The grid: each kept frame at its keyframe anchor in the refined atlas (loop corrections and the
  // full BA move the keyframes, and the frames with them; online poses would leave the frames mapped
  // before a loop where the drift had put them), as the tracker's planar car pose with the camera's
  // known mount, not its full camera pose: the car drives on the floor, and the tracker's small
  // pitch, roll and height errors would lift the floor at 2-3 m range into the height band (1 degree:
  // 4-5 cm), a grid occupied wall to wall (as the local obstacle layer, scenario_run.cpp).
  const std::vector<nav::CameraPoseEstimate> anchored = localizer.reanchored(*atlas);
  r_.map_ate_rmse_m = rig_.ateRmseOf(anchored);
  mapping::GridBuilder grid(roomExtent(s_, 0.2), options_.grid);
  for (const auto& [scan, estimate] : kept_) {
    grid.insert(scan, anchored[estimate].car);
    ++r_.frames_mapped;
    r_.kept_scan_bytes += scan.bytes();
  }
  r_.grid = grid.grid();
  r_.atlas_keyframes = atlas->keyframeCount();
  r_.atlas_keyframes_culled = atlas->keyframePoses().size() - r_.atlas_keyframes;
  r_.atlas_points = atlas->pointCount();
  r_.ba_cost_before = ba.cost_before;
  r_.ba_cost_after = ba.cost_after;
  r_.atlas = std::move(atlas);
  return std::move(r_);
}

}  // namespace lightnav::studies
