// Plan time per metre of path in generated rooms of 9, 36, 144 and 576 tables at constant density
// (the room side grows with sqrt(K)), for every registered planner.
//   build/bench/scaling/bench_scaling --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/world/room_generator.h"

using namespace lightnav;

namespace {

constexpr int kRooms = 5;  // rooms per size; each iteration plans all of them

void BM_PlanPerMetre(benchmark::State& state, const std::string& planner) {
  world::RoomGeneratorOptions o;
  o.tables = int(state.range(0));
  std::vector<planning::PlanningProblem> problems;
  for (int i = 0; i < kRooms; ++i) {
    const auto s = world::generateRandomRoom(o, 2026, i);
    problems.push_back(planning::problemFromScenario(s, s.targets[0]));
  }
  auto p = planning::makePlanner(planner, Config());
  double metres = 0;
  int reached = 0;
  for (auto _ : state) {
    metres = 0;
    reached = 0;
    for (const auto& pr : problems) {
      const auto r = p->plan(pr);
      metres += r.pathLength();
      reached += r.reached() ? 1 : 0;
    }
  }
  // Seconds of planning per metre of planned path.
  state.counters["s_per_m"] = benchmark::Counter(metres, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["metres"] = metres;
  state.counters["reached"] = reached;
}

void registerAll() {
  for (const auto& name : planning::plannerNames())
    benchmark::RegisterBenchmark(("BM_PlanPerMetre/" + name).c_str(), BM_PlanPerMetre, name)
        ->Arg(9)->Arg(36)->Arg(144)->Arg(576)->Unit(benchmark::kMillisecond);
}

const int kRegistered = (registerAll(), 0);

}  // namespace
