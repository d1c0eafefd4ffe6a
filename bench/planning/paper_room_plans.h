#pragma once
// What the planning benchmarks share: the paper room, its planning problems, and the timed loop of
// whole plans.
#include <benchmark/benchmark.h>

#include <string>

#include "lightnav/planning/planner.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/world/scenario_loader.h"

namespace lightnav::benchutil {

inline const world::Scenario& paperRoom() {
  static const world::Scenario s = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini");
  return s;
}

inline planning::PlanningProblem paperProblem(const std::string& target) {
  return planning::problemFromScenario(paperRoom(), *paperRoom().findTarget(target));
}

// Plans `problem` once per iteration; an unreached goal fails the benchmark. Reports the plan's
// length in control steps as the counter `stepsCounter`.
inline void timePlans(benchmark::State& state, planning::GlobalPlanner& planner, const planning::PlanningProblem& problem,
                      const std::string& stepsCounter) {
  std::size_t steps = 0;
  for (auto _ : state) {
    const auto r = planner.plan(problem);
    if (!r.reached()) state.SkipWithError("plan did not reach the target");
    steps = r.trajectory.size();
    benchmark::DoNotOptimize(r.trajectory.data());
  }
  state.counters[stepsCounter] = double(steps);
}

}  // namespace lightnav::benchutil
