#pragma once
// The comparison study (`lightnav bench`): every scenario x target x planner x repeat is one job,
// numbered in that fixed order, so a sweep can be split into shards (job % N == i) that run on
// different machines and be merged back into exactly the rows of one unsharded run.
#include <cstddef>
#include <string>
#include <vector>

#include "lightnav/rig/scenario_run.h"
#include "lightnav/world/scenario.h"

namespace lightnav::studies {

struct BenchJob {
  std::size_t index = 0;     // position in the full sweep
  std::size_t scenario = 0;  // index into the scenario list
  std::string target, planner;
  int repeat = 0;
};

// One row of bench.csv.
struct BenchRow {
  std::size_t job = 0;
  std::string scenario, target, planner;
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
};

// `targets`: names, or {"all"} for every target of each scenario.
std::vector<BenchJob> benchJobs(const std::vector<world::Scenario>& scenarios, const std::vector<std::string>& planners,
                                const std::vector<std::string>& targets, int repeats);

struct Shard {
  int index = 0, count = 1;  // this is shard `index` of `count`
  bool owns(const BenchJob& job) const { return int(job.index % std::size_t(count)) == index; }
};

BenchRow benchRow(const BenchJob& job, const world::Scenario& scenario, const rig::RunResult& r);

// Runs one job (the scenario with [run] planner replaced by the job's planner).
rig::RunResult runBenchJob(const world::Scenario& scenario, const BenchJob& job);

}  // namespace lightnav::studies
