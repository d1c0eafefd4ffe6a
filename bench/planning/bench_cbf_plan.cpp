// Global plan time of the CLF-CBF-QP-SRP planner on the paper room, per target and QP solver.
//   build/bench/planning/bench_planning --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "lightnav/planning/cbf/clf_cbf_qp.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/qp/active_set_solver.h"
#include "lightnav/planning/qp/ipopt_solver.h"
#include "paper_room_plans.h"

using namespace lightnav;
using namespace lightnav::benchutil;

namespace {

void BM_CbfPlan(benchmark::State& state, const std::string& solver, const std::string& target) {
  Config cfg = paperRoom().config;
  cfg.set("planner.cbf", "solver", solver);
  auto planner = planning::makePlanner("cbf", cfg);
  timePlans(state, *planner, paperProblem(target), "qp_steps");
}

// One QP of the paper room's plan, as the controller builds it (a state next to a table).
void BM_ClfCbfQpSolve(benchmark::State& state, const std::string& solver) {
  planning::CbfOptions o;
  const auto problem = paperProblem("t1");
  const Pose2 s{-3.6, -2.2, 1.0};
  std::vector<planning::LieTerm> barriers;
  for (const auto& c : planning::srpCircles(problem.obstacles, 0.25)) barriers.push_back(planning::circleBarrier(c, s, o.lookahead));
  const auto qp = planning::buildClfCbfQp(o, planning::evaluateClf(o, s, problem.goal, std::nullopt), barriers, problem.vehicle, 0.4, 0.1);
  auto qpSolver = planning::makeQpSolver(solver);
  for (auto _ : state) benchmark::DoNotOptimize(qpSolver->solve(qp).z.data());
}

}  // namespace

BENCHMARK_CAPTURE(BM_CbfPlan, active_set_t0, std::string("active_set"), std::string("t0"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CbfPlan, active_set_t1, std::string("active_set"), std::string("t1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CbfPlan, active_set_t2, std::string("active_set"), std::string("t2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CbfPlan, active_set_t3, std::string("active_set"), std::string("t3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CbfPlan, ipopt_t1, std::string("ipopt"), std::string("t1"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_ClfCbfQpSolve, active_set, std::string("active_set"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ClfCbfQpSolve, ipopt, std::string("ipopt"))->Unit(benchmark::kMicrosecond);
