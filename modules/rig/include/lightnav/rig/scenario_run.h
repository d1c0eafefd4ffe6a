#pragma once
// One `lightnav run`: plans the global reference for a target, then drives the simulated car with
// the planner's controller (local_planner = none) until the goal, a collision, a stall, a lost
// localisation or the time limit, recording ground truth and metrics. With `localization = vslam`
// the controller sees the camera tracker's pose (VisualLocalizer), never the truth.
#include <string>
#include <vector>

#include "lightnav/nav/run_metrics.h"
#include "lightnav/planning/problem.h"
#include "lightnav/rig/camera_thumbnails.h"
#include "lightnav/rig/map_faults.h"
#include "lightnav/world/scenario.h"

namespace lightnav::nav {
class LocalPlannerRegistry;
}

namespace lightnav::rig {

// The local planner's band at one control cycle (its poses' positions), for the report's replay.
struct LocalPathSample {
  double t = 0;  // (s) the cycle's time, a trajectory sample's
  std::vector<Vec2> points;
};

// A band is kept at most this often (s): enough for a replay at 10 Hz, a few hundred kB a minute.
constexpr double kLocalPathPeriod = 0.1;

struct RunResult {
  std::string scenario, target, planner, localization, local_planner;
  bool goal_reached = false;
  std::string reason;          // goal | collision | timeout | deadlock | lost
  int collisions = 0;          // contacts begun, each one
  int collisions_while_moving = 0;  // of those, begun while the car's measured speed was above 0.05 m/s
  double time_to_goal_s = 0;   // NaN when the goal was not reached
  double path_length_m = 0;
  double min_clearance_m = 0;  // over every physics step
  // Smallest time to collision over every physics step (sim::Simulator::timeToCollision: the car's
  // measured velocity and the moving obstacles' held; +infinity if nothing was ever within 5 s).
  double min_time_to_collision_s = 0;
  double min_h = 0;            // over every control cycle and SRP circle
  nav::OmegaStats omega;
  int fallback_cycles = 0;     // cycles where the controller's QP was infeasible
  int stop_check_cycles = 0;   // commands the depth stop check slowed down (nav::DepthStopCheck)
  std::size_t recorded_frames = 0;  // RGB-D frames written with --record
  // With localization = vslam (NaN / 0 otherwise): the tracker over the run's camera frames.
  double ate_rmse_m = 0;       // camera positions, TUM ATE (after the rigid alignment)
  double max_pose_error_m = 0; // largest planar error of the car pose the controller saw (no alignment)
  std::size_t tracked_frames = 0, lost_frames = 0;
  // The tracker's camera poses of its tracked frames, TUM text (tracker.txt; `lightnav track --rawlog
  // --known-start` of the recording reproduces it).
  std::string tracker_tum;
  // With --atlas and vslam: the first pose found in the atlas against the truth (NaN if never).
  double reloc_error_m = 0, reloc_error_deg = 0, reloc_time_s = 0;
  // With vslam: frames relocalised in the atlas (the first one included), times tracking was lost
  // after a tracked frame, and the longest such loss (s).
  std::size_t relocalizations = 0, lost_episodes = 0;
  double longest_loss_s = 0;
  int search_cycles = 0;       // control cycles spent turning in place to find a known view after a loss
  // [faults]: camera frames lost before reaching anyone; whether the kidnap happened.
  std::size_t dropped_frames = 0;
  bool kidnapped = false;
  // [faults] map_shift, map_drop: what the car's map got wrong; pose_offset: how far from the true
  // start the car believed it started (m).
  AppliedMapFaults map_faults;
  double start_offset_m = 0;
  double plan_time_ms = 0;     // global plan (wall clock)
  double wall_time_s = 0;      // the whole drive (wall clock)
  double sim_time_s = 0;
  double real_time_factor = 0; // sim_time_s / wall_time_s

  planning::PlanningProblem problem;
  planning::PlanResult plan;
  std::vector<Circle> srp_circles;
  std::vector<nav::RunSample> trajectory;
  // With a local planner that makes a band (teb): the band of the first cycle at or after each
  // multiple of kLocalPathPeriod (cycles without a band are skipped).
  std::vector<LocalPathSample> local_paths;
  // With a recording (RunOptions::record_dir): the camera's frames as thumbnails, one every
  // kThumbnailPeriod (camera_thumbnails.h), for the report's replay.
  std::vector<CameraThumbnail> thumbnails;
};

struct RunOptions {
  std::string record_dir;  // non-empty: record run.rawlog and groundtruth.txt there (run_recorder.h)
  // non-empty: a `lightnav map` folder; the planners see its mapped obstacles instead of the
  // scenario's (mapped_obstacles.h) and, with localization = vslam, the car starts not knowing its
  // pose: it relocalises in the folder's atlas (turning in place to find a known view, bounded).
  std::string map_dir;
  // The local planners [run] local_planner names; null: nav::LocalPlannerRegistry::builtin().
  const nav::LocalPlannerRegistry* local_planners = nullptr;
};

// Runs `scenario` toward target `target_name` (which must exist). Throws lightnav::Error for bad
// algorithm options, or an option combination this build cannot run.
RunResult runScenario(const world::Scenario& scenario, const std::string& target_name, const RunOptions& options = {});

}  // namespace lightnav::rig
