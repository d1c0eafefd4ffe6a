#include "lightnav/studies/bench_runner.h"

#include <algorithm>
#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/common/random.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/shortest_path.h"
#include "lightnav/planning/srp.h"

namespace lightnav::studies {
namespace {

constexpr std::uint64_t kStartStream = 0x7374'6172'74;  // "start"
constexpr double kStartMargin = 0.3;     // (m) beyond what the car must keep: the random rooms' endpoint margin
constexpr double kStartToTarget = 0.5;   // (m) a start nearer a target would be a run already at its goal
constexpr int kStartDraws = 10000;

}  // namespace

std::vector<BenchJob> benchJobs(const std::vector<world::Scenario>& scenarios, const std::vector<std::string>& planners,
                                const std::vector<std::string>& targets, int repeats, int drawnStarts) {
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
    for (int start = 0; start <= drawnStarts; ++start) {
      const Pose2 pose = drawnStart(scenarios[si], start);
      for (const auto& t : names)
        for (const auto& p : planners)
          for (int r = 0; r < repeats; ++r) jobs.push_back({jobs.size(), si, start, t, p, r, pose});
    }
  }
  return jobs;
}

Pose2 drawnStart(const world::Scenario& scenario, int k) {
  if (k <= 0) return scenario.car.start;
  if (scenario.targets.empty()) throw Error(scenario.source + ": no target to draw a start for");
  const planning::PlanningProblem problem = planning::problemFromScenario(scenario, scenario.targets.front());
  const std::vector<Circle> srp = planning::srpCircles(problem.obstacles, problem.vehicle.safe_radius);
  Random rng = Random(scenario.seed).split(kStartStream + std::uint64_t(k));
  for (int draw = 0; draw < kStartDraws; ++draw) {
    const Vec2 q{rng.uniform(problem.room.min_x, problem.room.max_x), rng.uniform(problem.room.min_y, problem.room.max_y)};
    const double yaw = rng.uniform(-kPi, kPi);
    if (!planning::standsClear(q, problem, srp, kStartMargin)) continue;
    if (std::any_of(scenario.targets.begin(), scenario.targets.end(),
                    [&](const world::Target& t) { return (t.position - q).norm() < kStartToTarget; }))
      continue;
    return {q.x, q.y, yaw};
  }
  throw Error(scenario.source + ": no free start found in " + std::to_string(kStartDraws) + " draws (start " +
              std::to_string(k) + ")");
}

std::string startName(int k) { return k <= 0 ? "scenario" : "drawn" + std::to_string(k); }

BenchRow benchRow(const BenchJob& job, const world::Scenario& scenario, const rig::RunResult& r, const BenchMap* map) {
  BenchRow b;
  b.job = job.index;
  b.scenario = r.scenario;
  b.target = r.target;
  b.planner = r.planner;
  b.start = startName(job.start);
  b.start_x_m = job.start_pose.x;
  b.start_y_m = job.start_pose.y;
  b.start_yaw_deg = rad2deg(job.start_pose.theta);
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
  if (scenario.run.localization == "vslam") {
    b.ate_m = r.ate_rmse_m;
    if (r.relocalizations > 0) b.reloc_error_m = r.reloc_error_m;
  }
  if (map) {
    b.map_reason = map->reason;
    b.coverage = map->coverage;
    b.occupied_iou = map->occupied_iou;
    b.map_ate_m = map->map_ate_m;
    b.map_time_s = map->map_time_s;
  }
  const world::Target* target = scenario.findTarget(job.target);
  if (!target) throw Error(scenario.source + ": no target " + job.target);
  planning::PlanningProblem problem = planning::problemFromScenario(scenario, *target);
  problem.start = job.start_pose;
  const planning::ShortestPath exact = planning::shortestSrpPath(problem);
  b.shortest_path_m = exact.found() ? exact.length : std::nan("");
  return b;
}

rig::RunResult runBenchJob(const world::Scenario& scenario, const BenchJob& job, const rig::RunOptions& options) {
  world::Scenario s = scenario;
  s.run.planner = job.planner;
  s.car.start = job.start_pose;
  return rig::runScenario(s, job.target, options);
}

}  // namespace lightnav::studies
