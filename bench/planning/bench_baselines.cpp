// Global plan time of the APF and Voronoi baselines on the paper room, and the Voronoi planner's
// stages (raster + labelled distance transform + skeleton, then the roadmap search).
//   build/bench/planning/bench_baselines --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/voronoi/voronoi_roadmap.h"
#include "paper_room_plans.h"

using namespace lightnav;
using namespace lightnav::benchutil;

namespace {

void BM_BaselinePlan(benchmark::State& state, const std::string& planner_name, const std::string& target) {
  auto planner = planning::makePlanner(planner_name, paperRoom().config);
  timePlans(state, *planner, paperProblem(target), "rollout_steps");
}

void BM_VoronoiDiagram(benchmark::State& state) {
  const auto problem = paperProblem("t1");
  const planning::VoronoiOptions o = planning::VoronoiOptions::load(paperRoom().config);
  std::size_t cells = 0;
  for (auto _ : state) {
    const planning::ObstacleGrid grid(problem, o.resolution);
    const planning::VoronoiDiagram diagram(grid);
    cells = diagram.skeletonCellCount();
    benchmark::ClobberMemory();
  }
  state.counters["skeleton_cells"] = double(cells);
}

void BM_VoronoiRoadmapSearch(benchmark::State& state, const std::string& target) {
  const auto problem = paperProblem(target);
  const planning::VoronoiOptions o = planning::VoronoiOptions::load(paperRoom().config);
  const planning::ObstacleGrid grid(problem, o.resolution);
  const planning::VoronoiDiagram diagram(grid);
  for (auto _ : state) {
    const auto path = planning::searchRoadmap(diagram, problem, o.smoothing);
    if (!path.found) state.SkipWithError("no roadmap path");
    benchmark::DoNotOptimize(path.points.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_BaselinePlan, apf_t1, std::string("apf"), std::string("t1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselinePlan, apf_t2, std::string("apf"), std::string("t2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselinePlan, voronoi_t1, std::string("voronoi"), std::string("t1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BaselinePlan, voronoi_t2, std::string("voronoi"), std::string("t2"))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VoronoiDiagram)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_VoronoiRoadmapSearch, t1, std::string("t1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_VoronoiRoadmapSearch, t2, std::string("t2"))->Unit(benchmark::kMillisecond);
