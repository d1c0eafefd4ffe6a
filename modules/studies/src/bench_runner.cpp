#include "lightnav/studies/bench_runner.h"

#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/shortest_path.h"

namespace lightnav::studies {

std::vector<BenchJob> benchJobs(const std::vector<world::Scenario>& scenarios, const std::vector<std::string>& planners,
                                const std::vector<std::string>& targets, int repeats) {
  std::vector<BenchJob> jobs;
  const bool all = targets.size() == 1 && targets[0] == "all";
  for (std::size_t si = 0; si < scenarios.size(); ++si) {
    std::vector<std::string> names;
    if (all) {
      for (const auto& t : scenarios[si].targets) names.push_back(t.name);
    } else {
      for (const auto& t : targets) {
        if (!scenarios[si].findTarget(t)) throw Error(scenarios[si].source + ": --targets " + t + ": no such target");
        names.push_back(t);
      }
    }
    for (const auto& t : names)
      for (const auto& p : planners)
        for (int r = 0; r < repeats; ++r) jobs.push_back({jobs.size(), si, t, p, r});
  }
  return jobs;
}

BenchRow benchRow(const BenchJob& job, const world::Scenario& scenario, const rig::RunResult& r) {
  BenchRow b;
  b.job = job.index;
  b.scenario = r.scenario;
  b.target = r.target;
  b.planner = r.planner;
  b.repeat = job.repeat;
  b.goal_reached = r.goal_reached;
  b.reason = r.reason;
  b.collisions = r.collisions;
  b.collisions_while_moving = r.collisions_while_moving;
  b.time_to_goal_s = r.time_to_goal_s;
  b.path_length_m = r.path_length_m;
  b.omega_sign_changes = r.omega.sign_changes;
  b.max_abs_omega = r.omega.max_abs;
  b.rms_omega_rate = r.omega.rms_rate;
  b.min_clearance_m = r.min_clearance_m;
  b.min_h = r.min_h;
  b.plan_time_ms = r.plan_time_ms;
  const world::Target* target = scenario.findTarget(job.target);
  if (!target) throw Error(scenario.source + ": no target " + job.target);
  const planning::ShortestPath exact = planning::shortestSrpPath(planning::problemFromScenario(scenario, *target));
  b.shortest_path_m = exact.found() ? exact.length : std::nan("");
  return b;
}

rig::RunResult runBenchJob(const world::Scenario& scenario, const BenchJob& job) {
  world::Scenario s = scenario;
  s.run.planner = job.planner;
  return rig::runScenario(s, job.target);
}

}  // namespace lightnav::studies
