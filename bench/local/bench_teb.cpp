// One TEB control cycle (warm-started, as at the 20 Hz control rate) with a 50-pose band and 20
// obstacles (3 on the reference, 4 crossing it, 13 beside it), the car driven by each command.
// Each variant drives the same course; the first (cold) cycle is not timed.
//   build/bench/local/bench_teb [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <numeric>

#include "lightnav/common/random.h"
#include "lightnav/local/teb_planner.h"

using namespace lightnav;
using namespace lightnav::local;

namespace {

constexpr double kControlPeriod = 0.05;  // s (20 Hz)
constexpr double kCorridor = 6.0;        // obstacles live in [car x - 1, car x + 5] (m)
constexpr int kPoses = 50;
constexpr int kObstacles = 20;

// The bench world: a straight reference along +x and obstacles that are moved ahead by kCorridor
// once the car has passed them, so every cycle sees the same kind of problem.
struct Course {
  explicit Course(std::uint64_t seed) {
    Random rng(seed);
    for (int j = 0; j < kObstacles; ++j) {
      LocalObstacle o;
      const double x = 1.0 + kCorridor * j / kObstacles;
      if (j % 7 == 3) {  // on the reference
        o.center = {x, rng.uniform(-0.05, 0.05)};
        o.radius = rng.uniform(0.05, 0.1);
      } else if (j % 5 == 1) {  // crossing it slowly
        const double side = rng.uniform() < 0.5 ? -1 : 1;
        o.center = {x, side * rng.uniform(1.0, 1.5)};
        o.velocity = {0, -side * rng.uniform(0.05, 0.15)};
        o.radius = 0.05;
      } else {  // beside it
        const double side = rng.uniform() < 0.5 ? -1 : 1;
        o.center = {x, side * rng.uniform(0.9, 1.5)};
        o.radius = rng.uniform(0.05, 0.1);
      }
      obstacles.push_back(o);
    }
  }
  // Advances moving obstacles by dt and recycles those behind the car.
  void step(double dt, double carX) {
    for (auto& o : obstacles) {
      o.center = o.center + o.velocity * dt;
      if (std::abs(o.center.y) > 1.6) o.velocity = o.velocity * -1.0;
      if (o.center.x < carX - 1.0) o.center.x += kCorridor;
    }
  }
  std::vector<LocalObstacle> obstacles;
};

// CPU time of the calling thread (ms).
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

TebOptions benchOptions() {
  TebOptions o;
  o.dt_ref = 0.1;
  o.dt_hysteresis = 0.03;
  o.min_samples = o.max_samples = kPoses;
  o.max_global_plan_lookahead_dist = 2.4;
  return o;
}

void BM_TebCycle(benchmark::State& state, bool exactHessian, const char* linearSolver) {
  TebOptions options = benchOptions();
  options.exact_hessian = exactHessian;
  options.linear_solver = linearSolver;
  TebPlanner planner(options);
  Course course(7);
  LocalProblem p;
  for (double s = -1; s <= 100; s += 0.1) p.reference.push_back({s, 0, 0});
  p.vehicle.v_max = 0.5;
  p.vehicle.omega_max = 1.0;
  p.clearance = 0.25;
  int ok = 0, cycles = 0, iterations = 0;
  std::size_t poses = 0;
  // Drives the command for one control period (unicycle), the obstacles likewise.
  auto drive = [&](const LocalPlan& plan) {
    p.start.x += plan.v * std::cos(p.start.theta) * kControlPeriod;
    p.start.y += plan.v * std::sin(p.start.theta) * kControlPeriod;
    p.start.theta = wrapToPi(p.start.theta + plan.omega * kControlPeriod);
    p.v = plan.v;
    p.omega = plan.omega;
    course.step(kControlPeriod, p.start.x);
    p.obstacles = course.obstacles;
  };
  p.obstacles = course.obstacles;
  drive(planner.plan(p));  // the cold first cycle is not timed
  const double startX = p.start.x;
  std::vector<double> cycleMs;
  double duration = 0;
  for (auto _ : state) {
    if (p.start.x > 90) state.SkipWithError("the car reached the end of the bench reference");
    const double before = threadCpuMs();
    const LocalPlan plan = planner.plan(p);
    cycleMs.push_back(threadCpuMs() - before);
    ++cycles;
    iterations += plan.iterations;
    poses = plan.poses.size();
    if (plan.ok()) {
      ++ok;
      duration += std::accumulate(plan.dt.begin(), plan.dt.end(), 0.0);
    }
    drive(plan);
  }
  state.counters["ok_fraction"] = double(ok) / cycles;
  state.counters["iterations"] = double(iterations) / cycles;
  state.counters["poses"] = double(poses);
  // The target is on the median cycle; a few cycles (a new obstacle, a retry) cost several times more.
  std::sort(cycleMs.begin(), cycleMs.end());
  state.counters["median_cpu_ms"] = cycleMs[cycleMs.size() / 2];
  state.counters["p90_cpu_ms"] = cycleMs[cycleMs.size() * 9 / 10];
  // The bands' quality, so that a faster variant is not a worse one: the distance the car drove in
  // the timed cycles (m) and the mean duration of an Ok band (s).
  state.counters["driven_m"] = p.start.x - startX;
  state.counters["band_s"] = ok ? duration / ok : 0.0;
}

}  // namespace

// A fixed number of cycles (3 s of driving), so every variant solves the same problems: the course
// changes as the car drives, and so does the cycle's cost.
constexpr int kCycles = 60;
BENCHMARK_CAPTURE(BM_TebCycle, exact_hessian_ldl, true, "ldl")->Iterations(kCycles)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TebCycle, exact_hessian_mumps, true, "mumps")->Iterations(kCycles)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TebCycle, limited_memory_ldl, false, "ldl")->Iterations(kCycles)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TebCycle, limited_memory_mumps, false, "mumps")->Iterations(kCycles)->Unit(benchmark::kMillisecond);
