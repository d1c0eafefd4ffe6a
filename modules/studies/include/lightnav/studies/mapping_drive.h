#pragma once
// `lightnav map`: the mapping drive, by one of two strategies. Exploring (the default,
// runExplorationDrive): the car drives to the frontiers of the grid it has built so far
// (exploration.h), planned on that grid only, until none is left worth a drive or the time budget is
// spent. Along a route (runMappingDrive): the car visits the route's waypoints in turn (mapping_route.h)
// on the camera tracker's pose, as in `run --localization vslam`; each tracked frame's depth goes into
// the occupancy grid at the pose the tracker estimated (never the true one): its planar car pose with
// the camera's known mount. The tracker closes loops here unless the scenario's [vslam] loop_closing
// says otherwise (a mapping route revisits places; `run` and `track` keep it off). Between
// waypoints the scenario's planner plans on the scenario's obstacles: the route stands for an
// operator who knows the room and steers the car through it, as in the paper's mapping run. Either
// way, what the map contains comes only from the camera.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lightnav/mapping/mapping_options.h"
#include "lightnav/mapping/occupancy_grid.h"
#include "lightnav/nav/run_metrics.h"
#include "lightnav/nav/visual_localizer.h"
#include "lightnav/studies/exploration.h"
#include "lightnav/world/scenario.h"

namespace lightnav::vslam {
class Atlas;
}

namespace lightnav::studies {

// One goal of an exploring drive, as driven.
struct ExplorationGoalRecord {
  double t = 0;                 // when the car set off (s, simulated)
  std::string kind;             // frontier | revisit | home | look_around
  Pose2 pose;                   // the goal (its heading: where to look)
  double gain_m = 0, path_cost_m = 0;
  std::string end;              // reached | resolved (the frontier seen on the way) | given_up | lost | collision
};

struct MappingDriveResult {
  std::string strategy;         // explore | route
  std::vector<Vec2> route;      // the route's waypoints (route strategy)
  int waypoints_reached = 0;
  int waypoints_skipped = 0;    // legs that ended in a deadlock or their time budget
  std::string reason;           // done | collision | lost
  // Exploring: goals reached and given up, revisits driven for loop closing, why exploring ended
  // (no_frontier | time_budget), and the frontier left on the explorer's grid (m).
  int goals_reached = 0, goals_given_up = 0, revisits = 0;
  std::string exploration_end;
  double frontier_left_m = 0;
  std::vector<ExplorationGoalRecord> goals;
  std::vector<nav::LoopEvent> loops;  // the tracker's loops found on the drive
  int collisions = 0;
  double min_clearance_m = 0;
  std::size_t frames = 0, lost_frames = 0, frames_mapped = 0;
  std::size_t kept_scan_bytes = 0;  // what the drive kept of the frames for the grid (band scans)
  double ate_rmse_m = 0;        // the tracker over the drive (TUM ATE of the camera positions)
  double map_ate_rmse_m = 0;    // the same at the frames' keyframe anchors in the final atlas (the grid's poses)
  double max_pose_error_m = 0;  // largest planar error of the pose the car drove on
  double sim_time_s = 0, wall_time_s = 0, real_time_factor = 0;
  double path_length_m = 0;
  int stop_check_cycles = 0;    // commands the depth stop check slowed down (nav::DepthStopCheck)
  std::size_t loops_detected = 0, loop_closures = 0;  // the tracker's (docs/tracker.md "Loop closing")
  // The revisit pass over the atlas before the full BA (vslam::Atlas::closeRevisits): matched
  // keyframes, those confirmed (the loop edges), points fused.
  int revisit_detections = 0, revisit_loops = 0, revisit_points_fused = 0;
  mapping::OccupancyGrid grid;
  // The tracker's map after the drive, refined by a full BA (origin keyframe fixed): `run --atlas`
  // relocalises in it.
  std::shared_ptr<const vslam::Atlas> atlas;
  std::size_t atlas_keyframes = 0, atlas_points = 0;  // kept in the atlas
  std::size_t atlas_keyframes_culled = 0;              // made, then culled as redundant
  double ba_cost_before = 0, ba_cost_after = 0;  // robust reprojection cost of the full BA
  std::vector<nav::RunSample> trajectory;  // every control cycle: true pose, command, estimate
};

// Where a drive is, for a progress display: reported once per simulated second.
struct MappingProgress {
  std::size_t waypoint = 0, waypoints = 0;  // route: the waypoint driven to (0-based), of how many
  int goals = 0;                            // exploring: goals driven to so far
  double frontier_m = 0;                    // exploring: frontier left on the grid (m)
  double sim_time_s = 0;
  std::size_t frames = 0, lost_frames = 0;  // camera frames tracked so far, and lost
};

// The room's inner faces grown by `margin` (m): what a mapping drive's grids cover (margin 0.2) and
// where the walls are for extraction and evaluation (margin 0).
mapping::MapExtent roomExtent(const world::Scenario& s, double margin);

// Throws lightnav::Error for bad [mapping], [render], [vslam] or planner sections. `progress` (may be
// empty) is told where the drive is.
MappingDriveResult runExplorationDrive(const world::Scenario& scenario, const mapping::MappingOptions& options,
                                       const ExplorationOptions& exploration,
                                       const std::function<void(const MappingProgress&)>& progress = {});
MappingDriveResult runMappingDrive(const world::Scenario& scenario, const mapping::MappingOptions& options,
                                   const std::vector<Vec2>& route,
                                   const std::function<void(const MappingProgress&)>& progress = {});

}  // namespace lightnav::studies
