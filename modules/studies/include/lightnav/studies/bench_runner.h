#pragma once
// The comparison study (`lightnav bench`): every scenario x start x target x planner x repeat is one
// job, numbered in that fixed order, so a sweep can be split into shards (job % N == i) that run on
// different machines and be merged back into exactly the rows of one unsharded run. Start 0 is the
// scenario's [car] start; start k >= 1 a free pose drawn from the scenario's seed (drawnStart).
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "lightnav/rig/scenario_run.h"
#include "lightnav/world/scenario.h"

namespace lightnav::studies {

struct BenchJob {
  std::size_t index = 0;     // position in the full sweep
  std::size_t scenario = 0;  // index into the scenario list
  int start = 0;             // 0: the scenario's start; k >= 1: drawnStart(scenario, k)
  std::string target, planner;
  int repeat = 0;
  Pose2 start_pose;          // where the car is put: start `start`'s pose, drawn once per scenario and k
};

// A bench.csv column a run does not measure (written "nan").
inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

// One row of bench.csv.
struct BenchRow {
  std::size_t job = 0;
  std::string scenario, target, planner;
  std::string start = "scenario";  // scenario | drawn<k> (drawnStart)
  // The start's pose, so that a row is one `lightnav run --set car.start="X Y YAW"` away from
  // being driven again: (m, m, deg).
  double start_x_m = 0, start_y_m = 0, start_yaw_deg = 0;
  int repeat = 0;
  bool goal_reached = false;
  std::string reason;
  int collisions = 0, collisions_while_moving = 0;
  double time_to_goal_s = 0, path_length_m = 0;
  int omega_sign_changes = 0;
  double max_abs_omega = 0, rms_omega_rate = 0, min_clearance_m = 0, min_h = 0;
  // The exact shortest path from the start to the target around the SRP circles of the scenario's
  // mapped static obstacles (planning/shortest_path.h), computed apart from every planner; NaN when
  // there is none (m).
  double shortest_path_m = 0;
  double plan_time_ms = 0;   // wall clock: the only field that differs between identical runs
  // With the tracker (localization = vslam): its ATE over the run and, driving from an atlas, the
  // first relocalisation's error (m); NaN otherwise.
  double ate_m = kNotMeasured, reloc_error_m = kNotMeasured;
  // The full pipeline (`bench --pipeline full`): the map the car drove on, made by exploring the
  // room first (`lightnav map`): why its drive ended (done | incomplete | lost | collision), the
  // share of the free floor observed, the occupied cells' IoU with the truth, the map's ATE at the
  // frames' keyframe anchors (m) and the drive's simulated time (s). Empty / NaN without it.
  std::string map_reason;
  double coverage = kNotMeasured, occupied_iou = kNotMeasured, map_ate_m = kNotMeasured, map_time_s = kNotMeasured;
};

// What bench rows carry of the map a full-pipeline job drove on (BenchRow's map columns).
struct BenchMap {
  std::string dir;  // the `lightnav map` folder
  std::string reason;
  double coverage = 0, occupied_iou = 0, map_ate_m = 0, map_time_s = 0;
};

// `targets`: names, or {"all"} for every target of each scenario; `drawnStarts`: free starts drawn
// per scenario besides its own (jobs with start 1..drawnStarts), each drawn once here: a room
// without a free start throws lightnav::Error before any job runs.
std::vector<BenchJob> benchJobs(const std::vector<world::Scenario>& scenarios, const std::vector<std::string>& planners,
                                const std::vector<std::string>& targets, int repeats, int drawnStarts = 0);

// Start k >= 1 of `scenario`: a point drawn uniformly in the room where the car stands clear of the
// walls and of every static obstacle's SRP circle by 0.3 m more than it must (the random rooms'
// endpoint margin), not nearer than 0.5 m to a target, heading drawn too; from the scenario's seed
// and k only. k = 0: the scenario's own start. Throws lightnav::Error when 10,000 draws find no
// such point.
Pose2 drawnStart(const world::Scenario& scenario, int k);
// The row's name of start k: "scenario" or "drawn<k>".
std::string startName(int k);

struct Shard {
  int index = 0, count = 1;  // this is shard `index` of `count`
  // Job by job (job % N == i); `byScenario`: every job of a scenario in one shard (scenario % N == i),
  // as the full pipeline does, so that each room is mapped by one shard only.
  bool owns(const BenchJob& job, bool byScenario = false) const {
    return int((byScenario ? job.scenario : job.index) % std::size_t(count)) == index;
  }
};

// `map`: the map the job drove on (the full pipeline), or null.
BenchRow benchRow(const BenchJob& job, const world::Scenario& scenario, const rig::RunResult& r, const BenchMap* map = nullptr);

// Runs one job: the scenario with [run] planner replaced by the job's planner, the car at the job's
// start; `options` as for rig::runScenario (map_dir: the full pipeline's map).
rig::RunResult runBenchJob(const world::Scenario& scenario, const BenchJob& job, const rig::RunOptions& options = {});

}  // namespace lightnav::studies
